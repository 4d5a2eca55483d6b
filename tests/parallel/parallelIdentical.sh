#!/bin/bash
# An application decomposed against its serial run: a short tutorial run (END seconds, four
# writes, re-sorted every 7 steps so particles migrate and the decomposition is cut again) run
# serially and under mpirun -np 1, 2 and 3, each with the decomposition DECOMPOSITIONS names for
# it (default: recursive bisection on 1 and 3, simple (2 1) on 2), its output gathered
# (controlDict parallelOutput gathered; parallelPieces.sh checks the pieces). Every .vtp, the
# .pvd and every monitor CSV must be byte-identical to the serial run's. A tutorial without a
# system/decomposeParDict gets one.
# Usage: parallelIdentical.sh BIN_DIR TUTORIAL_DIR WORK_DIR END MPIEXEC
#                            [APP [DECOMPOSITIONS [FILE KEY VALUE]...]]
#   APP             the application (default damBreakSPH)
#   DECOMPOSITIONS  one word per process count 1, 2, 3: 'bisection' (recursiveBisection) or
#                   'simpleNXxNY' ('simpleNXxNYxNZ' in 3D), e.g. "bisection simple2x1 simple3x1"
#   FILE KEY VALUE  entries of the case to set or add (e.g. system/sphSchemes wallModel
#                   boundaryParticles; a dictionary value with its braces)
set -u
bin=$1 tutorial=$2 work=$3 end=$4 mpiexec=$5 app=${6:-damBreakSPH}
read -r -a decompositions <<< "${7:-bisection simple2x1 bisection}"
entries=("${@:8}")
source "$(dirname "$0")/common.sh" "$work"
prepare() {  # prepare CASE
    cp -r "$tutorial" "$1" && rm -rf "$1"/VTK "$1"/postProcessing "$1"/*.pvd "$1"/checkpoints
    sph_set "$1/system/controlDict" endTime "$end"
    sph_set "$1/system/controlDict" writeInterval "$(awk -v e="$end" 'BEGIN { print e / 4 }')"
    sph_set "$1/system/sphSchemes" reorderInterval 7
    sph_setEntry "$1/system/controlDict" parallelOutput gathered  # the serial run's .vtp
    local k
    for ((k = 0; k + 2 < ${#entries[@]}; k += 3)); do
        sph_setEntry "$1/${entries[k]}" "${entries[k + 1]}" "${entries[k + 2]}" || exit 1
    done
    [ -f "$1/system/decomposeParDict" ] ||
        printf 'numberOfSubdomains 1;\nmethod recursiveBisection;\n' > "$1/system/decomposeParDict"
}
prepare serial
"$bin/$app" -case serial > log.serial 2>&1 || { cat log.serial; echo "FAIL: serial run"; exit 1; }
status=0
for np in 1 2 3; do
    c=np$np
    prepare $c
    sph_set $c/system/decomposeParDict numberOfSubdomains $np
    how=${decompositions[$((np - 1))]}
    case $how in
    bisection) sph_set $c/system/decomposeParDict method recursiveBisection ;;
    simple*x*)
        sph_set $c/system/decomposeParDict method simple
        n=${how#simple}
        printf 'simpleCoeffs { n (%s); }\n' "${n//x/ }" >> $c/system/decomposeParDict
        ;;
    *) echo "FAIL: unknown decomposition '$how'"; exit 1 ;;
    esac
    "$mpiexec" --oversubscribe -np $np "$bin/$app" -parallel -case $c > log.$c 2>&1 ||
        { cat log.$c; echo "FAIL: mpirun -np $np exited non-zero"; exit 1; }
    n=0
    for f in $(cd serial && find VTK postProcessing -type f | sort); do
        g=${f//serial/$c}
        cmp -s serial/$f $c/$g || { echo "FAIL: -np $np: $g differs from the serial $f"; status=1; }
        n=$((n + 1))
    done
    cmp -s <(sed 's/serial/CASE/g' serial/serial.pvd) <(sed "s/$c/CASE/g" $c/$c.pvd) ||
        { echo "FAIL: -np $np: the .pvd differs"; status=1; }
    [ $n -ge 6 ] || { echo "FAIL: only $n output files to compare"; status=1; }
    grep "^Decomposition" log.$c
    echo "-np $np: $n output files and the .pvd compared with the serial run's"
done
[ $status = 0 ] &&
    echo "parallel $app: 1, 2 and 3 processes byte-identical to the serial run: OK"
exit $status
