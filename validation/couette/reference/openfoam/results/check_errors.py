#!/usr/bin/env python3
"""Max |u - u_exact| / U0 over the cells at each t, for profile_N*.csv here.

Usage: python3 check_errors.py [profile_N20.csv ...]   (default: all N)
Exact: u = U0 y/L + sum_n 2 U0 (-1)^n/(n pi) sin(n pi y/L) exp(-n^2 pi^2 nu t/L^2)
"""
import glob, math, os, sys

nu, L, U0 = 1e-6, 4e-3, 0.5 * 1e-6 / 4e-3


def exact(y, t, terms=2000):
    s = U0 * y / L
    for n in range(1, terms + 1):
        s += (2 * U0 * (-1) ** n / (n * math.pi) * math.sin(n * math.pi * y / L)
              * math.exp(-n * n * math.pi ** 2 * nu * t / L ** 2))
    return s


here = os.path.dirname(os.path.abspath(__file__))
files = sys.argv[1:] or sorted(glob.glob(os.path.join(here, "profile_N*.csv")),
                               key=lambda f: int(f.split("_N")[1].split("_")[0].split(".")[0]))
errs = {}
for f in files:
    err = {}
    for line in open(f).read().splitlines()[1:]:
        t, y, u = map(float, line.split(","))
        err[t] = max(err.get(t, 0.0), abs(u - exact(y, t)) / U0)
    errs[os.path.basename(f)] = err

names = list(errs)
print("t," + ",".join(names))
for t in sorted(errs[names[0]]):
    print("%g," % t + ",".join("%.3e" % errs[n][t] for n in names))
