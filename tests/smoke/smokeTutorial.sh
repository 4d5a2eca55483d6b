#!/bin/bash
# Smoke test of one tutorial: copy it, shorten endTime to END seconds, run APP, and check that
# it exits 0, wrote a .pvd listing at least two .vtp files that exist, and a monitor CSV.
# Usage: smokeTutorial.sh BIN_DIR TUTORIAL_DIR WORK_DIR END
set -u
bin=$1 tutorial=$2 work=$3 end=$4
source "$(dirname "$0")/../../validation/bin/caseFunctions"
name=$(basename "$tutorial")
app=$(sph_get "$tutorial/system/controlDict" application)
rm -rf "$work/$name" && mkdir -p "$work" && cp -r "$tutorial" "$work/$name" && cd "$work/$name" || exit 1
rm -rf VTK postProcessing ./*.pvd log.*
sph_set system/controlDict endTime "$end"
sph_set system/controlDict writeInterval "$(awk -v e="$end" 'BEGIN { print e / 2 }')"
"$bin/$app" > log.$app 2>&1 || { cat log.$app; echo "FAIL: $app exited non-zero"; exit 1; }
grep -q "^End" log.$app || { echo "FAIL: no 'End' in the log"; exit 1; }
pvd=$name.pvd
[ -f "$pvd" ] || { echo "FAIL: no $pvd"; exit 1; }
n=0
for f in $(grep -o 'file="[^"]*"' "$pvd" | cut -d'"' -f2); do
    [ -s "$f" ] || { echo "FAIL: $f listed in $pvd is missing"; exit 1; }
    n=$((n + 1))
done
[ $n -ge 2 ] || { echo "FAIL: $pvd lists $n files"; exit 1; }
[ -s postProcessing/fluidMonitor.csv ] || [ -s postProcessing/solidEnergy.csv ] || { echo "FAIL: no monitor CSV"; exit 1; }
echo "smoke $name: $app ran to t = $end, wrote $n time(s): OK"
