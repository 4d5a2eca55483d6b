#!/bin/bash
# Exact restart, end to end: a tutorial run from 0 to END in one go (A) and the same run stopped
# at END/2 and continued from its checkpoint to END (B) must give byte-identical .vtp files,
# .pvd, monitor CSVs and checkpoints. Particles are re-sorted by cell every 7 steps, so the
# checkpoint falls between two re-sorts. Then the newest checkpoint of A is cut short: a restart
# must refuse it naming the file, and, once it is moved away, continue from the previous one and
# again reproduce A.
# Usage: restartExact.sh BIN_DIR TUTORIAL_DIR WORK_DIR END MODE [EDIT]
#   MODE: restart      (checkpointInterval in simulated time, continue with -restart)
#         latestTime   (checkpointControl timeStep, continue with 'startFrom latestTime;')
#         restartFrom  (checkpointInterval in simulated time, continue with -restartFrom FILE)
#   EDIT: a command run in both case copies (e.g. a coarser dx, so particles change cells)
set -u
bin=$1 tutorial=$2 work=$3 end=$4 mode=$5 edit=${6:-true}
source "$(dirname "$0")/../../validation/bin/caseFunctions"
name=$(basename "$tutorial")
[ "$edit" = true ] || name=${name}Edited
app=$(sph_get "$tutorial/system/controlDict" application)
half=$(awk -v e="$end" 'BEGIN { printf "%.10g", e / 2 }')
fail() { echo "FAIL ($name, $mode): $*"; exit 1; }
export OMP_NUM_THREADS=1

rm -rf "$work/$name" && mkdir -p "$work/$name/A" "$work/$name/B" || exit 1
prepare()  # DIR: a copy of the tutorial, named 'case' in both runs (file names match)
{
    cp -r "$tutorial" "$1/case" && cd "$1/case" || exit 1
    rm -rf VTK postProcessing checkpoints ./*.pvd log.*
    sph_set system/controlDict endTime "$end"
    sph_set system/controlDict writeInterval "$(awk -v e="$end" 'BEGIN { printf "%.10g", e / 4 }')"
    sed -i '/^checkpoint/d; /^startFrom/d' system/controlDict
    if [ "$mode" = latestTime ]; then
        echo "checkpointControl timeStep;" >> system/controlDict
        echo "checkpointInterval 5;" >> system/controlDict
    else
        echo "checkpointInterval $half;" >> system/controlDict
    fi
    eval "$edit" || exit 1
    # (the total-Lagrangian solid keeps its reference neighbours: it never re-sorts)
    if grep -q '^solidFormulation *totalLagrangian' system/sphSchemes; then :
    elif grep -q '^reorderInterval' system/sphSchemes; then sph_set system/sphSchemes reorderInterval 7
    else echo "reorderInterval 7;" >> system/sphSchemes; fi
    cd - > /dev/null || exit 1
}
prepare "$work/$name/A"
prepare "$work/$name/B"
A=$work/$name/A/case B=$work/$name/B/case

( cd "$A" && "$bin/$app" > log.full 2>&1 ) || { tail -20 "$A/log.full"; fail "uninterrupted run failed"; }
sph_set "$B/system/controlDict" endTime "$half"
( cd "$B" && "$bin/$app" > log.first 2>&1 ) || { tail -20 "$B/log.first"; fail "first half failed"; }
sph_set "$B/system/controlDict" endTime "$end"
case $mode in
    restart) args=(-restart) ;;
    latestTime) args=(); echo "startFrom latestTime;" >> "$B/system/controlDict" ;;
    restartFrom) args=(-restartFrom "checkpoints/$(ls "$B/checkpoints" | tail -1)") ;;
esac
( cd "$B" && "$bin/$app" "${args[@]}" > log.second 2>&1 ) || { tail -20 "$B/log.second"; fail "restart failed"; }
grep -q "^Restarting from .*time $half" "$B/log.second" || fail "the second run did not restart at $half"

compare()  # the outputs of A and B are byte-identical
{
    local n=0 f
    for f in "$A"/VTK/*.vtp "$A"/*.pvd "$A"/postProcessing/*.csv; do
        cmp -s "$f" "$2/${f#$A/}" || fail "$1: ${f#$A/} differs from the uninterrupted run"
        n=$((n + 1))
    done
    [ "$n" -ge 6 ] || fail "$1: only $n files compared"
    echo "$n"
}
n=$(compare "restart at $half" "$B") || { echo "$n"; exit 1; }
m=0
for f in "$B"/checkpoints/checkpoint_*.h5; do
    cmp -s "$f" "$A/checkpoints/$(basename "$f")" || fail "checkpoint $(basename "$f") differs"
    m=$((m + 1))
done
[ $m -ge 1 ] || fail "no checkpoint compared"
echo "$name ($mode): 0 -> $end and 0 -> $half + restart -> $end: $n output files and $m checkpoint(s) byte-identical"

# A damaged newest checkpoint is refused; the previous one still restarts.
C=$work/$name/C/case
mkdir -p "$work/$name/C" && cp -r "$A" "$C"
cp -r "$A/VTK" "$C/VTK.full"
ckpts=("$C"/checkpoints/checkpoint_*.h5)
[ ${#ckpts[@]} -eq 2 ] || fail "expected the two newest checkpoints kept, found ${#ckpts[@]}"
newest=${ckpts[1]} previous=${ckpts[0]}
head -c $(( $(stat -c %s "$newest") / 2 )) "$newest" > "$newest.cut" && mv "$newest.cut" "$newest"
sed -i '/^startFrom/d' "$C/system/controlDict"
( cd "$C" && "$bin/$app" -restart > log.cut 2> err.cut ); code=$?
[ $code -eq 1 ] || fail "a truncated checkpoint gave exit code $code, expected 1"
grep -q "$(basename "$newest")" "$C/err.cut" && grep -q "not a usable sphSuite checkpoint" "$C/err.cut" ||
    { cat "$C/err.cut"; fail "the truncated checkpoint's message does not name the file"; }
mv "$newest" "$C/damaged.h5"
( cd "$C" && "$bin/$app" -restart > log.previous 2>&1 ) || { tail -20 "$C/log.previous"; fail "restart from the previous checkpoint failed"; }
grep -q "^Restarting from .*$(basename "$previous")" "$C/log.previous" || fail "did not restart from $(basename "$previous")"
for f in "$C"/VTK.full/*.vtp; do
    cmp -s "$f" "$C/VTK/$(basename "$f")" || fail "after restarting from the previous checkpoint, $(basename "$f") differs"
done
echo "$name: a checkpoint cut to half its size is refused ($(grep -m1 -o 'not a usable[^:]*: [^.]*' "$C/err.cut")); the previous one ($(basename "$previous")) restarts and reproduces the run"
