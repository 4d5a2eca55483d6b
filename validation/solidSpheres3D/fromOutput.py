#!/usr/bin/env python3
"""The spheres' linear momentum and body velocities measured from a run's output files (the
.vtp of every written time, read with python/sphsuite), independently of the solver's own
monitors: P(t) = sum m U over all particles, each body's centre-of-mass velocity. Prints one row
per written time and, last, 'momentumErrorFromVtp,<max_t |P(t) - P(0)| / sum m |U(0)|>'.
Usage: fromOutput.py CASE_DIR"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
import numpy  # noqa: E402
import sphsuite  # noqa: E402


def main():
    run = sphsuite.Series(sys.argv[1])
    first = run.at(run.times[0])
    m0, u0 = first["m"], first["U"]
    scale = float(numpy.sum(m0 * numpy.linalg.norm(u0, axis=1)))
    p0 = numpy.sum(m0[:, None] * u0, axis=0)
    worst = 0.0
    print("time,Px,Py,Pz,Ux0,Ux1")
    for t in run.times:
        s = run.at(t)
        m, u, body = s["m"], s["U"], s["body"]
        p = numpy.sum(m[:, None] * u, axis=0)
        worst = max(worst, float(numpy.linalg.norm(p - p0)) / scale)
        ux = [float(numpy.sum(m[body == b] * u[body == b, 0]) / numpy.sum(m[body == b]))
              for b in (0, 1)]
        print(f"{t:.9g},{p[0]:.17g},{p[1]:.17g},{p[2]:.17g},{ux[0]:.9g},{ux[1]:.9g}")
    print(f"momentumErrorFromVtp,{worst:.9g}")


if __name__ == "__main__":
    main()
