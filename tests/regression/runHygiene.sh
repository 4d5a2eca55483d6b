#!/bin/bash
# Run hygiene, end to end:
#   1. every tutorial's Allclean leaves the case as it was before its run (a short run with
#      checkpoints and a restart, then Allclean: the file list equals the pristine copy's), and
#      -restart after Allclean is refused (no checkpoint) instead of continuing stale state;
#   2. a restart whose .pvd lists .vtp files that were removed drops them, names them in the
#      log, and numbers its new files after the highest listed (none overwritten);
#   3. one run per case folder: a second run while one runs is refused naming the first one's
#      pid; SIGTERM and a FatalError remove the lock; after SIGKILL the stale lock is taken over
#      with a warning naming the killed pid.
# Usage: runHygiene.sh BIN_DIR SOURCE_DIR WORK_DIR
set -u
bin=$(realpath "$1") source=$(realpath "$2") work=$(realpath -m "$3")
export OMP_NUM_THREADS=1
source "$source/validation/bin/caseFunctions"
rm -rf "$work" && mkdir -p "$work" || exit 2
fail() { echo "FAIL: $*"; exit 1; }
# A copy of a tutorial, cleaned, ending at $2 with a .vtp every half of it.
copyCase() # copyCase SCENE END DEST
{
    rm -rf "$3" && cp -r "$(sph_scene "$1" tutorial)" "$3" && (cd "$3" && ./Allclean) || exit 2
    local half
    half=$(awk -v e="$2" 'BEGIN { printf "%.10g", e / 2 }')
    sph_set "$3/system/controlDict" endTime "$2" && sph_set "$3/system/controlDict" writeInterval "$half" || exit 2
}
listing() { (cd "$1" && find . | sort); }

# 1. Allclean removes everything a run writes (each scene at its smoke-test end time, with
# checkpoints, then continued with -restart to twice that time).
while read -r name app end; do
    dir=$work/clean/$name
    mkdir -p "$work/clean" && copyCase "$name" "$end" "$dir"
    listing "$dir" > "$work/clean/$name.before"
    echo "checkpointInterval $(awk -v e="$end" 'BEGIN { printf "%.10g", e / 2 }');" >> "$dir/system/controlDict"
    (cd "$dir" && "$bin/$app" > log.$app 2>&1) || { tail -5 "$dir/log.$app"; fail "$name: the run failed"; }
    sph_set "$dir/system/controlDict" endTime "$(awk -v e="$end" 'BEGIN { printf "%.10g", 2 * e }')"
    (cd "$dir" && "$bin/$app" -restart > log.restart 2>&1) || { tail -5 "$dir/log.restart"; fail "$name: the restart failed"; }
    [ -d "$dir/checkpoints" ] || fail "$name: no checkpoints/ written"
    (cd "$dir" && ./Allclean) || fail "$name: Allclean failed"
    listing "$dir" > "$work/clean/$name.after"
    diff "$work/clean/$name.before" "$work/clean/$name.after" > "$work/clean/$name.diff" ||
        { cat "$work/clean/$name.diff"; fail "$name: Allclean left files of the run"; }
    out=$(cd "$dir" && "$bin/$app" -restart 2>&1) && fail "$name: -restart after Allclean exited 0"
    echo "$out" | grep -q "no checkpoint to continue from" || fail "$name: -restart after Allclean: $out"
    echo "Allclean $name: the case is as before its run (checkpoints/ removed; -restart refused)"
done < <(sph_scenes name application smokeEnd)

# 2. A restart from a checkpoint whose listed .vtp files were partly removed.
dir=$work/missing
copyCase couette 0.2 "$dir"
sph_set "$dir/system/controlDict" writeInterval 0.05
echo "checkpointInterval 0.2;" >> "$dir/system/controlDict"
(cd "$dir" && "$bin/couetteSPH" > log.first 2>&1) || fail "missing: the first run failed"
rm "$dir/VTK/missing_000001.vtp" "$dir/VTK/missing_000003.vtp"
sph_set "$dir/system/controlDict" endTime 0.3
(cd "$dir" && "$bin/couetteSPH" -restart > log.restart 2>&1) || { tail -5 "$dir/log.restart"; fail "missing: the restart failed"; }
grep -q "Warning: 2 of the 5 .vtp files listed in .* are missing; dropped from the .pvd" "$dir/log.restart" ||
    fail "missing: the log does not say which files were dropped"
grep -q "VTK/missing_000001.vtp (time 0.05)" "$dir/log.restart" && grep -q "VTK/missing_000003.vtp (time 0.15)" "$dir/log.restart" ||
    fail "missing: the log does not name both dropped files"
listed=$(grep -o 'file="[^"]*"' "$dir/missing.pvd" | cut -d'"' -f2 | tr '\n' ' ')
[ "$listed" = "VTK/missing_000000.vtp VTK/missing_000002.vtp VTK/missing_000004.vtp VTK/missing_000005.vtp VTK/missing_000006.vtp " ] ||
    fail "missing: the .pvd lists $listed"
for f in $listed; do [ -s "$dir/$f" ] || fail "missing: $f is listed but absent"; done
echo "restart with 2 of 5 .vtp removed: both named in the log, the .pvd lists $(echo $listed | wc -w) existing files, new ones numbered 5 and 6"

# 3. The lock: a run in the background, a second one refused naming its pid.
dir=$work/lock
copyCase couette 16 "$dir"
sph_set "$dir/system/controlDict" writeInterval 4
sph_set "$dir/system/controlDict" logInterval 100
startRun() # in the background; waits until it is in its time loop
{
    (cd "$dir" && exec "$bin/couetteSPH" > "log.$1" 2>&1) &
    pid=$!
    for _ in $(seq 300); do grep -q "^Time = " "$dir/log.$1" 2> /dev/null && return; sleep 0.1; done
    fail "lock: the background run did not start (log.$1)"
}
startRun first
[ "$(cut -d' ' -f1 "$dir/sphSuite.lock")" = "$pid" ] || fail "lock: the lock file does not hold the running pid $pid"
out=$(cd "$dir" && "$bin/couetteSPH" 2>&1)
code=$?
[ $code -eq 1 ] || fail "lock: the second run exited $code, expected 1"
echo "$out" | grep -q "is being run by couetteSPH (pid $pid, " || fail "lock: the refusal does not name pid $pid: $out"
echo "$out" | grep -q "a second run of the same case is refused" || fail "lock: the refusal: $out"
kill -TERM $pid; wait $pid
[ $? -eq 1 ] || fail "lock: SIGTERM: expected exit 1"
[ -e "$dir/sphSuite.lock" ] && fail "lock: SIGTERM left the lock file"
echo "lock: a second run is refused naming pid $pid; SIGTERM removed the lock"

startRun second
kill -KILL $pid; wait $pid 2> /dev/null
[ -e "$dir/sphSuite.lock" ] || fail "lock: SIGKILL should leave the lock file (nothing runs to remove it)"
sph_set "$dir/system/controlDict" endTime 0.1
sph_set "$dir/system/controlDict" writeInterval 0.05
(cd "$dir" && "$bin/couetteSPH" > log.third 2>&1) || { tail -5 "$dir/log.third"; fail "lock: the run after SIGKILL failed"; }
grep -q "Warning: taking over the lock .* of couetteSPH (pid $pid, .*which ended without removing it" "$dir/log.third" ||
    fail "lock: no stale-lock warning naming pid $pid in log.third"
[ -e "$dir/sphSuite.lock" ] && fail "lock: the normal end left the lock file"
sph_set "$dir/system/controlDict" endTime 0
(cd "$dir" && "$bin/couetteSPH" > log.bad 2>&1) && fail "lock: endTime 0 ran"
[ -e "$dir/sphSuite.lock" ] && fail "lock: a FatalError left the lock file"
echo "lock: after SIGKILL the stale lock of pid $pid is taken over with a warning; normal end and FatalError remove it"
echo "OK"
