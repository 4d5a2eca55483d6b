#!/bin/bash
# A bad system/decomposeParDict under mpirun -np 2: one message (from rank 0) naming the file and
# the key, a non-zero exit of the job, no hang (CTest's TIMEOUT); the serial run ignores the file
# (as OpenFOAM's solvers do without -parallel); an application that does not run decomposed
# (the solid) refuses -parallel; the hill tutorial (leapfrog, transport velocity) with blocks
# that do not multiply to numberOfSubdomains is refused once.
# Usage: parallelBadInput.sh BIN_DIR TUTORIALS_DIR WORK_DIR MPIEXEC
set -u
bin=$1 tutorials=$2 work=$3 mpiexec=$4
source "$(dirname "$0")/common.sh" "$work"
status=0
expectOnce() {  # expectOnce LABEL LOG RC PATTERN
    local count
    count=$(grep -c -- "$4" "$2")
    [ "$3" != 0 ] || { echo "FAIL: $1: exit status 0"; status=1; }
    [ "$count" = 1 ] ||
        { cat "$2"; echo "FAIL: $1: '$4' printed $count times, not once"; status=1; }
    echo "$1: exit $3, '$4' printed $count time(s)"
}
cp -r "$tutorials/damBreak" bad && sph_set bad/system/controlDict endTime 0.0002 &&
    sph_set bad/system/controlDict writeInterval 0.0001
sph_set bad/system/decomposeParDict numberOfSubdomains 4
"$mpiexec" --oversubscribe -np 2 "$bin/damBreakSPH" -parallel -case bad > log.count 2>&1
expectOnce "numberOfSubdomains 4 on 2 processes" log.count $? "mpirun -np 2"
sph_set bad/system/decomposeParDict numberOfSubdomains 2
sph_set bad/system/decomposeParDict method scotch
"$mpiexec" --oversubscribe -np 2 "$bin/damBreakSPH" -parallel -case bad > log.method 2>&1
expectOnce "method scotch" log.method $? "scotch"
grep -q "decomposeParDict" log.method || { echo "FAIL: the message names no file"; status=1; }
"$bin/damBreakSPH" -case bad > log.serial 2>&1 ||
    { cat log.serial; echo "FAIL: the serial run read decomposeParDict"; status=1; }
"$bin/oscillatingPlateSPH" -parallel -case "$tutorials/oscillatingPlate" > log.solid 2>&1
expectOnce "oscillatingPlateSPH -parallel" log.solid $? "does not run decomposed"
cp -r "$tutorials/periodicHill" hill &&
    printf 'numberOfSubdomains 2;\nmethod simple;\nsimpleCoeffs { n (3 1); }\n' \
        > hill/system/decomposeParDict
"$mpiexec" --oversubscribe -np 2 "$bin/periodicHillSPH" -parallel -case hill > log.hill 2>&1
expectOnce "periodicHillSPH -parallel, blocks (3 1) for 2 subdomains" log.hill $? \
    "the blocks multiply to 3"
[ $status = 0 ] && echo "parallel bad input: reported once, exit non-zero: OK"
exit $status
