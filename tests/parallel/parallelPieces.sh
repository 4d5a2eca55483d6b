#!/bin/bash
# A decomposed run's default output, one piece per process: damBreakSPH on 3 processes to END
# (four writes, re-sorted every 7 steps) writes per time a .pvtp naming 3 pieces
# (VTK/<case>_NNNNNN_<rank>.vtp), and the .pvd lists the .pvtp files at the serial run's times.
# Read back through the tools, each time holds the serial run's particles with the serial
# run's values: vtpToCsv's rows (sorted: the pieces hold them in process order) and
# sphListTimes -particles equal the serial run's, sphProbe at three points in the column agrees
# to 1e-12 (its sums meet the particles in another order), python/sphsuite reads the same
# arrays. The run continued from its checkpoint on 2 processes numbers its .pvtp after the
# earlier ones and lists both in the .pvd. A missing piece is an error naming the .pvtp.
# Usage: parallelPieces.sh BIN_DIR TUTORIAL_DIR WORK_DIR END MPIEXEC [PYTHON PYTHON_DIR]
set -u
bin=$1 tutorial=$2 work=$3 end=$4 mpiexec=$5 python=${6:-} pythonDir=${7:-}
source "$(dirname "$0")/common.sh" "$work"
status=0
fail() { echo "FAIL: $*"; status=1; }
prepare() {  # prepare CASE PROCESSES
    cp -r "$tutorial" "$1" && rm -rf "$1"/VTK "$1"/postProcessing "$1"/*.pvd "$1"/checkpoints
    sph_set "$1/system/controlDict" endTime "$end"
    sph_set "$1/system/controlDict" writeInterval "$(awk -v e="$end" 'BEGIN { print e / 4 }')"
    sph_setEntry "$1/system/controlDict" checkpointInterval "$end"
    sph_set "$1/system/sphSchemes" reorderInterval 7
    sph_set "$1/system/decomposeParDict" numberOfSubdomains "$2"
}
prepare serial 1
"$bin/damBreakSPH" -case serial > log.serial 2>&1 ||
    { cat log.serial; echo "FAIL: serial"; exit 1; }
prepare pieces 3
"$mpiexec" --oversubscribe -np 3 "$bin/damBreakSPH" -parallel -case pieces > log.pieces 2>&1 ||
    { cat log.pieces; echo "FAIL: mpirun -np 3"; exit 1; }

pvdFiles() { sed -n 's/.*file="\([^"]*\)".*/\1/p' "$1"; }
pvdTimes() { sed -n 's/.*timestep="\([^"]*\)".*/\1/p' "$1"; }
[ "$(pvdTimes serial/serial.pvd)" = "$(pvdTimes pieces/pieces.pvd)" ] ||
    fail "the .pvd times differ from the serial run's"
n=0
for f in $(pvdFiles pieces/pieces.pvd); do
    case $f in *.pvtp) ;; *) fail "the .pvd lists $f, not a .pvtp"; continue ;; esac
    k=$(grep -c "<Piece Source=" "pieces/$f")
    [ "$k" = 3 ] || fail "$f names $k pieces, not 3"
    for r in 0 1 2; do
        [ -f "pieces/${f%.pvtp}_$r.vtp" ] || fail "no piece ${f%.pvtp}_$r.vtp"
    done
    n=$((n + 1))
done
[ "$n" = 5 ] || fail "$n .pvtp files listed, not 5 (t = 0 and four writes)"

# Every time's particles and values, through vtpToCsv (rows sorted), and the counts.
paste -d' ' <(pvdFiles serial/serial.pvd) <(pvdFiles pieces/pieces.pvd) > pairs
while read -r s p; do
    cmp -s <("$bin/vtpToCsv" "serial/$s" | sort) <("$bin/vtpToCsv" "pieces/$p" | sort) ||
        fail "vtpToCsv: $p holds other particles or values than the serial $s"
done < pairs
cmp -s <("$bin/sphListTimes" -case serial -particles) \
    <("$bin/sphListTimes" -case pieces -particles) ||
    fail "sphListTimes -particles differs from the serial run's"
"$bin/sphListTimes" -case pieces -particles | tail -1
probe() {  # probe CASE: p and rho at three points at t = 0 and END
    "$bin/sphProbe" -case "$1" -time "0,$end" -points "((0.01 0.01) (0.03 0.05) (0.05 0.1))" \
        -fields "(p rho)"
}
probe serial > log.probe.serial 2>&1 || { cat log.probe.serial; fail "sphProbe on the serial run"; }
probe pieces > log.probe.pieces 2>&1 || { cat log.probe.pieces; fail "sphProbe on the pieces"; }
for c in serial pieces; do cp $c/postProcessing/sphProbe/probes.csv probe.$c; done
awk -F, 'NR == FNR { a[FNR] = $0; next }
    { n = split(a[FNR], x, ","); if (n != NF) exit 1
      for (k = 1; k <= n; ++k) if (x[k] != $k) {
          d = x[k] - $k; s = x[k] < 0 ? -x[k] : x[k]
          if (d < 0) d = -d; if (d > 1e-12 * s) exit 1 } }
    END { if (FNR != length(a) || FNR < 7) exit 1 }' probe.serial probe.pieces ||
    fail "sphProbe on the pieces differs from the serial run's by more than 1e-12"
if [ -n "$python" ]; then
    PYTHONPATH=$pythonDir "$python" - serial pieces "$end" <<'EOF' || fail "python/sphsuite"
import sys
import numpy
import sphsuite
serial, pieces = sphsuite.Series(sys.argv[1]), sphsuite.Series(sys.argv[2])
assert list(serial.times) == list(pieces.times), (serial.times, pieces.times)
for t in (0.0, float(sys.argv[3])):
    a, b = serial.at(t), pieces.at(t)
    order_a, order_b = numpy.argsort(a["id"]), numpy.argsort(b["id"])
    for name in ("p", "rho", "U", "type"):
        assert numpy.array_equal(a[name][order_a], b[name][order_b]), name
    assert numpy.array_equal(a.points[order_a], b.points[order_b])
    assert b.time == t and b.type_names == a.type_names, (b.time, b.type_names)
print("python/sphsuite: the .pvtp series reads as the serial .vtp series")
EOF
fi

# Continued on 2 processes from the final checkpoint: the .pvtp numbers go on.
cp -r pieces more &&
    sph_set more/system/controlDict endTime "$(awk -v e="$end" 'BEGIN { print 1.5 * e }')" &&
    sph_set more/system/decomposeParDict numberOfSubdomains 2
"$mpiexec" --oversubscribe -np 2 "$bin/damBreakSPH" -parallel -case more -restart > log.more 2>&1 ||
    { cat log.more; fail "the restart on 2 processes"; }
listed=$(pvdFiles more/more.pvd | tr '\n' ' ')
expected="$(printf 'VTK/pieces_00000%d.pvtp ' 0 1 2 3 4)VTK/more_000005.pvtp VTK/more_000006.pvtp "
[ "$listed" = "$expected" ] || fail "the continued .pvd lists '$listed'"
[ "$(grep -c "<Piece Source=" more/VTK/more_000006.pvtp)" = 2 ] ||
    fail "the continued run's .pvtp does not name 2 pieces"
"$bin/sphListTimes" -case more -particles > /dev/null || fail "sphListTimes on the mixed series"

# A missing piece: the tools say which file.
rm pieces/VTK/pieces_000002_1.vtp
out=$("$bin/vtpToCsv" -case pieces -time "$(pvdTimes pieces/pieces.pvd | sed -n 3p)" 2>&1)
[ $? != 0 ] && grep -q "pieces_000002.pvtp" <<< "$out" ||
    { echo "$out" | tail -3; fail "a missing piece was not reported naming the .pvtp"; }
[ $status = 0 ] && echo "parallel pieces: the .pvtp series holds the serial run's particles: OK"
exit $status
