// linearModes: the oscillating plate's SPH operator linearised about the unstressed lattice
// (a = A u; sigma = lambda tr(G u) I + 2 mu sym(G u), G the SPH gradient, momentum eq. 9), its
// eigenvalues omega^2 = -eig(A): the period of the discretisation alone, without time stepping,
// artificial terms or amplitude. Diagnostic for README.md, not part of the build:
//   g++ -O2 -std=c++17 -I/usr/include/eigen3 linearModes.cpp -o linearModes
//   ./linearModes H/dx [h/dx=1.3] [corr: 0 standard, 1 gradient only, 2 gradient+momentum] [eig=1]
//                 [clampShift=0] [freeFree=0] [fixedStress=0] [printColumns=0] [hourglassAlpha=0]
//   eig = 2: sparse inverse iteration about the theoretical omega^2 from the Euler-Bernoulli shape
//   (for H/dx = 20, 8,000 dofs, where the dense solvers of eig = 1 are too slow).
#include <Eigen/Dense>
#include <Eigen/SparseLU>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>
using namespace Eigen;
using V2 = Vector2d; using T2 = Matrix2d;
int main(int argc, char** argv) {
  int n = atoi(argv[1]); double hf = argc > 2 ? atof(argv[2]) : 1.3;
  int corrected = argc > 3 ? atoi(argv[3]) : 0; int doEig = argc > 4 ? atoi(argv[4]) : 1;
  double clampShift = argc > 5 ? atof(argv[5]) : 0.0; int ff = argc > 6 ? atoi(argv[6]) : 0; int fixS = argc > 7 ? atoi(argv[7]) : 0;
  double L = 0.2, H = 0.02, dx = H / n, rho = 1000, E = 2e6, nu = 0.3975;
  double K = E / (3 * (1 - 2 * nu)), mu = E / (2 * (1 + nu)), lam = K - 2 * mu / 3;
  double h = hf * dx, sig = 10.0 / (7 * M_PI) / (h * h * h);
  auto dW = [&](double r) { double q = r / h; if (q < 1) return sig * q * (-3 + 2.25 * q); if (q < 2) return -sig * 0.75 * (2 - q) * (2 - q); return 0.0; };
  int nx = (int)std::lround(L / dx), nc = ff ? 0 : (int)std::ceil(0.05 / dx - 1e-9);
  std::vector<V2> x; std::vector<int> fixedv;
  for (int j = 0; j < n; ++j) for (int i = -nc; i < nx; ++i) { x.push_back(V2((i + 0.5) * dx, (j + 0.5) * dx - H / 2)); fixedv.push_back(i < 0); }
  int N = x.size(); std::vector<int> dof(N, -1); int nd = 0;
  for (int i = 0; i < N; ++i) if (!fixedv[i]) { dof[i] = nd; nd += 2; }
  double m = rho * dx * dx, Vj = dx * dx;
  std::vector<std::vector<std::pair<int, V2>>> nb(N);
  for (int i = 0; i < N; ++i) for (int j = 0; j < N; ++j) { if (i == j) continue; V2 r = x[i] - x[j]; double d = r.norm(); if (d < 2 * h) nb[i].push_back({j, r * (dW(d) / d)}); }
  double alpha = argc > 9 ? atof(argv[9]) : 0.0; int hgProj = argc > 10 ? atoi(argv[10]) : 0;
  auto Wv = [&](double r) { double q = r / h, sg = 10.0 / (7 * M_PI) / (h * h); if (q < 1) return sg * (1 - 1.5 * q * q + 0.75 * q * q * q); if (q < 2) return sg * 0.25 * std::pow(2 - q, 3); return 0.0; };
  std::vector<T2> Bc(N); for (int i = 0; i < N; ++i) { T2 B = T2::Zero(); for (auto& [j, g] : nb[i]) B -= Vj * (x[i] - x[j]) * g.transpose(); Bc[i] = B.inverse(); }
  std::vector<T2> Binv(N, T2::Identity());
  if (corrected) for (int i = 0; i < N; ++i) { T2 B = T2::Zero(); for (auto& [j, g] : nb[i]) B -= Vj * (x[i] - x[j]) * g.transpose(); Binv[i] = B.inverse(); }
  auto apply = [&](const VectorXd& u) {
    std::vector<V2> uu(N, V2::Zero()); for (int i = 0; i < N; ++i) if (dof[i] >= 0) uu[i] = u.segment<2>(dof[i]);
    std::vector<T2> s(N);
    for (int i = 0; i < N; ++i) { T2 G = T2::Zero(); for (auto& [j, g] : nb[i]) G += Vj * (uu[j] - uu[i]) * g.transpose(); G = G * Binv[i]; T2 e = 0.5 * (G + G.transpose()); s[i] = lam * e.trace() * T2::Identity() + 2 * mu * e; }
    if (fixS) for (int i = 0; i < N; ++i) if (fixedv[i]) { int col = (int)std::floor(x[i][0] / dx), row = i / (nx + nc); int mcol = fixS == 2 ? -col - 1 : 0; s[i] = fixS == 1 ? T2::Zero() : s[row * (nx + nc) + nc + mcol]; }
    VectorXd a = VectorXd::Zero(u.size());
    std::vector<T2> Gc(N); for (int i = 0; i < N; ++i) { T2 G = T2::Zero(); for (auto& [j, g] : nb[i]) G += Vj * (uu[j] - uu[i]) * g.transpose(); Gc[i] = G * Bc[i]; }
    for (int i = 0; i < N; ++i) if (dof[i] >= 0) { V2 ai = V2::Zero(); for (auto& [j, g] : nb[i]) ai += m / (rho * rho) * (corrected == 2 ? T2(s[i] * Binv[i].transpose() + s[j] * Binv[j].transpose()) * g : T2(s[i] + s[j]) * g); if (alpha > 0) for (auto& [j, g] : nb[i]) { V2 X = x[j] - x[i]; double r = X.norm(); V2 d = (Gc[i] + Gc[j]) * X - 2 * (uu[j] - uu[i]); ai -= alpha * E / (2 * rho) * Vj * Wv(r) / (r * r) * (hgProj ? V2(X * X.dot(d) / (r * r)) : d); }
      a.segment<2>(dof[i]) = ai; }
    return a; };
  // Euler-Bernoulli mode shape as a trial vector
  double kl = ff ? 4.730041 : 1.875104; double k = kl / L, k0 = k, a = k * L; double sgm = ff ? (std::cosh(a) - std::cos(a)) / (std::sinh(a) - std::sin(a)) : (std::cosh(a) + std::cos(a)) / (std::sinh(a) + std::sin(a));
  VectorXd w(nd);
  for (int i = 0; i < N; ++i) if (dof[i] >= 0) { double X = x[i][0] - clampShift * dx, y = x[i][1];
    double ph = ff ? std::cosh(k * X) + std::cos(k * X) - sgm * (std::sinh(k * X) + std::sin(k * X)) : std::cosh(k * X) - std::cos(k * X) - sgm * (std::sinh(k * X) - std::sin(k * X));
    double dph = ff ? k * (std::sinh(k * X) - std::sin(k * X) - sgm * (std::cosh(k * X) + std::cos(k * X))) : k * (std::sinh(k * X) + std::sin(k * X) - sgm * (std::cosh(k * X) - std::cos(k * X)));
    w[dof[i]] = -y * dph; w[dof[i] + 1] = ph; }
  double wth = std::sqrt(E * H * H * k * k * k * k / (12 * rho * (1 - nu * nu)));
  double rq = -w.dot(apply(w)) / w.dot(w);
  printf("H/dx %d h/dx %.2f corr %d: dofs %d theory omega %.4f  Rayleigh(EB shape) omega %.4f (T err %+.2f%%)\n", n, hf, corrected, nd, wth, std::sqrt(rq), 100 * (wth / std::sqrt(rq) - 1));
  if (!doEig) return 0;
  if (doEig == 2) {
    // Columns of A by probing: A couples particles within 4h (gradient, then divergence), so the
    // unit vectors of one lattice row's dofs in columns more than 8h apart share one application.
    std::vector<Triplet<double>> trip; int stride = (int)std::ceil((8 * h + dx) / dx) + 1;
    for (int j = 0; j < n; ++j) for (int ox = 0; ox < stride; ++ox) for (int comp = 0; comp < 2; ++comp) {
      VectorXd e = VectorXd::Zero(nd); std::vector<int> cols;
      for (int i = 0; i < N; ++i) if (dof[i] >= 0 && i / (nx + nc) == j) { int col = (int)std::floor(x[i][0] / dx); if (((col % stride) + stride) % stride == ox) { e[dof[i] + comp] = 1; cols.push_back(i); } }
      if (cols.empty()) continue; VectorXd Ae = apply(e);
      for (int i = 0; i < N; ++i) if (dof[i] >= 0) for (int c2 = 0; c2 < 2; ++c2) { double v = Ae[dof[i] + c2]; if (v == 0) continue;
        int owner = -1; for (int jj : cols) if (std::abs(x[jj][0] - x[i][0]) <= 4 * h + 1e-12) { owner = jj; break; }
        if (owner >= 0) trip.emplace_back(dof[i] + c2, dof[owner] + comp, v); }
    }
    SparseMatrix<double> A(nd, nd); A.setFromTriplets(trip.begin(), trip.end());
    SparseMatrix<double> At = A.transpose(); printf("sparse A: %ld nonzeros, asymmetry %.3e\n", (long)A.nonZeros(), (SparseMatrix<double>(A - At)).norm() / A.norm());
    { VectorXd t = w; double d = (A * t - apply(t)).norm() / apply(t).norm(); printf("probe check |A w - apply(w)| / |apply(w)| = %.2e\n", d); }
    SparseMatrix<double> M = -A; for (int c = 0; c < nd; ++c) M.coeffRef(c, c) -= wth * wth; M.makeCompressed();
    SparseLU<SparseMatrix<double>> lu; lu.compute(M); if (lu.info() != Success) { printf("LU failed\n"); return 1; }
    VectorXd v = w.normalized(); double lam = 0;
    for (int it = 0; it < 200; ++it) { VectorXd y = lu.solve(v); double nl = wth * wth + v.dot(v) / v.dot(y); v = y.normalized(); if (it > 5 && std::abs(nl - lam) < 1e-12 * std::abs(nl)) { lam = nl; break; } lam = nl; }
    double rq2 = -v.dot(A * v) / v.dot(v); double om = std::sqrt(rq2);
    printf("inverse iteration: overlap with EB %.3f omega %.4f T err %+.2f%%\n", std::abs(v.dot(w.normalized())), om, 100 * (wth / om - 1));
    return 0; }
  MatrixXd A(nd, nd); for (int c = 0; c < nd; ++c) { VectorXd e = VectorXd::Zero(nd); e[c] = 1; A.col(c) = apply(e); }
  printf("asymmetry |A-A^T|/|A| = %.3e\n", (A - A.transpose()).norm() / A.norm());
  double asym = (A - A.transpose()).norm() / A.norm();
  if (asym > 1e-10) { EigenSolver<MatrixXd> g(-A); VectorXd wn = w.normalized(); int best=-1; double bo=0; int nbad=0;
    for (int c = 0; c < nd; ++c) { VectorXd ev = g.eigenvectors().col(c).real(); if (ev.norm()==0) continue; double o = std::abs(ev.normalized().dot(wn)); if (o > bo) { bo = o; best = c; }
      auto l = g.eigenvalues()[c]; if (l.real() < 0 || std::abs(l.imag()) > 1e-6*std::abs(l)) ++nbad; }
    auto l = g.eigenvalues()[best]; double om = std::sqrt(std::abs(l.real()));
    printf("nonsym: best mode overlap %.3f lambda %.4g%+.3gi omega %.4f T err %+.2f%%; unstable/complex eigs %d\n", bo, l.real(), l.imag(), om, 100*(wth/om-1), nbad); return 0; }
  SelfAdjointEigenSolver<MatrixXd> es(-0.5 * (A + A.transpose()));
  VectorXd wn = w.normalized(); int best = -1; double bo = 0;
  for (int c = 0; c < nd; ++c) { double o = std::abs(es.eigenvectors().col(c).dot(wn)); if (o > bo) { bo = o; best = c; } }
  int nneg = 0; for (int c = 0; c < nd; ++c) if (es.eigenvalues()[c] < -1e-6 * es.eigenvalues().maxCoeff()) ++nneg;
  double om = std::sqrt(std::max(0.0, es.eigenvalues()[best]));
  { VectorXd ev = es.eigenvectors().col(best); double tip=0; int cnt=0; for (int i=0;i<N;++i) if (dof[i]>=0 && x[i][0] > L-dx) { tip += ev[dof[i]+1]; ++cnt;} tip/=cnt;
    for (int c = 0; c < (argc > 8 ? atoi(argv[8]) : 0); ++c) { double uy=0, rot=0, yy=0; int k=0; for (int i=0;i<N;++i) if (dof[i]>=0 && std::abs(x[i][0]-(c+0.5)*dx)<1e-9) { uy += ev[dof[i]+1]; rot += ev[dof[i]]*x[i][1]; yy += x[i][1]*x[i][1]; ++k; }
      double X=(c+0.5)*dx; double ph = std::cosh(k0 * X) - std::cos(k0 * X) - sgm * (std::sinh(k0 * X) - std::sin(k0 * X));
      printf("  x/dx %5.1f uy/tip %.5f (EB %.5f)  section rot -dux/dy/tip*L %.4f\n", c+0.5, uy/k/tip, ph/2.7242, -rot/yy/tip*L); } }
  printf("best-overlap mode %d overlap %.3f omega %.4f T err %+.2f%%; negative eigs %d; lowest 5:", best, bo, om, 100 * (wth / om - 1), nneg);
  for (int c = 0; c < 5; ++c) printf(" %.3g", std::sqrt(std::abs(es.eigenvalues()[c])));
  printf("\n");
}
