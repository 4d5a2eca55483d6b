#!/usr/bin/env python3
"""sphSuite: summary tables of the OpenFOAM dam-break front (for README.md).

Usage: frontTable.py [results dir] [Martin & Moyce csv]
Prints (markdown) Z = z/a and H = h/a at T = 0.5 ... 3 for every
results/front_N*.csv, the relative differences between successive meshes,
and, for each Martin & Moyce (1952, n^2 = 2) point with Z <= 7 (before the
simulated front reaches the far wall at Z = 8), the simulated Z at the same T
and the time lag dT = T_exp - T_sim(Z_exp). Linear interpolation in T.
Plain python3.
"""
import glob
import os
import re
import sys

here = os.path.dirname(os.path.abspath(__file__))
resDir = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, 'results')
mmName = sys.argv[2] if len(sys.argv) > 2 else os.path.join(
    here, '..', '..', '..', '..', '..', 'shared', 'reference',
    'martin-moyce-1952-n2-2.csv')
if not os.path.exists(mmName):
    mmName = '/work/shared/reference/martin-moyce-1952-n2-2.csv'


def readCsv(name):
    rows = []
    head = None
    for line in open(name):
        line = line.strip()
        if not line or line.startswith('#'):
            continue
        if head is None:
            head = line.split(',')
            continue
        rows.append(dict(zip(head, map(float, line.split(',')))))
    return rows


def interp(xs, ys, x):
    for k in range(len(xs) - 1):
        if xs[k] <= x <= xs[k + 1]:
            w = (x - xs[k]) / (xs[k + 1] - xs[k])
            return ys[k] + w * (ys[k + 1] - ys[k])
    return float('nan')


def firstCrossing(ts, zs, z):
    """T at which the (nearly monotone) front first reaches Z = z."""
    for k in range(len(zs) - 1):
        if zs[k] <= z <= zs[k + 1] and zs[k + 1] > zs[k]:
            return ts[k] + (z - zs[k]) / (zs[k + 1] - zs[k]) * (ts[k + 1] - ts[k])
    return float('nan')


meshes = []
for name in glob.glob(os.path.join(resDir, 'front_N*.csv')):
    n = int(re.search(r'front_N(\d+)\.csv', name).group(1))
    rows = readCsv(name)
    meshes.append((n, [r['T'] for r in rows], [r['Z'] for r in rows],
                   [r['H'] for r in rows]))
meshes.sort()
Ts = [0.5, 1.0, 1.5, 2.0, 2.5, 3.0]
mm = readCsv(mmName)

for col, label in ((2, 'Z = z/a'), (3, 'H = h/a')):
    print('\n%s at T:\n' % label)
    print('| T | ' + ' | '.join('N%d' % m[0] for m in meshes) +
          ''.join(' | N%d/N%d - 1' % (meshes[k + 1][0], meshes[k][0])
                  for k in range(len(meshes) - 1)) +
          (' | Martin & Moyce' if col == 2 else '') + ' |')
    print('|---' * (1 + 2 * len(meshes) - 1 + (col == 2)) + '|')
    for T in Ts:
        v = [interp(m[1], m[col], T) for m in meshes]
        cells = ['%.3f' % x for x in v]
        cells += ['%+.1f%%' % (100 * (v[k + 1] / v[k] - 1))
                  for k in range(len(v) - 1)]
        if col == 2:
            e = interp([r['T'] for r in mm], [r['Z'] for r in mm], T)
            cells.append('%.3f' % e if e == e else '-')
        print('| %.1f | ' % T + ' | '.join(cells) + ' |')

print('\nMartin & Moyce points (Z <= 7): simulated Z at T_exp, and the lag '
      'dT = T_exp - T_sim(Z_exp):\n')
print('| T_exp | Z_exp | ' + ' | '.join('Z N%d | dT N%d' % (m[0], m[0])
                                        for m in meshes) + ' |')
print('|---|---' + '|---|---' * len(meshes) + '|')
for r in mm:
    if r['Z'] > 7:
        continue
    cells = []
    for m in meshes:
        cells.append('%.3f' % interp(m[1], m[2], r['T']))
        cells.append('%.3f' % (r['T'] - firstCrossing(m[1], m[2], r['Z'])))
    print('| %.3f | %.3f | ' % (r['T'], r['Z']) + ' | '.join(cells) + ' |')
