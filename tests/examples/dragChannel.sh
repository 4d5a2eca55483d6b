#!/bin/bash
# The README's example application end to end: dragChannelSPH (poiseuilleSPH's physics plus the
# example term LinearDrag, dv/dt += -k v) on the Poiseuille tutorial, against poiseuilleSPH.
# The start-up problem is linear (u_t = nu u_yy + g - k u, u = 0 at t = 0 and on the walls), so
# its velocity with the drag follows from the one without: u_k(y, t) = int_0^t e^{-k s} u_t(y, s) ds
# (both u_t solve the heat equation from the same start, one damped by e^{-k t}). The check: the
# mean velocity of the drag run at T against that integral over the plain run's monitor rows.
# Usage: dragChannel.sh BUILD_DIR TUTORIAL WORK [k] [T] [tolerance]
#        dragChannel.sh check PLAIN_MONITOR.csv DRAG_MONITOR.csv [k] [tolerance]
#                       only the gate, on two fluidMonitor files (no run)
set -u
source "$(dirname "$0")/../../validation/bin/caseFunctions"

# dragGate PLAIN DRAG k tol: the drag run's mean velocity at its last row against the integral
# over the plain run's rows; 0 if within tol (relative)
dragGate()
{
    local err
    err=$(awk -F, -v k="$3" '
    FNR == 1 { for (c = 1; c <= NF; ++c) if ($c == "meanUx") col = c; next }
    FILENAME == plain { t = $1; u = $col;
                        integral += 0.5 * (exp(-k * t) + exp(-k * tPrev)) * (u - uPrev);
                        tPrev = t; uPrev = u; last = u; next }
    { drag = $col; tEnd = $1 }
    END {
        if (integral == 0) exit 1
        err = (drag - integral) / integral
        printf "t = %g s, k = %g 1/s: mean velocity with drag %.6g, predicted from the plain run %.6g (plain run %.6g)\n", tEnd, k, drag, integral, last > "/dev/stderr"
        printf "%.6g\n", err
    }' plain="$1" "$1" "$2")
    sph_check "drag run's mean velocity against the prediction (relative)" "$err" '|<=|' "$4"
}
if [ "${1:-}" = check ]; then
    dragGate "$2" "$3" "${4:-1}" "${5:-0.003}" 2>&1 && echo OK || exit 1
    exit 0
fi
build=$1 tutorial=$2 work=$3 k=${4:-1} T=${5:-2} tol=${6:-0.003}
rm -rf "$work" && mkdir -p "$work" || exit 1
for run in plain drag; do
    cp -r "$tutorial" "$work/$run" && cd "$work/$run" || exit 1
    rm -rf VTK postProcessing ./*.pvd log.*
    sph_set system/controlDict endTime "$T"
    sph_set system/controlDict writeInterval "$T"
    if [ $run = drag ]; then
        sph_set system/controlDict application dragChannelSPH
        echo "linearDrag $k;" >> system/sphSchemes
        app=$build/tests/dragChannelSPH
    else
        app=$build/bin/poiseuilleSPH
    fi
    "$app" > log 2>&1 || { tail -20 log; echo "FAIL: $run run exited non-zero"; exit 1; }
    grep -q "^End" log || { echo "FAIL: no End in the $run log"; exit 1; }
done
dragGate "$work/plain/postProcessing/fluidMonitor.csv" "$work/drag/postProcessing/fluidMonitor.csv" "$k" "$tol" 2>&1 &&
    echo OK || exit 1
