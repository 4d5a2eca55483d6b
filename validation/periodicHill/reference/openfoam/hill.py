#!/usr/bin/env python3
"""sphSuite periodic hill: geometry (ERCOFTAC UFR 3-30 hill polynomial) and
the blockMeshDict generator for the OpenFOAM reference runs.

Lengths are in units of the hill height h (h = 1); the crest is at x = 0 and
x = 9, the flat top wall at y = 3.035.  See
/work/shared/reference/periodic-hill-geometry.md.

Usage:  python3 hill.py <nx> <ny> <grading> <blockMeshDict> <sampleLines>
        writes the blockMeshDict and the sample-line list for the profiles,
        and prints "<meshArea> <exactArea>" (domain area per unit depth, h^2).
"""
import sys

H_MM = 28.0            # hill height of the original geometry [mm]
LX = 9.0               # period [h]
YTOP = 3.035           # top wall [h]
DEPTH = 0.1            # thickness of the single cell layer in z [h]

# h(x) pieces for 0 <= x <= 54 mm: (x_lo, x_hi, a0, a1, a2, a3), x in mm
PIECES = [
    (0.0, 9.0, 28.0, 0.0, 6.775070969851e-3, -2.124527775800e-3),
    (9.0, 14.0, 25.07355893131, 0.9754803562315, -0.1016116352781,
     1.889794677828e-3),
    (14.0, 20.0, 25.79601052357, 0.8206693007457, -9.055370274339e-2,
     1.626510569859e-3),
    (20.0, 30.0, 40.46435022819, -1.379581654948, 1.945884504128e-2,
     -2.070318932190e-4),
    (30.0, 40.0, 17.92461334664, 0.8743920332081, -5.567361123058e-2,
     6.277731764683e-4),
    (40.0, 54.0, 56.39011190988, -2.010520359035, 1.644919857549e-2,
     2.674976141766e-5),
]


def _hill_mm(x):
    """Hill height [mm] at x [mm], 0 <= x <= 54 (min/max clips included)."""
    for lo, hi, a0, a1, a2, a3 in PIECES:
        if x <= hi:
            y = a0 + a1 * x + a2 * x * x + a3 * x ** 3
            if lo == 0.0:
                y = min(28.0, y)
            if hi == 54.0:
                y = max(0.0, y)
            return y
    return 0.0


def wall(xh):
    """Lower-wall height y_w(x) in h for 0 <= x <= 9 (x in h)."""
    x = xh * H_MM
    if x < 0.0 or x > LX * H_MM + 1e-12:
        raise ValueError("x outside [0, 9h]")
    if x > 126.0:                 # second half mirrors the first
        x = 252.0 - x
    if x > 54.0:
        return 0.0
    return _hill_mm(x) / H_MM


def exact_area(n=200000):
    """Domain area per unit depth [h^2], composite Simpson on each piece."""
    def simpson(f, a, b, m):
        s = f(a) + f(b)
        dx = (b - a) / m
        for k in range(1, m):
            s += (4 if k % 2 else 2) * f(a + k * dx)
        return s * dx / 3
    hillArea = 0.0
    for lo, hi, *_ in PIECES:    # each piece is smooth except at the clips
        hillArea += simpson(lambda x: _hill_mm(x), lo, hi, 2000) / H_MM ** 2
    return LX * YTOP - 2 * hillArea


def columns(nx):
    """Column x positions (uniform in x) and wall heights."""
    xs = [LX * i / nx for i in range(nx + 1)]
    xs[-1] = LX
    return xs, [wall(x) for x in xs]


def mesh_area(nx):
    """Area of the meshed (polygonal) domain, trapezoid rule on the columns."""
    xs, ys = columns(nx)
    return sum((xs[i + 1] - xs[i]) * (2 * YTOP - ys[i] - ys[i + 1]) / 2
               for i in range(nx))


def write_blockMeshDict(nx, ny, grading, path):
    """One block per cell column: vertical column lines at uniform x, the
    lower wall the polygon through the hill polynomial at the column
    positions, ny cells from wall to top wall graded symmetrically towards
    both walls (expansion ratio `grading` from the wall to mid-height)."""
    xs, ys = columns(nx)
    g = float(grading)
    out = []
    w = out.append
    w("/*--------------------------------*- C++ -*----------------------------------*\\\n")
    w("  sphSuite validation reference case - written by hill.py (Allrun)\n")
    w("\\*---------------------------------------------------------------------------*/\n")
    w("FoamFile\n{\n    version     2.0;\n    format      ascii;\n"
      "    class       dictionary;\n    location    \"system\";\n"
      "    object      blockMeshDict;\n}\n")
    w("// Periodic hill, lengths in h. %d x %d cells, one block per column,\n"
      "// wall-normal grading %g (wall to mid-height, both walls).\n\n"
      % (nx, ny, g))
    w("scale 1;\n\nvertices\n(\n")
    # vertex numbering: column i -> 4 i + (0 bottom z0, 1 top z0,
    #                                       2 bottom z1, 3 top z1)
    for i in range(nx + 1):
        w("    (%.15g %.15g 0)\n" % (xs[i], ys[i]))
        w("    (%.15g %.15g 0)\n" % (xs[i], YTOP))
        w("    (%.15g %.15g %.15g)\n" % (xs[i], ys[i], DEPTH))
        w("    (%.15g %.15g %.15g)\n" % (xs[i], YTOP, DEPTH))
    w(");\n\nblocks\n(\n")
    ygrad = "((0.5 0.5 %.15g) (0.5 0.5 %.15g))" % (g, 1.0 / g)
    for i in range(nx):
        a, b = 4 * i, 4 * (i + 1)
        # hex: (x0y0z0 x1y0z0 x1y1z0 x0y1z0  x0y0z1 x1y0z1 x1y1z1 x0y1z1)
        w("    hex (%d %d %d %d %d %d %d %d) (1 %d 1) simpleGrading (1 %s 1)\n"
          % (a, b, b + 1, a + 1, a + 2, b + 2, b + 3, a + 3, ny, ygrad))
    w(");\n\nedges ();\n\nboundary\n(\n")
    w("    bottomWall\n    {\n        type wall;\n        faces\n        (\n")
    for i in range(nx):
        a, b = 4 * i, 4 * (i + 1)
        w("            (%d %d %d %d)\n" % (a, a + 2, b + 2, b))
    w("        );\n    }\n")
    w("    topWall\n    {\n        type wall;\n        faces\n        (\n")
    for i in range(nx):
        a, b = 4 * i, 4 * (i + 1)
        w("            (%d %d %d %d)\n" % (a + 1, b + 1, b + 3, a + 3))
    w("        );\n    }\n")
    n = 4 * nx
    w("    crestInlet          // x = 0, periodic partner of crestOutlet\n"
      "    {\n        type cyclic;\n        neighbourPatch crestOutlet;\n"
      "        faces ((0 2 3 1));\n    }\n")
    w("    crestOutlet         // x = 9h\n"
      "    {\n        type cyclic;\n        neighbourPatch crestInlet;\n"
      "        faces ((%d %d %d %d));\n    }\n" % (n, n + 1, n + 3, n + 2))
    w("    frontAndBack\n    {\n        type empty;\n        faces\n        (\n")
    for i in range(nx):
        a, b = 4 * i, 4 * (i + 1)
        w("            (%d %d %d %d)\n" % (a, a + 1, b + 1, b))
        w("            (%d %d %d %d)\n" % (a + 2, b + 2, b + 3, a + 3))
    w("        );\n    }\n);\n\nmergePatchPairs ();\n\n"
      "// ************************************************************************* //\n")
    with open(path, "w") as f:
        f.write("".join(out))


PROFILE_X = (0.05, 0.5, 1, 2, 3, 4, 5, 6, 7, 8)   # profile stations [h]
NPROFILE = 100                                     # intervals per profile


def mesh_wall(nx, xh):
    """Lower-wall height of the meshed (polygonal) wall at x [h]."""
    xs, ys = columns(nx)
    i = min(max(int(xh / LX * nx), 0), nx - 1)
    return ys[i] + (ys[i + 1] - ys[i]) * (xh - xs[i]) / (xs[i + 1] - xs[i])


def write_sampleLines(nx, path):
    """uniform sets at PROFILE_X: NPROFILE - 1 points strictly inside the
    fluid, y_k = y_w + k (y_top - y_w)/NPROFILE, k = 1 .. NPROFILE - 1 (the
    two wall points, u = 0, are added by postprocess.py)."""
    with open(path, "w") as f:
        f.write("// written by hill.py: profile lines, mid-plane z\n")
        for xh in PROFILE_X:
            yw = mesh_wall(nx, xh)
            d = (YTOP - yw) / NPROFILE
            f.write("x%g { type uniform; axis xyz; start (%.15g %.15g %g); "
                    "end (%.15g %.15g %g); nPoints %d; }\n"
                    % (xh, xh, yw + d, DEPTH / 2, xh, YTOP - d, DEPTH / 2,
                       NPROFILE - 1))


if __name__ == "__main__":
    if len(sys.argv) != 6:
        sys.exit(__doc__)
    nx, ny = int(sys.argv[1]), int(sys.argv[2])
    write_blockMeshDict(nx, ny, float(sys.argv[3]), sys.argv[4])
    write_sampleLines(nx, sys.argv[5])
    print(repr(mesh_area(nx)), repr(exact_area()))
