#!/bin/bash
# Checkpoints of a decomposed run restart on any process count and continue bit-identically.
# The reference: APP (default damBreakSPH) serially, uninterrupted, to END (four writes,
# re-sorted every 7 steps, a checkpoint every 5 steps). The same case on 3 processes to END/2 (a write time)
# writes its periodic checkpoints and the last; from that last one the run continues to END
# serially (no -parallel), on 1, 2 and 4 (oversubscribed) processes, and on 2 processes from
# the periodic checkpoint before it (-restartFrom). Every .vtp, the .pvd and the monitor CSVs of
# each continued run must be byte-identical to the reference's. Then the two ways to stop a
# decomposed run: SIGTERM sent to one process (rank 1) and 'stopAt writeNow' in the running
# case's controlDict (read by rank 0): every process stops after the same step, the checkpoint
# is written, and the run continued from it on 2 processes is again byte-identical.
# A tutorial without a system/decomposeParDict gets one (recursive bisection).
# Usage: parallelRestart.sh BIN_DIR TUTORIAL_DIR WORK_DIR END MPIEXEC [APP]
set -u
bin=$1 tutorial=$2 work=$3 end=$4 mpiexec=$5 app=${6:-damBreakSPH}
source "$(dirname "$0")/common.sh" "$work"
half=$(awk -v e="$end" 'BEGIN { print e / 2 }')
# Each run's case is RUN/case: the output's file names (case_000003.vtp) are the same in all.
prepare() {  # prepare RUN PROCESSES
    mkdir "$1" && cp -r "$tutorial" "$1/case" && set -- "$1/case" "$2"
    rm -rf "$1"/VTK "$1"/postProcessing "$1"/*.pvd "$1"/checkpoints
    sph_set "$1/system/controlDict" endTime "$end"
    sph_set "$1/system/controlDict" writeInterval "$(awk -v e="$end" 'BEGIN { print e / 4 }')"
    sph_setEntry "$1/system/controlDict" checkpointControl timeStep
    sph_setEntry "$1/system/controlDict" checkpointInterval 5
    sph_set "$1/system/sphSchemes" reorderInterval 7
    sph_setEntry "$1/system/controlDict" parallelOutput gathered  # the serial run's .vtp
    [ -f "$1/system/decomposeParDict" ] ||
        printf 'numberOfSubdomains 1;\nmethod recursiveBisection;\n' > "$1/system/decomposeParDict"
    sph_set "$1/system/decomposeParDict" numberOfSubdomains "$2"
}
runOn() {  # runOn PROCESSES RUN ARGS...: 0 processes is the serial binary without -parallel
    local np=$1 c=$2
    shift 2
    if [ "$np" = 0 ]; then "$bin/$app" -case "$c/case" "$@" > "log.$c" 2>&1
    else "$mpiexec" --oversubscribe -np "$np" "$bin/$app" -parallel -case "$c/case" "$@" \
        > "log.$c" 2>&1
    fi
}
# continueAs RUN FROM PROCESSES: RUN is a copy of the run FROM, to go on to END on PROCESSES.
continueAs() {
    cp -r "$2" "$1" && sph_set "$1/case/system/controlDict" endTime "$end" &&
        sph_set "$1/case/system/decomposeParDict" numberOfSubdomains "$(($3 > 0 ? $3 : 1))"
}
status=0
# compare RUN LABEL [extraWrite]: the monitor CSVs of the reference and of RUN, byte for byte,
# and each .vtp of the reference against RUN's of the same time (its .pvd's entry); the .pvd
# itself byte for byte, unless 'extraWrite' (stopAt writeNow wrote one time more).
compare() {
    local n=0 f t mine
    for f in $(cd reference/case && find postProcessing -type f | sort); do
        cmp -s "reference/case/$f" "$1/case/$f" || { echo "FAIL: $2: $f differs"; status=1; }
        n=$((n + 1))
    done
    while read -r t f; do
        mine=$(awk -v t="$t" '$1 == t { print $2 }' <(pvdFiles "$1/case/case.pvd"))
        cmp -s "reference/case/$f" "$1/case/$mine" ||
            { echo "FAIL: $2: time $t: $f and ${mine:-(none)} differ"; status=1; }
        n=$((n + 1))
    done < <(pvdFiles reference/case/case.pvd)
    [ $# = 3 ] || cmp -s reference/case/case.pvd "$1/case/case.pvd" ||
        { echo "FAIL: $2: case.pvd differs"; status=1; }
    [ $n -ge 7 ] || { echo "FAIL: $2: only $n output files to compare"; status=1; }
    echo "$2: $n output files (.vtp, CSV) and the .pvd compared with the uninterrupted" \
        "serial run's"
}
pvdFiles() {  # pvdFiles PVD: 'time file' for each entry
    sed -n 's/.*timestep="\([^"]*\)".*file="\([^"]*\)".*/\1 \2/p' "$1"
}

prepare reference 1
runOn 0 reference || { cat log.reference; echo "FAIL: the serial reference run"; exit 1; }
prepare np3 3
sph_set np3/case/system/controlDict endTime "$half"
runOn 3 np3 || { cat log.np3; echo "FAIL: mpirun -np 3 to $half s"; exit 1; }
written=$(ls np3/case/checkpoints/checkpoint_*.h5 2> /dev/null | wc -l)
[ "$written" = 2 ] || { echo "FAIL: -np 3 left $written checkpoints, not the newest 2"; exit 1; }
periodic=$(ls np3/case/checkpoints/checkpoint_*.h5 | sort | head -1)
grep "^Checkpoint" log.np3 | tail -2

for np in 0 1 2 4; do
    c=from3on$np
    continueAs $c np3 $np
    runOn $np $c -restart || { cat log.$c; echo "FAIL: the restart on $np process(es)"; exit 1; }
    grep -q "^Restarting from" log.$c || { echo "FAIL: $c did not restart"; status=1; }
    compare $c "written on 3, continued on $np$([ $np = 0 ] && echo ' (serial binary)')"
done
c=periodicOn2
continueAs $c np3 2
runOn 2 $c -restartFrom "checkpoints/$(basename "$periodic")" ||
    { cat log.$c; echo "FAIL: the restart from $periodic"; exit 1; }
compare $c "the periodic $(basename "$periodic") of -np 3, continued on 2"

# stopAfterCheckpoint CASE HOW: run CASE on 3 processes and, once its first checkpoint is
# there, stop it: HOW 'signal' sends SIGTERM to its rank 1, 'writeNow' edits stopAt.
stopAfterCheckpoint() {
    local c=$1 how=$2 job waited=0 ranks
    runOn 3 $c &
    job=$!
    until ls $c/case/checkpoints/checkpoint_*.h5 > /dev/null 2>&1; do
        sleep 0.2
        waited=$((waited + 1))
        [ $waited -lt 600 ] || { echo "FAIL: $c: no checkpoint in 120 s"; kill $job; return 1; }
    done
    if [ "$how" = signal ]; then
        # mpirun's children are the ranks (in rank order of their start); rank 1 by its rank
        # variable (matched by the command line: a process name is cut to 15 characters).
        for pid in $(pgrep -P "$(pgrep -P $job)" -f "$bin/$app"); do
            grep -qz '^OMPI_COMM_WORLD_RANK=1$' /proc/$pid/environ && kill -TERM $pid
        done
    else
        sph_setEntry $c/case/system/controlDict stopAt writeNow
    fi
    wait $job
}
for how in signal writeNow; do
    c=stop_$how
    prepare $c 3
    stopAfterCheckpoint $c $how
    rc=$?
    if [ $how = signal ]; then
        [ $rc != 0 ] || { echo "FAIL: $c: exit 0 after SIGTERM"; status=1; }
        n=$(grep -c "stopped by signal SIGTERM" log.$c)
        [ "$n" = 1 ] || { cat log.$c; echo "FAIL: $c: the stop reported $n times"; status=1; }
    else
        [ $rc = 0 ] || { cat log.$c; echo "FAIL: $c: exit $rc after stopAt writeNow"; status=1; }
        grep -q "stopAt writeNow" log.$c || { echo "FAIL: $c: no stopAt in the log"; status=1; }
        sph_set $c/case/system/controlDict stopAt endTime
    fi
    grep -q "ExecutionTime" log.$c && tail -n 4 log.$c | head -n 2
    grep -q "Time = $end " log.$c &&
        { echo "FAIL: $c: ran to the end before it was stopped"; status=1; }
    stopped=$(grep "^Checkpoint" log.$c | tail -1)
    echo "$how: $stopped"
    sph_set $c/case/system/decomposeParDict numberOfSubdomains 2
    mv log.$c log.$c.stopped
    runOn 2 $c -restart || { cat log.$c; echo "FAIL: $c: the restart on 2"; exit 1; }
    compare $c "stopped on 3 by $how, continued on 2" $([ $how = writeNow ] && echo extraWrite)
done
[ $status = 0 ] &&
    echo "parallel restart ($app): written on 3, continued on 1, 2, 4 and serially," \
        "bit-identical: OK"
exit $status
