#!/usr/bin/env python3
"""Max |u - u_exact| / u_max over the cells at each t, for profile_Re*_N*.csv.

Usage: python3 check_errors.py [profile_Re5_N40.csv ...]   (default: all here)
u_max = Re nu / L, F = 8 nu u_max / L^2, exact:
u = F/(2 nu) y (L - y)
    - sum_n 4 F L^2/(nu pi^3 (2n+1)^3) sin((2n+1) pi y/L) exp(-(2n+1)^2 pi^2 nu t/L^2)
"""
import glob, math, os, re, sys

nu, L = 1e-6, 4e-3


def exact(y, t, F, terms=1000):
    s = F / (2 * nu) * y * (L - y)
    for n in range(terms):
        k = 2 * n + 1
        s -= (4 * F * L ** 2 / (nu * math.pi ** 3 * k ** 3) * math.sin(k * math.pi * y / L)
              * math.exp(-k * k * math.pi ** 2 * nu * t / L ** 2))
    return s


def key(f):
    m = re.findall(r'Re([0-9.]+(?:e[+-]?\d+)?)_N(\d+)', f)[-1]   # also runs/Re5_N40*/
    return float(m[0]), int(m[1])


here = os.path.dirname(os.path.abspath(__file__))
files = sys.argv[1:] or sorted(glob.glob(os.path.join(here, "profile_Re*_N*.csv")), key=key)
errs = {}
for f in files:
    Re = key(f)[0]
    umax = Re * nu / L
    F = 8 * nu * umax / L ** 2
    err = {}
    for line in open(f).read().splitlines()[1:]:
        t, y, u = map(float, line.split(","))
        err[t] = max(err.get(t, 0.0), abs(u - exact(y, t, F)) / umax)
    errs[os.path.relpath(f, here) if sys.argv[1:] else os.path.basename(f)] = err

names = list(errs)
print("t," + ",".join(names))
for t in sorted(errs[names[0]]):
    print("%g," % t + ",".join("%.3e" % errs[n][t] for n in names))
