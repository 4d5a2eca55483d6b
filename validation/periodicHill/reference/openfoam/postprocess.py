#!/usr/bin/env python3
"""sphSuite periodic hill: turn a finished OpenFOAM case (run by Allrun) into
the reference CSVs.  Units: lengths in h, velocities in U_b (h = U_b = 1 in
the case, so no conversion is needed).

Usage: python3 postprocess.py <case> <Re> <nx> <ny> <resultsDir>

Writes <resultsDir>/profiles_Re<Re>_<nx>x<ny>.csv  xh,yh,u,v
       <resultsDir>/wall_Re<Re>_<nx>x<ny>.csv      xh,tauw
and updates the row of <resultsDir>/summary.csv.
"""
import os, re, sys
sys.dont_write_bytecode = True      # keep the source tree clean
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import hill

case, Re, nx, ny, resdir = sys.argv[1:]
nx, ny = int(nx), int(ny)
mesh = "%dx%d" % (nx, ny)
tag = "Re%s_%s" % (Re, mesh)
nu = 1.0 / float(Re)
num = r'([-+0-9.eE]+)'


def internal_vectors(path):
    text = open(path).read()
    m = re.search(r'internalField\s+nonuniform\s+List<vector>\s*(\d+)\s*\(',
                  text)
    n = int(m.group(1))
    v = re.findall(r'\(\s*' + num + r'\s+' + num + r'\s+' + num + r'\s*\)',
                   text[m.end():])[:n]
    assert len(v) == n, path
    return [tuple(map(float, a)) for a in v]


def patch_scalars(path, patch):
    text = open(path).read()
    m = re.search(r'\n\s*' + patch + r'\s*\{[^}]*?value\s+nonuniform\s+'
                  r'List<scalar>\s*(\d+)\s*\(([^)]*)\)', text)
    vals = [float(a) for a in m.group(2).split()]
    assert len(vals) == int(m.group(1))
    return vals


def patch_vectors(path, patch):
    text = open(path).read()
    m = re.search(r'\n\s*' + patch + r'\s*\{[^}]*?value\s+nonuniform\s+'
                  r'List<vector>\s*(\d+)\s*\(', text)
    n = int(m.group(1))
    v = re.findall(r'\(\s*' + num + r'\s+' + num + r'\s+' + num + r'\s*\)',
                   text[m.end():])[:n]
    return [tuple(map(float, a)) for a in v]


# latest time directory
times = []
for d in os.listdir(case):
    try:
        times.append((float(d), d))
    except ValueError:
        pass
tlast = max(times)[1]

# ---- log: iterations, convergence, timing, pressure gradient -------------
log = open(os.path.join(case, "log.simpleFoam")).read()
m = re.search(r'SIMPLE solution converged in (\d+) iterations', log)
converged = bool(m)
iterations = int(m.group(1)) if m else int(re.findall(r'\nTime = (\d+)', log)[-1])
cpu, clock = re.findall(r'ExecutionTime = (\S+) s\s+ClockTime = (\S+) s', log)[-1]
gradP = float(re.findall(r'pressure gradient = (\S+)', log)[-1])
lastRes = {}
for f, r in re.findall(r'Solving for (\w+), Initial residual = (\S+),', log):
    lastRes[f] = float(r)

# ---- bulk velocity over the crest sections (x = 0 and x = 9h) --------------
phiFile = os.path.join(case, tlast, "phi")
Qin = -sum(patch_scalars(phiFile, "crestInlet")) / hill.DEPTH
Qout = sum(patch_scalars(phiFile, "crestOutlet")) / hill.DEPTH
crestH = hill.YTOP - 1.0
Ubulk = Qin / crestH

# ---- profiles ---------------------------------------------------------------
sdir = os.path.join(case, "postProcessing", "sampleProfiles", tlast)
rows = []
for xh in hill.PROFILE_X:
    yw = hill.mesh_wall(nx, xh)
    lines = open(os.path.join(sdir, "x%g_U.csv" % xh)).read().split()
    assert lines[0].startswith("x,y,z,U_0,U_1"), lines[0]
    pts = [tuple(map(float, l.split(","))) for l in lines[1:]]
    assert len(pts) == hill.NPROFILE - 1, (xh, len(pts))
    rows.append((xh, yw, 0.0, 0.0))              # no-slip wall values
    for p in pts:
        rows.append((xh, p[1], p[3], p[4]))
    rows.append((xh, hill.YTOP, 0.0, 0.0))
os.makedirs(resdir, exist_ok=True)
with open(os.path.join(resdir, "profiles_%s.csv" % tag), "w") as f:
    f.write("xh,yh,u,v\n")
    for r in rows:
        f.write("%.10g,%.10g,%.10g,%.10g\n" % r)

# ---- wall shear along the lower wall -----------------------------------------
# tauw = nu * (U_P . t) / d_P: first cell centre P above each wall face,
# t the unit tangent of the (straight) wall face pointing downstream (+x),
# d_P the distance of P from the face along its normal: the same one-sided
# wall gradient OpenFOAM uses on a noSlip wall.  Units rho U_b^2 (nu = 1/Re),
# positive = attached flow in +x.
C = internal_vectors(os.path.join(case, "0", "C"))
U = internal_vectors(os.path.join(case, tlast, "U"))
xs, ys = hill.columns(nx)
dx = hill.LX / nx
first = [None] * nx
for k, c in enumerate(C):
    i = min(int(c[0] / dx), nx - 1)
    if first[i] is None or c[1] < C[first[i]][1]:
        first[i] = k
wss = patch_vectors(os.path.join(case, tlast, "wallShearStress"), "bottomWall")
wall = []
maxdiff = 0.0
for i in range(nx):
    tx, ty = xs[i + 1] - xs[i], ys[i + 1] - ys[i]
    L = (tx * tx + ty * ty) ** 0.5
    tx, ty = tx / L, ty / L
    nxv, nyv = -ty, tx                       # into the fluid
    fx, fy = (xs[i] + xs[i + 1]) / 2, (ys[i] + ys[i + 1]) / 2
    c, u = C[first[i]], U[first[i]]
    d = (c[0] - fx) * nxv + (c[1] - fy) * nyv
    tau = nu * (u[0] * tx + u[1] * ty) / d
    # OpenFOAM's wallShearStress is the stress on the fluid: opposite sign
    tauFoam = -(wss[i][0] * tx + wss[i][1] * ty)
    maxdiff = max(maxdiff, abs(tau - tauFoam))
    wall.append((fx, tau))
with open(os.path.join(resdir, "wall_%s.csv" % tag), "w") as f:
    f.write("xh,tauw\n")
    for r in wall:
        f.write("%.10g,%.10g\n" % r)
tauMax = max(abs(t) for _, t in wall)

# sign changes (linear interpolation between wall-face centres)
cross = []
for k in range(nx - 1):
    (x0, t0), (x1, t1) = wall[k], wall[k + 1]
    if (t0 > 0) != (t1 > 0):
        xc = x0 - t0 * (x1 - x0) / (t1 - t0)
        cross.append(("sep" if t0 > 0 else "reatt", xc))
seps = [x for k, x in cross if k == "sep"]
reatts = [x for k, x in cross if k == "reatt"]
sep = seps[0] if seps else float("nan")
reatt = min([x for x in reatts if x > sep], default=float("nan"))

print("  %s: %s iterations (converged: %s), last initial residuals %s"
      % (tag, iterations, converged,
         ", ".join("%s %.2g" % kv for kv in sorted(lastRes.items()))))
print("  crest bulk velocity %.6f U_b (x = 0), outflow/inflow - 1 = %.2e,"
      " mean pressure gradient %.6g U_b^2/h" % (Ubulk, Qout / Qin - 1, gradP))
print("  wall shear sign changes: %s"
      % ", ".join("%s %.4f" % kv for kv in cross))
print("  separation x/h = %.4f, reattachment x/h = %.4f" % (sep, reatt))
print("  tauw vs OpenFOAM wallShearStress: max |diff| = %.3g (max |tauw| %.3g)"
      % (maxdiff, tauMax))
if not converged:
    print("  WARNING: residualControl not met")
if abs(Ubulk - 1) > 0.005:
    print("  WARNING: crest bulk velocity off by more than 0.5 %")

# ---- summary.csv ----------------------------------------------------------------
header = "Re,mesh,cells,separationXh,reattachmentXh,bulkVelocityCrest," \
         "iterations,solverSeconds,clockSeconds"
sumf = os.path.join(resdir, "summary.csv")
entries = {}
if os.path.exists(sumf):
    for line in open(sumf).read().splitlines()[1:]:
        if line.strip():
            k = line.split(",")
            entries[(float(k[0]), int(k[2]), k[1])] = line
entries[(float(Re), nx * ny, mesh)] = ",".join(
    [Re, mesh, str(nx * ny), "%.4f" % sep, "%.4f" % reatt, "%.6f" % Ubulk,
     str(iterations), cpu, clock])
with open(sumf, "w") as f:
    f.write(header + "\n")
    for k in sorted(entries):
        f.write(entries[k] + "\n")
