#!/bin/bash
# Function objects end to end: a copy of tutorials/couette with a 'functions' block (probes at
# mid-channel, fieldMinMax, the fluid monitor thinned out) runs to 2 s; the probe's U_x must
# follow the analytic Couette start-up (lib/sph/analytic/ChannelFlow.hpp, Morris et al. 1997
# eq. 21) within 0.5% of the plate speed, the files must have their headers and rows, and a
# restart to 3 s must start postProcessing/<name>/2/, leave the 0/ files as they were and give,
# 0/ and 2/ together, the rows of an uninterrupted run to 3 s byte for byte. Then a
# copy of tutorials/oscillatingPlate with probes, fieldMinMax and the solid's energy monitor every
# 5 steps checks the solid run tail.
# Tolerance: at the tutorial's 40 particles across, the validation's largest error over every
# particle at t = 1 and 2 s is 0.055% and 0.035% of U (validation/couette/results/
# errors_N40.csv; gate 2% before steady state); the Shepard-normalised interpolant adds nothing
# for the near-linear profile at mid-channel. 0.5% is ten times the measured error, four times
# below the gate.
# Usage: functionObjects.sh BIN_DIR TUTORIALS_DIR WORK_DIR
set -u
bin=$(realpath "$1") tutorials=$(realpath "$2") work=$(realpath -m "$3")
export OMP_NUM_THREADS=1
source "$(dirname "$0")/../../validation/bin/caseFunctions"  # sph_check
fail=0
failed=0  # failures so far in the current section
bad() { echo "FAIL: $1"; fail=1; failed=1; }
# ok MESSAGE: the section passed (no failure since the last ok).
ok() { [ $failed -eq 0 ] && echo "ok   $1"; failed=0; }

# makeCouette DIR ENDTIME: the tutorial with checkpoints every second and the functions block.
makeCouette()
{
    rm -rf "$1" && mkdir -p "$work" && cp -r "$tutorials/couette" "$1" || exit 2
    ( cd "$1" && rm -rf VTK postProcessing ./*.pvd checkpoints log.* &&
      sed -i "s/^endTime .*/endTime $2;/; s/^writeInterval .*/writeInterval 1;/" system/controlDict &&
      cat >> system/controlDict ) << 'EOF'
checkpointInterval 1;

functions
{
    midChannel
    {
        type            probes;
        fields          (U p);
        probeLocations  ((1e-3 2e-3) (1e-3 1e-3));
        writeControl    timeStep;
        writeInterval   25;
    }
    minMax
    {
        type            fieldMinMax;
        fields          (U rho);
        writeControl    writeTime;
    }
    fluidMonitor
    {
        type            fluidMonitor;
        writeInterval   10;
    }
}
EOF
}

# --- Couette: probes against the analytic start-up, fieldMinMax, the monitor, a restart.
dir=$work/couette
makeCouette "$dir" 2
cd "$dir" || exit 2
"$bin/couetteSPH" > log 2>&1 || { bad "couetteSPH with functions failed"; tail -5 log; exit 1; }
grep -q "midChannel (probes): 2 point(s), fields U p, every 25 steps" log || bad "the log does not list the probes"
U=postProcessing/midChannel/0/U.csv
[ -f "$U" ] && [ -f postProcessing/midChannel/0/p.csv ] && [ -f postProcessing/minMax/0/fieldMinMax.csv ] ||
    { bad "missing output files: $(find postProcessing -type f | tr '\n' ' ')"; exit 1; }
[ "$(sed -n 1p "$U")" = "# Probe 0 (0.001 0.002)" ] && [ "$(sed -n 2p "$U")" = "# Probe 1 (0.001 0.001)" ] &&
    [ "$(sed -n 3p "$U")" = "time,probe0_Ux,probe0_Uy,probe1_Ux,probe1_Uy" ] || bad "U.csv header: $(head -3 "$U" | tr '\n' '|')"
# Analytic u(y, t) with L = 4e-3 m, U0 = 1.25e-4 m/s, nu = 1e-6 m^2/s; the largest deviation of
# both probes over every row, relative to U0.
worst=$(awk -F, -v L=4e-3 -v U0=1.25e-4 -v nu=1e-6 '
    function couette(y, t,   u, n, e, pi) {
        pi = atan2(0, -1); u = U0 * y / L
        for (n = 1; n < 100000; n++) {
            e = exp(-n * n * pi * pi * nu * t / (L * L)); if (e < 1e-17 && n > 2) break
            u += 2 * U0 * ((n % 2) ? -1 : 1) / (n * pi) * sin(n * pi * y / L) * e
        }
        return u
    }
    /^[0-9]/ { rows++
               for (k = 0; k < 2; k++) { d = ($(2 + 2 * k) - couette(k ? 1e-3 : 2e-3, $1)) / U0
                                         if (d < 0) d = -d; if (d > w) w = d } }
    END { if (rows < 20) print "rows=" rows; else printf "%.6f\n", w }' "$U")
case $worst in
    rows=*) bad "U.csv has too few rows ($worst)" ;;
    *) sph_check "probe U_x error / U0" "$worst" '<=' 0.005 > /dev/null || bad "probe U_x deviates from analytic Couette by $worst U (> 0.005)" ;;
esac
ok "probe U_x against the analytic Couette start-up: largest error $worst U (tolerance 0.005)"
# The last row is the final state (end() writes it): t = 2.
last=$(tail -1 "$U" | cut -d, -f1)
[ "$last" = 2 ] || bad "U.csv ends at t = $last, not at endTime 2"
# fieldMinMax at each written time (0, 1, 2): header + 3 rows; |U| <= U0.
mm=postProcessing/minMax/0/fieldMinMax.csv
[ "$(head -1 $mm)" = "time,magUMin,magUMinX,magUMinY,magUMax,magUMaxX,magUMaxY,rhoMin,rhoMinX,rhoMinY,rhoMax,rhoMaxX,rhoMaxY" ] ||
    bad "fieldMinMax.csv header: $(head -1 $mm)"
[ "$(cut -d, -f1 $mm | tail -n +2 | tr '\n' ' ')" = "0 1 2 " ] || bad "fieldMinMax.csv times: $(cut -d, -f1 $mm | tr '\n' ' ')"
awk -F, 'NR > 1 && !($5 <= 1.25e-4 * 1.001 && $5 >= 0.5e-4 * (NR > 2)) { exit 1 }' $mm || bad "fieldMinMax |U|max out of range"
# The monitor every 10 steps.
steps=$(awk -F, 'NR > 1 { if ($2 % 10 != 0) odd++ } END { print odd + 0 }' postProcessing/fluidMonitor.csv)
[ "$(awk -F, 'NR == 2 { print $2 }' postProcessing/fluidMonitor.csv)" = 10 ] && [ "$steps" -le 1 ] ||
    bad "fluidMonitor.csv is not every 10 steps"
ok "couette: probes, fieldMinMax and the monitor every 10 steps written"

# Restart to 3 s: a new folder 2/, the 0/ files untouched.
before=$(md5sum postProcessing/midChannel/0/*.csv postProcessing/minMax/0/*.csv)
sed -i 's/^endTime .*/endTime 3;/' system/controlDict
"$bin/couetteSPH" -restart > log.restart 2>&1 || { bad "the restart failed"; tail -5 log.restart; }
[ "$(md5sum postProcessing/midChannel/0/*.csv postProcessing/minMax/0/*.csv)" = "$before" ] ||
    bad "the restart changed the files of the first run"
R=postProcessing/midChannel/2/U.csv
if [ -f "$R" ]; then
    first=$(awk -F, '/^[0-9]/ { print $1; exit }' "$R")
    sph_check "first restarted probe time" "$first" '>' 2 > /dev/null || bad "the restarted U.csv starts at t = $first, not after 2"
    [ "$(tail -1 "$R" | cut -d, -f1)" = 3 ] || bad "the restarted U.csv does not end at 3"
    [ "$(head -3 "$R")" = "$(head -3 "$U")" ] || bad "the restarted U.csv has another header"
    [ "$(cut -d, -f1 postProcessing/minMax/2/fieldMinMax.csv | tail -n +2 | tr '\n' ' ')" = "3 " ] ||
        bad "the restarted fieldMinMax.csv rows: $(cut -d, -f1 postProcessing/minMax/2/fieldMinMax.csv | tr '\n' ' ')"
else
    bad "no $R after the restart"
fi
ok "couette restart: postProcessing/midChannel/2/ and minMax/2/ started, 0/ unchanged"

# The restarted run's rows are the uninterrupted run's (0/ then 2/; the row of the first run's
# end at t = 2 aside, which the uninterrupted run need not have).
makeCouette "$work/couetteStraight" 3
( cd "$work/couetteStraight" && "$bin/couetteSPH" > log 2>&1 ) || bad "the uninterrupted couette run failed"
rows() { grep -h '^[0-9]' "$@" | grep -v '^2,'; }
for f in midChannel/%/U.csv midChannel/%/p.csv minMax/%/fieldMinMax.csv; do
    a=$(rows "$work/couetteStraight/postProcessing/${f/\%/0}")
    b=$(rows "$dir/postProcessing/${f/\%/0}" "$dir/postProcessing/${f/\%/2}")
    [ -n "$a" ] && [ "$a" = "$b" ] || bad "${f/\%/*}: the restarted rows differ from the uninterrupted run's"
done
[ "$(rows "$work/couetteStraight/postProcessing/fluidMonitor.csv")" = "$(rows "$dir/postProcessing/fluidMonitor.csv")" ] ||
    bad "fluidMonitor.csv: the restarted rows differ from the uninterrupted run's"
ok "couette restart: the rows of 0/ and 2/ are the uninterrupted run's, byte for byte"

# --- The solid run tail: oscillating plate, 100 steps.
dir=$work/oscillatingPlate
rm -rf "$dir" && cp -r "$tutorials/oscillatingPlate" "$dir" && cd "$dir" || exit 2
rm -rf VTK postProcessing ./*.pvd checkpoints log.*
sed -i 's/^endTime .*/endTime 0.002;/; s/^writeInterval .*/writeInterval 0.001;/' system/controlDict
cat >> system/controlDict << 'EOF'
functions
{
    tip       { type probes; fields (U); probeLocations ((0.19 0)); }
    minMax    { type fieldMinMax; fields (p U); writeControl runTime; writeInterval 0.0005; }
    solidEnergy { type solidEnergy; writeInterval 5; }
}
EOF
"$bin/oscillatingPlateSPH" > log 2>&1 || { bad "oscillatingPlateSPH with functions failed"; tail -5 log; }
n=$(($(wc -l < postProcessing/tip/0/U.csv) - 2))
steps=$(awk -F, 'END { print $2 }' postProcessing/solidEnergy.csv)
[ "$n" -eq $((steps + 1)) ] || bad "tip/0/U.csv has $n rows for $steps steps (+ the initial state)"
awk -F, 'NR > 2 && $2 % 5 != 0 && NR < rows { exit 1 }' rows="$(wc -l < postProcessing/solidEnergy.csv)" postProcessing/solidEnergy.csv ||
    bad "solidEnergy.csv is not every 5 steps"
[ "$(wc -l < postProcessing/minMax/0/fieldMinMax.csv)" -ge 5 ] || bad "minMax/0/fieldMinMax.csv: too few rows"
ok "oscillatingPlate: probes, fieldMinMax and solidEnergy every 5 steps written"
[ "$fail" -eq 0 ] && echo "function objects: all checks passed" || echo "function objects: FAILED"
exit $fail
