// planeStrainModes: the first bending mode of the clamped plate as a plane-strain 2D continuum
// (the equations the SPH solid discretises: sigma = lambda tr(e) I + 2 mu e, no thin-plate
// assumptions), by finite elements: 9-node Lagrange quadrilaterals, 3 x 3 Gauss points, consistent
// mass, the face x = 0 clamped (u = 0), y = +-H/2 and x = L traction-free; lowest eigenvalue of
// K u = omega^2 M u by inverse iteration. It gives the limit the SPH period converges to, and how
// far that limit lies from thin-plate theory (shear deformation, rotary inertia and the root of a
// 2D clamp: +0.47% at L/H = 10). Diagnostic for README.md, not part of the build:
//   g++ -O2 -std=c++17 -I/usr/include/eigen3 planeStrainModes.cpp -o planeStrainModes
//   ./planeStrainModes elementsAlongL elementsAcrossH      (e.g. 160 16)
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>
using namespace Eigen;
int main(int argc, char** argv) {
  int ex = atoi(argv[1]), ey = atoi(argv[2]);
  double L = 0.2, H = 0.02, rho = 1000, E = 2e6, nu = 0.3975;
  double mu = E / (2 * (1 + nu)), lam = E * nu / ((1 + nu) * (1 - 2 * nu));
  int nxn = 2 * ex + 1, nyn = 2 * ey + 1, nn = nxn * nyn;
  auto node = [&](int i, int j) { return j * nxn + i; };
  std::vector<int> dof(2 * nn, -1); int nd = 0;
  for (int j = 0; j < nyn; ++j) for (int i = 0; i < nxn; ++i) if (i > 0) { dof[2 * node(i, j)] = nd++; dof[2 * node(i, j) + 1] = nd++; }
  double a = L / ex, b = H / ey;
  double gp[3] = {-std::sqrt(0.6), 0, std::sqrt(0.6)}, gw[3] = {5. / 9, 8. / 9, 5. / 9};
  auto N1 = [](double s, int k) { return k == 0 ? 0.5 * s * (s - 1) : k == 1 ? 1 - s * s : 0.5 * s * (s + 1); };
  auto D1 = [](double s, int k) { return k == 0 ? s - 0.5 : k == 1 ? -2 * s : s + 0.5; };
  Matrix3d D; D << lam + 2 * mu, lam, 0, lam, lam + 2 * mu, 0, 0, 0, mu;
  MatrixXd Ke = MatrixXd::Zero(18, 18), Me = MatrixXd::Zero(18, 18);
  for (int p = 0; p < 3; ++p) for (int q = 0; q < 3; ++q) {
    double s = gp[p], t = gp[q], w = gw[p] * gw[q] * a * b / 4;
    MatrixXd B = MatrixXd::Zero(3, 18); MatrixXd Nm = MatrixXd::Zero(2, 18);
    for (int kj = 0; kj < 3; ++kj) for (int ki = 0; ki < 3; ++ki) { int c = kj * 3 + ki;
      double Nv = N1(s, ki) * N1(t, kj), dx = D1(s, ki) * N1(t, kj) * 2 / a, dy = N1(s, ki) * D1(t, kj) * 2 / b;
      B(0, 2 * c) = dx; B(1, 2 * c + 1) = dy; B(2, 2 * c) = dy; B(2, 2 * c + 1) = dx; Nm(0, 2 * c) = Nv; Nm(1, 2 * c + 1) = Nv; }
    Ke += w * B.transpose() * D * B; Me += w * rho * Nm.transpose() * Nm; }
  std::vector<Triplet<double>> tk, tm;
  for (int ej = 0; ej < ey; ++ej) for (int ei = 0; ei < ex; ++ei) {
    int g[18]; for (int kj = 0; kj < 3; ++kj) for (int ki = 0; ki < 3; ++ki) { int c = kj * 3 + ki, nid = node(2 * ei + ki, 2 * ej + kj); g[2 * c] = dof[2 * nid]; g[2 * c + 1] = dof[2 * nid + 1]; }
    for (int r = 0; r < 18; ++r) for (int c = 0; c < 18; ++c) if (g[r] >= 0 && g[c] >= 0) { tk.emplace_back(g[r], g[c], Ke(r, c)); tm.emplace_back(g[r], g[c], Me(r, c)); } }
  SparseMatrix<double> K(nd, nd), M(nd, nd); K.setFromTriplets(tk.begin(), tk.end()); M.setFromTriplets(tm.begin(), tm.end());
  SimplicialLDLT<SparseMatrix<double>> ch(K);
  VectorXd v = VectorXd::Ones(nd), y; double lam1 = 0;
  for (int j = 0; j < nyn; ++j) for (int i = 1; i < nxn; ++i) { double X = i * a / 2; v[dof[2 * node(i, j)]] = 0; v[dof[2 * node(i, j) + 1]] = X * X; }
  for (int it = 0; it < 500; ++it) { y = ch.solve(M * v); double l = v.dot(M * v) / v.dot(M * y); v = y / std::sqrt(y.dot(M * y)); if (it > 5 && std::abs(l - lam1) < 1e-14 * l) { lam1 = l; break; } lam1 = l; }
  double k = 1.875104 / L, wth = std::sqrt(E * H * H * std::pow(k, 4) / (12 * rho * (1 - nu * nu)));
  printf("Q9 %d x %d: omega %.5f (thin plate %.5f), T %.6f s, T / T_thin - 1 = %+.3f%%\n", ex, ey, std::sqrt(lam1), wth, 2 * M_PI / std::sqrt(lam1), 100 * (wth / std::sqrt(lam1) - 1));
}
