#!/bin/bash
# A blow-up in a decomposed run writes the serial run's dumps: the dam break with a fixed
# deltaT of 2e-4 s (above its acoustic limit) blows up at the same step serially and on 3
# processes; the decomposed run reports it once, exits 1, and its VTK/blowUp.pvd and the
# blowUp_*.vtp it lists (the last good and the failed state, gathered) are byte-identical to
# the serial run's. Its checkpoints/blowUp_lastGood.h5, continued serially with a small
# deltaT, gives the same output, byte for byte, as the serial run's.
# Usage: parallelBlowUp.sh BIN_DIR TUTORIAL_DIR WORK_DIR MPIEXEC
set -u
bin=$1 tutorial=$2 work=$3 mpiexec=$4
source "$(dirname "$0")/common.sh" "$work"
status=0
fail() { echo "FAIL: $*"; status=1; }
prepare() {  # prepare RUN: the case is RUN/case (the same file names in every run)
    mkdir "$1" && cp -r "$tutorial" "$1/case" && set -- "$1/case"
    rm -rf "$1"/VTK "$1"/postProcessing "$1"/*.pvd "$1"/checkpoints
    sph_set "$1/system/controlDict" endTime 0.01
    sph_set "$1/system/controlDict" adjustTimeStep no
    sed -i '/^safetyFactor/d' "$1/system/controlDict"  # it applies to adjustTimeStep yes only
    sph_setEntry "$1/system/controlDict" deltaT 2e-4
    sph_setEntry "$1/system/controlDict" parallelOutput gathered  # the serial run's .pvd
    sph_set "$1/system/decomposeParDict" numberOfSubdomains 3
}
prepare serial
"$bin/damBreakSPH" -case serial/case > log.serial 2>&1 && fail "the serial run did not blow up"
grep -q "simulation blew up" log.serial || { cat log.serial; fail "no blow-up serially"; }
prepare np3
"$mpiexec" --oversubscribe -np 3 "$bin/damBreakSPH" -parallel -case np3/case > log.np3 2>&1
rc=$?
[ $rc != 0 ] || fail "-np 3: exit 0 after the blow-up"
for pattern in "simulation blew up" "To look: open" "blowUp_lastGood.h5"; do
    n=$(grep -c "$pattern" log.np3)
    [ "$n" = 1 ] || { cat log.np3; fail "-np 3: '$pattern' printed $n times, not once"; }
done
grep "simulation blew up" log.serial log.np3
n=0
for f in blowUp.pvd $(sed -n 's/.*file="\([^"]*\)".*/\1/p' serial/case/blowUp.pvd); do
    cmp -s "serial/case/$f" "np3/case/$f" || fail "-np 3: $f differs from the serial run's"
    n=$((n + 1))
done
[ $n = 3 ] || fail "$n blow-up files compared, not 3 (the .pvd, the good and the failed state)"
echo "-np 3: the blow-up dumps ($n files) byte-identical to the serial run's"

# The last good state continued serially with a deltaT small enough, from either checkpoint.
for run in serial np3; do
    [ -f $run/case/checkpoints/blowUp_lastGood.h5 ] ||
        { fail "$run: no blowUp_lastGood.h5"; continue; }
    sph_set $run/case/system/controlDict deltaT 2e-5
    sph_set $run/case/system/controlDict endTime 0.0012
    sph_set $run/case/system/controlDict writeInterval 0.0002
    "$bin/damBreakSPH" -case $run/case -restartFrom checkpoints/blowUp_lastGood.h5 \
        > log.$run.continued 2>&1 || { tail -5 log.$run.continued; fail "$run: the continued run"; }
done
n=0
for f in $(cd serial/case && find VTK postProcessing -type f -newer blowUp.pvd | sort) case.pvd; do
    cmp -s "serial/case/$f" "np3/case/$f" || fail "continued: $f differs from the serial run's"
    n=$((n + 1))
done
[ $n -ge 3 ] || fail "only $n files of the continued runs compared"
echo "the last good state of -np 3 continued: $n output files byte-identical to the serial run's"
[ $status = 0 ] && echo "parallel blow-up: the dumps gathered, reported once: OK"
exit $status
