#!/bin/bash
# Output integrity, end to end.
#  1. A dam-break run is killed (SIGKILL, no chance to clean up) at random moments and continued
#     each time with 'startFrom latestTime;' until it reaches endTime. After every kill: the .pvd
#     is well-formed XML listing only complete .vtp files, and every CSV has only complete rows.
#     At the end the .vtp files, .pvd and CSVs are byte-identical to an uninterrupted run.
#  2. A file size limit (ulimit -f, as a full disk) makes the first .vtp write fail: exit 1 with a
#     message naming the file, no half-written .vtp, no temporary file left.
#  3. SIGTERM: the run writes a checkpoint, says so, exits 1, and -restart continues it.
# Usage: outputIntegrity.sh BIN_DIR TUTORIALS_DIR WORK_DIR
set -u
bin=$1 tutorials=$2 work=$3
source "$(dirname "$0")/../../validation/bin/caseFunctions"
export OMP_NUM_THREADS=1
fail() { echo "FAIL $*"; exit 1; }
rm -rf "$work" && mkdir -p "$work/full" "$work/killed" || exit 1

prepare()
{
    cp -r "$tutorials/damBreak" "$1/case" && cd "$1/case" || exit 1
    rm -rf VTK postProcessing checkpoints ./*.pvd
    sph_set system/controlDict endTime 0.004
    sph_set system/controlDict writeInterval 0.0002
    sed -i '/^checkpoint/d; /^startFrom/d' system/controlDict
    echo "checkpointInterval 0.0004;" >> system/controlDict
    echo "startFrom latestTime;" >> system/controlDict
    cd - > /dev/null || exit 1
}
prepare "$work/full"
prepare "$work/killed"
F=$work/full/case K=$work/killed/case

( cd "$F" && "$bin/damBreakSPH" > log 2>&1 ) || { tail "$F/log"; fail "uninterrupted run failed"; }

# Every file a reader would open is complete.
checkIntact()
{
    local dir=$1 pvd=$1/case.pvd f
    if [ -f "$pvd" ]; then
        if command -v xmllint > /dev/null; then xmllint --noout "$pvd" 2> /dev/null || fail "$2: case.pvd is not well-formed XML"
        else tail -1 "$pvd" | grep -q "</VTKFile>" || fail "$2: case.pvd is cut short"; fi
        for f in $(grep -o 'file="[^"]*"' "$pvd" | cut -d'"' -f2); do
            [ -s "$dir/$f" ] && tail -c 12 "$dir/$f" | grep -q "</VTKFile>" || fail "$2: $f listed in the .pvd is not a complete .vtp"
        done
    fi
    for f in "$dir"/VTK/*.vtp; do
        [ -e "$f" ] || continue
        tail -c 12 "$f" | grep -q "</VTKFile>" || fail "$2: $(basename "$f") is half-written"
    done
    for f in "$dir"/postProcessing/*.csv; do
        [ -s "$f" ] || continue
        [ "$(tail -c 1 "$f" | od -An -c | tr -d ' ')" = '\n' ] || fail "$2: $(basename "$f") ends in a half row"
        awk -F, 'NR == 1 { n = NF } NF != n { bad = 1 } END { exit bad }' "$f" || fail "$2: $(basename "$f") has a row of the wrong length"
    done
}

# Each run is killed at a random moment after it wrote a new checkpoint (so every run makes
# progress, however loaded the machine), six times; the run after them goes to the end.
kills=0 runs=0
touch "$K/log"
while :; do
    runs=$((runs + 1))
    before=$(grep -c '^Checkpoint' "$K/log")
    ( cd "$K" && exec "$bin/damBreakSPH" >> log 2>&1 ) &
    pid=$!
    if [ $kills -lt 6 ]; then
        while kill -0 $pid 2> /dev/null && [ "$(grep -c '^Checkpoint' "$K/log")" -le "$before" ]; do sleep 0.05; done
        sleep "$(awk -v s=$RANDOM 'BEGIN { printf "%.2f", 0.5 * s / 32767 }')"
    fi
    if [ $kills -lt 6 ] && kill -KILL $pid 2> /dev/null; then
        wait $pid 2> /dev/null
        kills=$((kills + 1))
        checkIntact "$K" "after kill $kills"
    else
        wait $pid || { tail "$K/log"; fail "a continued run failed"; }
        break
    fi
done
checkIntact "$K" "at the end"
grep -q "^Restarting from" "$K/log" || fail "no run was continued from a checkpoint"
left=$(find "$K" -name '.*.tmp*' | wc -l)
[ "$left" -eq 0 ] || fail "temporary files left after the last run: $(find "$K" -name '.*.tmp*')"
n=0
for f in "$F"/VTK/*.vtp "$F"/case.pvd "$F"/postProcessing/*.csv; do
    cmp -s "$f" "$K/${f#$F/}" || fail "after $kills kills, ${f#$F/} differs from the uninterrupted run"
    n=$((n + 1))
done
echo "ok   killed $kills times (SIGKILL) in $runs runs: every .pvd, .vtp and CSV complete after each kill; at the end $n files byte-identical to the uninterrupted run"

# 2. A full disk (file size limit) while writing a .vtp.
D=$work/full2
mkdir -p "$D" && cp -r "$tutorials/couette" "$D/case" && rm -rf "$D"/case/VTK "$D"/case/postProcessing "$D"/case/checkpoints
sph_set "$D/case/system/controlDict" endTime 0.2
sph_set "$D/case/system/controlDict" writeInterval 0.1
( cd "$D/case" && trap '' XFSZ && ulimit -f 4 && exec "$bin/couetteSPH" > log 2> err ); code=$?
[ $code -eq 1 ] || fail "full disk: exit code $code, expected 1"
grep -q "cannot write .*VTK/case_000000.vtp (disk full?)" "$D/case/err" || { cat "$D/case/err"; fail "full disk: the message does not name the .vtp"; }
[ -z "$(ls -A "$D/case/VTK")" ] || fail "full disk: VTK/ holds $(ls -A "$D/case/VTK")"
checkIntact "$D/case" "full disk"
echo "ok   full disk (ulimit -f 4): $(grep -m1 -o 'cannot write.*' "$D/case/err"); nothing half-written left"

# 3. SIGTERM: checkpoint, message, exit 1; -restart continues.
T=$work/term
mkdir -p "$T" && cp -r "$K" "$T/case" && rm -rf "$T"/case/VTK "$T"/case/postProcessing "$T"/case/checkpoints "$T"/case/*.pvd "$T/case/log"
sed -i '/^startFrom/d; /^checkpoint/d' "$T/case/system/controlDict"
( cd "$T/case" && exec "$bin/damBreakSPH" > log 2> err ) &
pid=$!
# SIGTERM once the time loop runs (before it, the default action ends the process).
while kill -0 $pid 2> /dev/null && ! grep -q "^Starting time loop" "$T/case/log" 2> /dev/null; do sleep 0.05; done
sleep 0.3
kill -TERM $pid 2> /dev/null
wait $pid; code=$?
[ $code -eq 1 ] || fail "SIGTERM: exit code $code, expected 1"
grep -q "stopped by signal SIGTERM .*checkpoint .*checkpoint_[0-9]*.h5; continue the run with -restart" <(tr '\n' ' ' < "$T/case/err") ||
    { cat "$T/case/err"; fail "SIGTERM: no checkpoint message"; }
( cd "$T/case" && "$bin/damBreakSPH" -restart > log2 2>&1 ) || fail "SIGTERM: -restart failed"
cmp -s "$T/case/VTK/case_000020.vtp" "$F/VTK/case_000020.vtp" || fail "SIGTERM: the continued run differs from the uninterrupted one"
echo "ok   SIGTERM: $(grep -m1 -o 'stopped by signal SIGTERM after step [0-9]*' "$T/case/err"), checkpoint written; -restart reproduces the uninterrupted run"
