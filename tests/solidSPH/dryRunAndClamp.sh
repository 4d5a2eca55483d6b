#!/bin/bash
# solidSPH's -dryRun and its clamp. -dryRun on tutorials/solidSpheres3D: exit 0, the particles
# written to sphParticles/ (8,392, every one a solid), no time step (no VTK/). The clamp: a 2D
# plate pushed sideways (velocity (0 20) m/s) whose left end is a 'fixed yes;' region, with
# wallModel fixedParticles and the kernel-corrected gradient (as tutorials/oscillatingPlate), run
# to END: every clamp particle (type 5) ends where it started with U = 0, while the free plate
# has moved; the same check on the plate's own particles must fail.
# Usage: dryRunAndClamp.sh BIN_DIR TUTORIALS_DIR WORK_DIR END
set -u
bin=$1 tutorials=$2 work=$3 end=$4
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../../validation/bin/caseFunctions"
export OMP_NUM_THREADS=1
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$work" && mkdir -p "$work" || exit 1

cp -r "$tutorials/solidSpheres3D" "$work/dry" && cd "$work/dry" || exit 1
./Allclean
"$bin/solidSPH" -dryRun > log 2>&1 || { cat log; fail "-dryRun exited non-zero"; }
grep -q "no time step taken" log || fail "-dryRun: no 'no time step taken' in the log"
[ -e VTK ] && fail "-dryRun wrote VTK/"
n=$("$bin/vtpToCsv" sphParticles/VTK/dry_000000.vtp type | awk -F, 'NR > 1 && $4 == 4' | wc -l)
[ "$n" -eq 8392 ] || fail "-dryRun wrote $n solid particles, expected 8392"
echo "ok   -dryRun: $n solid particles written, no time step"

cp -r "$tutorials/solidRings2D" "$work/clamp" && cd "$work/clamp" || exit 1
./Allclean
python3 - <<'PY'
text = open("constant/geometryDict").read()
head = text[:text.index("regions")]
open("constant/geometryDict", "w").write(head + """regions
{
    clamp { type solid; fixed yes; rectangle { min (-0.01 0); max (0 0.01); } }
    plate { type solid; velocity (0 20); rectangle { min (0 0); max (0.08 0.01); } }
}
""")
PY
sph_set system/sphSchemes wallModel fixedParticles
echo 'velocityGradient kernelCorrected;' >> system/sphSchemes
sph_set system/controlDict endTime "$end"
sph_set system/controlDict writeInterval "$end"
printf 'writeFormat ascii;\nwritePrecision 17;\n' >> system/controlDict
"$bin/solidSPH" > log 2>&1 || { tail -20 log; fail "the clamped plate: solidSPH failed"; }
grep -q "walls fixedParticles" log || fail "the log does not name the walls fixedParticles"
# id, x, y, Ux, Uy of TYPE's particles at the first and the last write, joined by id
state() { "$bin/vtpToCsv" "$1" id type U | awk -F, -v t="$2" 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
          $c["type"] == t { print $c["id"], $1, $2, $c["U:0"], $c["U:1"] }' | sort -n; }
moved() { # TYPE: the particles of TYPE that moved or move at the end
    join <(state VTK/clamp_000000.vtp "$1") <(state VTK/clamp_000001.vtp "$1") |
        awk '$2 != $6 || $3 != $7 || $8 != 0 || $9 != 0' | wc -l; }
clamp=$(state VTK/clamp_000000.vtp 5 | wc -l) plate=$(state VTK/clamp_000000.vtp 4 | wc -l)
[ "$clamp" -eq 100 ] && [ "$plate" -eq 800 ] || fail "the clamp has $clamp, the plate $plate particles (100, 800 expected)"
[ "$(moved 5)" -eq 0 ] || fail "$(moved 5) of the $clamp clamp particles moved"
[ "$(moved 4)" -eq "$plate" ] || fail "only $(moved 4) of the $plate plate particles moved: the check cannot fail"
echo "ok   the clamp: its $clamp particles at rest to the last digit at t = $end s; all $plate of the plate's moved"
