#!/usr/bin/env python3
"""sphSuite: surge front z(t) and residual column height h(t) of the
Martin & Moyce dam break from an OpenFOAM (interFoam) case.

Usage: sampleFront.py <case> <a> <csv>

Reads the ascii cell centres <case>/0/C (postProcess -func writeCellCentres
-time 0) and alpha.water of every time directory, and writes <csv> with
    t,T,z,Z,h,H      T = t sqrt(2 g / a), Z = z/a, H = h/a   (g = 9.81)

Definitions (square uniform cells of size d, alpha = alpha.water):
  z: in the first cell row above the floor (centres y = d/2), take the cell
     of largest x with alpha >= 0.5, i; z is the linear interpolation of the
     alpha = 0.5 crossing between the centres of cell i and its right
     neighbour i+1:  z = x_i + d (alpha_i - 0.5)/(alpha_i - alpha_{i+1})
     (z = x_i if i is the last cell of the row). At t = 0 this gives z = a.
  h: the same in the first cell column at the left wall (centres x = d/2),
     upwards: cell of largest y with alpha >= 0.5, interpolated to the 0.5
     crossing with the cell above. At t = 0, h = 2a.
Plain python3, no numpy.
"""
import math
import os
import re
import sys

G = 9.81


def internalField(path):
    """internalField of an ascii vol field: list of floats (scalar) or of
    tuples (vector); 'uniform' fields are returned as (value, None)."""
    text = open(path).read()
    m = re.search(r'internalField\s+nonuniform\s+List<(scalar|vector)>\s*'
                  r'(\d+)\s*\(', text)
    if not m:
        m = re.search(r'internalField\s+uniform\s+([-+0-9.eE]+)\s*;', text)
        if m:
            return float(m.group(1)), None
        sys.exit("cannot parse internalField in " + path)
    kind, n = m.group(1), int(m.group(2))
    body = text[m.end():]
    if kind == 'scalar':
        vals = body.split(None, n)[:n]
        out = [float(v) for v in vals]
    else:
        num = r'([-+0-9.eE]+)'
        vecs = re.findall(r'\(\s*' + num + r'\s+' + num + r'\s+' + num +
                          r'\s*\)', body, )[:n]
        out = [tuple(map(float, v)) for v in vecs]
    if len(out) != n:
        sys.exit("short internalField in " + path)
    return out, n


def crossing(cells, alpha):
    """cells: list of (coordinate, cell index) sorted by coordinate.
    Interpolated 0.5 crossing after the last cell with alpha >= 0.5;
    nan if no cell is wet."""
    last = None
    for k, (s, c) in enumerate(cells):
        if alpha[c] >= 0.5:
            last = k
    if last is None:
        return float('nan')
    s0, c0 = cells[last]
    if last + 1 == len(cells):
        return s0
    s1, c1 = cells[last + 1]
    a0, a1 = alpha[c0], alpha[c1]
    return s0 + (s1 - s0) * (a0 - 0.5) / (a0 - a1)


def main():
    case, a, csvName = sys.argv[1], float(sys.argv[2]), sys.argv[3]
    C, n = internalField(os.path.join(case, '0', 'C'))
    d = min(c[1] for c in C) * 2.0            # cell size (first row y = d/2)
    row = sorted((c[0], i) for i, c in enumerate(C) if abs(c[1] - d / 2) < d / 4)
    col = sorted((c[1], i) for i, c in enumerate(C) if abs(c[0] - d / 2) < d / 4)
    if not row or not col:
        sys.exit("no first row/column found")

    times = []
    for name in os.listdir(case):
        try:
            t = float(name)
        except ValueError:
            continue
        if os.path.exists(os.path.join(case, name, 'alpha.water')):
            times.append((t, name))
    times.sort()

    scale = math.sqrt(2.0 * G / a)
    with open(csvName, 'w') as f:
        f.write('t,T,z,Z,h,H\n')
        for t, name in times:
            alpha, m = internalField(os.path.join(case, name, 'alpha.water'))
            if m is None:
                alpha = [alpha] * n
            elif m != n:
                sys.exit("alpha.water size %d != %d cells in %s" % (m, n, name))
            z = crossing(row, alpha)
            h = crossing(col, alpha)
            f.write('%.6g,%.6g,%.7g,%.6g,%.7g,%.6g\n'
                    % (t, t * scale, z, z / a, h, h / a))
    print("  wrote %s (%d times, cell size %.6g m, %d x %d cells)"
          % (csvName, len(times), d, len(row), len(col)))


if __name__ == '__main__':
    main()
