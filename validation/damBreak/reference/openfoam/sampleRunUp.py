#!/usr/bin/env python3
"""sphSuite: run-up on the downstream wall of the closed-tank dam break from an interFoam case.

Usage: sampleRunUp.py <case> <wall x> <csv>

At every time directory: the largest cell-centre height y of the cells with alpha.water >= 0.5
among the three cell columns next to the wall x = <wall x> (validation/damBreak/closedTank takes
the highest fluid particle within 3 dx of the wall face the same way). Writes t,runUp.
Plain python3 (sampleFront.py's field reader).
"""
import os
import sys

from sampleFront import internalField


def main():
    case, wall, csvName = sys.argv[1], float(sys.argv[2]), sys.argv[3]
    C, _ = internalField(os.path.join(case, '0', 'C'))
    d = min(c[1] for c in C) * 2.0            # cell size (first row y = d/2)
    strip = [k for k, c in enumerate(C) if c[0] > wall - 3 * d]
    times = []
    for name in os.listdir(case):
        try:
            times.append((float(name), name))
        except ValueError:
            pass
    with open(csvName, 'w') as f:
        f.write('t,runUp\n')
        for t, name in sorted(times):
            alpha, n = internalField(os.path.join(case, name, 'alpha.water'))
            if n is None:                     # uniform (the 0 directory before setFields)
                continue
            wet = [C[k][1] for k in strip if alpha[k] >= 0.5]
            f.write('%g,%.5f\n' % (t, max(wet) if wet else 0.0))


if __name__ == '__main__':
    main()
