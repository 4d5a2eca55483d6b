#!/usr/bin/env python3
"""interFoam's gauges in the SPH runs' file formats, so that ../../compare reads them unchanged.

  toSphFormat.py CASE      writes CASE/postProcessing/heights/0/height.csv (time,height0,height1:
                           H2, H4) and CASE/postProcessing/pressure/0/p.csv (time,probe0,probe1:
                           P1, P3)

Heights: the sets H2 and H4 (alpha.water on a vertical line, z from 0 to 1) written every 10 ms;
the height is the highest z where alpha.water crosses 1/2 going up (linear between the samples),
the SPH gauge's rule (interfaceHeight: the highest point where the fluid fraction reaches 1/2);
0 when no sample reaches 1/2. Pressures: the probes' p (interFoam's p = p_rgh + rho g.x, the
atmosphere's p0 = 0, so gauge pressure) at every time step.
"""
import os
import sys


def height(path):
    """The highest z where alpha.water crosses 1/2 on one sampled line (raw: z ... alpha)."""
    z, a = [], []
    for line in open(path):
        if line.strip() and not line.startswith("#"):
            cols = line.split()
            z.append(float(cols[0]))
            a.append(float(cols[-1]))
    for k in range(len(z) - 1, -1, -1):
        if a[k] >= 0.5:
            if k + 1 < len(z):
                return z[k] + (a[k] - 0.5) / (a[k] - a[k + 1]) * (z[k + 1] - z[k])
            return z[k]
    return 0.0


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    case = sys.argv[1]
    sets = os.path.join(case, "postProcessing", "heights")
    times = sorted((float(t), t) for t in os.listdir(sets) if t.replace(".", "", 1).isdigit())
    if not times:
        sys.exit(f"toSphFormat.py: {sets}: no sampled times")
    out = os.path.join(sets, "0")
    rows = []
    for t, name in times:
        files = [os.path.join(sets, name, f"{g}_alpha.water.xy") for g in ("H2", "H4")]
        if all(os.path.exists(f) for f in files):
            rows.append((t, height(files[0]), height(files[1])))
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "height.csv"), "w") as f:
        f.write("# Line 0 from (0.992 0 0) up to z = 1, threshold 0.5 (interFoam alpha.water)\n")
        f.write("# Line 1 from (2.638 0 0) up to z = 1, threshold 0.5 (interFoam alpha.water)\n")
        f.write("time,height0,height1\n")
        for t, h2, h4 in rows:
            f.write(f"{t:.6g},{h2:.6g},{h4:.6g}\n")
    probes = os.path.join(case, "postProcessing", "pressure", "0")
    with open(os.path.join(probes, "p")) as src, open(os.path.join(probes, "p.csv"), "w") as dst:
        header = [line for line in src if line.startswith("# Probe")]
        src.seek(0)
        for line in header:
            dst.write(line)
        dst.write("time,probe0,probe1\n")
        for line in src:
            if line.strip() and not line.startswith("#"):
                dst.write(",".join(line.split()) + "\n")
    print(f"  heights: {len(rows)} samples, pressures -> {out}/height.csv, {probes}/p.csv")


main()
