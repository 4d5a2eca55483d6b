#!/usr/bin/env python3
"""summarize.py RESULTS_DIR [README]: the accuracy-versus-cost tables and plots from RESULTS_DIR/*.csv.

Writes RESULTS_DIR/summary.md (one table per scene, and the time to be within 1%) and, when
gnuplot is installed, RESULTS_DIR/<scene>.png (log-log error against wall time, every method
and variant on the same axes). With README, the same tables replace the part of README between
the lines '<!-- tables begin -->' and '<!-- tables end -->' (images linked as results/<scene>.png).

Time to 1%: along each (method, variant) series in order of resolution, the first run whose
error is <= 1% is found; the time is interpolated on the straight log-log line between it and
the previous run (log time linear in log error). If the coarsest run is already within 1% the
answer is "<= its time"; if no run is, "not reached in the range run". Errors of exactly 0 (a
run measured against itself: the finest mesh of a self-convergence series) are listed but not
plotted or used.
"""
import csv
import math
import os
import subprocess
import sys

SCENES = ["couette", "poiseuille", "damBreak", "periodicHill", "ringCollision", "oscillatingPlate"]
TARGET = 0.01
COLOURS = {"default": "dark-violet", "OpenFOAM": "red", "leapfrog": "dark-cyan", "safety0.5": "dark-orange",
           "noXsph": "forest-green", "predictorCorrector": "dark-cyan"}

TITLES = {
    "couette": "Couette, Re 0.5",
    "poiseuille": "Poiseuille",
    "damBreak": "Dam break (front vs interFoam 50/a)",
    "periodicHill": "Periodic hill (profiles vs simpleFoam 200x100)",
    "ringCollision": "Ring collision (rebound speed, self-convergence)",
    "oscillatingPlate": "Oscillating plate (period vs thin-plate theory)",
}


def number(s):
    try:
        v = float(s)
        return v if math.isfinite(v) else None
    except (TypeError, ValueError):
        return None


def resolution_key(r):
    """Sort key, coarse to fine: N, a/n, H/dx grow with resolution; dx and 'nx x ny' handled."""
    if "x" in r["resolution"]:
        return float(r["resolution"].split("x")[0])
    v = number(r["resolution"]) or 0.0
    return 1.0 / v if 0 < v < 1 else v  # a spacing (ring dx in m): finer is smaller


def time_to_target(rows, column):
    pts = [(number(r[column]), number(r["error"])) for r in sorted(rows, key=resolution_key)]
    pts = [(t, e) for t, e in pts if t is not None and e is not None and t > 0 and e > 0]
    if not pts:
        return "no measured run"
    if pts[0][1] <= TARGET:
        return "<= %s (within 1%% already at the coarsest run, error %s)" % (fmt_t(pts[0][0]), pct(pts[0][1]))
    for (t0, e0), (t1, e1) in zip(pts, pts[1:]):
        if e1 <= TARGET < e0:
            f = (math.log(TARGET) - math.log(e0)) / (math.log(e1) - math.log(e0))
            return "%s (interpolated)" % fmt_t(math.exp(math.log(t0) + f * (math.log(t1) - math.log(t0))))
    best = min(pts, key=lambda p: p[1])
    return "not reached in the range run (best %s at %s)" % (pct(best[1]), fmt_t(best[0]))


def fmt_t(t):
    return "%.3g s" % t


def pct(e):
    return "%.3g%%" % (100 * e)


def series(rows):
    out = {}
    for r in rows:
        out.setdefault((r["method"], r["variant"]), []).append(r)
    return out


def table(rows):
    lines = ["| method | variant | resolution | particles/cells | steps | wall s | CPU s | peak MiB | error |",
             "|---|---|---|---|---|---|---|---|---|"]
    for (method, variant), rs in series(rows).items():
        for r in sorted(rs, key=resolution_key):
            e = number(r["error"])
            err = r["error"] if e is None else ("0 (reference)" if e == 0 else pct(e))
            lines.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                method, variant, r["resolution"], r["count"], r["steps"], r["wall_s"], r["cpu_s"],
                r["peak_MiB"], err))
    return lines


def title(scene, rows):
    t = TITLES.get(scene, scene)
    if scene == "poiseuille":  # the Reynolds number the driver ran, from the rows' notes
        res = {n.split("Re ")[1].split()[0] for n in (r["note"] for r in rows) if "Re " in n}
        if len(res) == 1:
            t += ", Re %s" % res.pop()
    return t


def plot(results, scene, rows):
    sers = [(k, v) for k, v in series(rows).items()
            if any((number(r["error"]) or 0) > 0 and (number(r["wall_s"]) or 0) > 0 for r in v)]
    if not sers:
        return
    datafile = os.path.join(results, scene + ".plotdata")
    with open(datafile, "w") as f:
        for (method, variant), rs in sers:
            f.write("# %s %s\n" % (method, variant))
            for r in sorted(rs, key=resolution_key):
                e, t = number(r["error"]), number(r["wall_s"])
                if e and t and e > 0 and t > 0:
                    f.write("%g %g %s\n" % (t, e, r["resolution"]))
            f.write("\n\n")
    errs = [number(r["error"]) for _, rs in sers for r in rs if (number(r["error"]) or 0) > 0]
    yrange = "set yrange [%g:%g]" % (10 ** math.floor(math.log10(min(errs + [TARGET]) / 1.5)),
                                     10 ** math.ceil(math.log10(max(errs + [TARGET]) * 1.5)))
    plots = []
    for i, ((method, variant), _) in enumerate(sers):
        style = "linespoints pt 7 ps 1.3 lw 2" if variant in ("default", "pimpleFoam", "interFoam", "simpleFoam") \
            else "linespoints pt 6 ps 1.2 lw 1 dt 2"
        if method == "OpenFOAM":
            style = style.replace("pt 7", "pt 5")
        style += " lc rgb '%s'" % COLOURS.get(variant if method == "SPH" else "OpenFOAM", "dark-grey")
        plots.append("'%s' index %d using 1:2 with %s title '%s %s', '' index %d using 1:2:3 with labels offset 1,0.6 font ',8' notitle"
                     % (datafile, i, style, method, variant, i))
    plots.append("0.01 with lines lc rgb 'black' dt 2 lw 1.5 title '1%'")
    script = "\n".join([
        "set terminal pngcairo size 900,620 font ',11'",
        "set output '%s'" % os.path.join(results, scene + ".png"),
        "set logscale xy",
        yrange,
        "set format y '10^{%L}'",
        "set grid",
        "set key outside right top",
        "set xlabel 'wall time [s] (1 thread, shared 2-core machine)'",
        "set ylabel 'error (fraction; metric in %s.csv)'" % scene,
        "set title \"%s\"" % title(scene, rows),
        "plot " + ", ".join(plots),
    ])
    try:
        subprocess.run(["gnuplot"], input=script, text=True, check=True)
    except (OSError, subprocess.CalledProcessError) as e:
        print("summarize: gnuplot failed for %s: %s" % (scene, e), file=sys.stderr)
    finally:
        os.remove(datafile)


def main():
    results = sys.argv[1] if len(sys.argv) > 1 else "results"
    md = ["# Accuracy versus cost", "",
          "Generated by `benchmarks/accuracyCost/run` (summarize.py) from the CSVs in this folder.",
          "Every run on one thread (OMP_NUM_THREADS=1, nice 10), one at a time, on a 2-core machine",
          "shared with other jobs: wall times are inflated by the load; CPU seconds (user + sys) are",
          "the steadier figure. Errors are fractions printed as %; the metric of each scene is in its",
          "CSV's `metric` column and in README.md. OpenFOAM times are of its whole Allrun (mesh,",
          "solver, sampling); the solver's own ExecutionTime is in the CSV's `note` column.", ""]
    found = False
    body = []
    for scene in SCENES:
        path = os.path.join(results, scene + ".csv")
        if not os.path.exists(path):
            continue
        with open(path) as f:
            rows = list(csv.DictReader(f))
        if not rows:
            continue
        found = True
        sec = ["### %s" % scene, "", "Metric: `%s`" % rows[0]["metric"], ""]
        sec += table(rows)
        sec += ["", "Time to be within 1% (log-log interpolation between resolutions):", "",
               "| method | variant | wall | CPU |", "|---|---|---|---|"]
        for (method, variant), rs in series(rows).items():
            sec.append("| %s | %s | %s | %s |" % (method, variant, time_to_target(rs, "wall_s"),
                                                  time_to_target(rs, "cpu_s")))
        sec.append("")
        plot(results, scene, rows)
        if os.path.exists(os.path.join(results, scene + ".png")):
            sec += ["![%s](@%s.png)" % (scene, scene), ""]
        body += sec
    md += [l.replace("### ", "## ", 1).replace("](@", "](") for l in body]
    if len(sys.argv) > 2 and found:
        readme = sys.argv[2]
        text = open(readme).read()
        begin, end = "<!-- tables begin -->", "<!-- tables end -->"
        if begin in text and end in text:
            head, rest = text.split(begin, 1)
            tail = rest.split(end, 1)[1]
            rel = os.path.relpath(results, os.path.dirname(os.path.abspath(readme)))
            block = [l.replace("](@", "](%s/" % rel) for l in body]
            with open(readme, "w") as f:
                f.write(head + begin + "\n\n" + "\n".join(block) + "\n" + end + tail)
        else:
            print("summarize: no table markers in " + readme, file=sys.stderr)
    with open(os.path.join(results, "summary.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    if not found:
        print("summarize: no scene CSV in " + results, file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
