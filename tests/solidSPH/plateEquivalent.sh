#!/bin/bash
# solidSPH against oscillatingPlateSPH, the total-Lagrangian solid: tutorials/oscillatingPlate at
# H/dx 10 (its own sphSchemes: solidFormulation totalLagrangian) and the same plate described in
# a constant/geometryDict (one solid region, its clamp a fixedPart, its start the first bending
# mode by modeShape with the tip speed Vf c0 to 17 digits), both run to END with ASCII output at
# 17 digits, must write the same solidEnergy.csv and .vtp files byte for byte; the comparison is
# shown to fail on two different times. Then the same geometryDict with a second free region is
# refused (the total-Lagrangian solid has no contact between bodies).
# Usage: plateEquivalent.sh BIN_DIR TUTORIALS_DIR WORK_DIR END
set -u
bin=$1 tutorials=$2 work=$3 end=$4
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../../validation/bin/caseFunctions"
export OMP_NUM_THREADS=1
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$work" && mkdir -p "$work/A" "$work/B" || exit 1
P=$tutorials/oscillatingPlate/constant/plateProperties
M=$tutorials/oscillatingPlate/constant/solidProperties
L=$(sph_get "$P" length) H=$(sph_get "$P" thickness) clamp=$(sph_get "$P" clampLength)
half=$(awk -v H="$H" 'BEGIN { print H / 2 }')
dx=$(awk -v H="$H" 'BEGIN { printf "%.10g", H / 10 }')
# the tip speed Vf c0, c0 = sqrt(E / (3 (1 - 2 nu)) / rho0) in the order ElasticMaterial computes it
tip=$(awk -v E="$(sph_get "$M" E)" -v nu="$(sph_get "$M" nu)" -v rho="$(sph_get "$M" rho0)" \
    -v Vf="$(sph_get "$P" Vf)" \
    'BEGIN { printf "%.17g", Vf * sqrt(E / (3.0 * (1.0 - 2.0 * nu)) / rho) }')
for t in A B; do
    dir=$work/$t/plate
    cp -r "$tutorials/oscillatingPlate" "$dir" && cd "$dir" || exit 1
    rm -rf VTK postProcessing checkpoints ./*.pvd log.*
    sph_set system/controlDict endTime "$end"
    sph_set system/controlDict writeInterval "$(awk -v e="$end" 'BEGIN { print e / 2 }')"
    printf 'writeFormat ascii;\nwritePrecision 17;\n' >> system/controlDict
    sph_set constant/plateProperties dx "$dx"
    cd - > /dev/null || exit 1
done
b=$work/B/plate
sph_set "$b/system/controlDict" application solidSPH
rm "$b/constant/plateProperties"
geometry()  # the plate, and with 'second' a second free body
{
    cat << EOF2
FoamFile
{ version 2.0; format ascii; class dictionary; location "constant"; object geometryDict; }
dimensions 2;
dx         $dx;
regions
{
    plate
    {
        type      solid;
        rectangle { min (-$clamp -$half); max ($L $half); }
        fixedPart { rectangle { min (-1 -1); max (0 1); } }
        modeShape { clampAt 0; length $L; tipVelocity (0 $tip); }
    }
EOF2
    [ "${1:-}" = second ] &&
        echo "    lump { type solid; rectangle { min (0 0.1); max (0.02 0.12); } }"
    echo "}"
}
geometry > "$b/constant/geometryDict"
for t in A B; do
    dir=$work/$t/plate app=$(sph_get "$work/$t/plate/system/controlDict" application)
    (cd "$dir" && "$bin/$app" > "log.$app" 2>&1) ||
        { tail -20 "$dir/log.$app"; fail "$t: $app failed"; }
done
a=$work/A/plate
cmp "$a/postProcessing/solidEnergy.csv" "$b/postProcessing/solidEnergy.csv" ||
    fail "solidEnergy.csv differs"
n=0
for f in "$a"/VTK/plate_*.vtp; do
    g=$b/VTK/$(basename "$f")
    [ -f "$g" ] || fail "solidSPH wrote no $(basename "$g")"
    cmp "$f" "$g" || fail "solidSPH's $(basename "$g") differs from oscillatingPlateSPH's"
    n=$((n + 1))
done
[ $n -ge 3 ] || fail "only $n times compared"
cmp -s "$f" "$b/VTK/plate_000001.vtp" && fail "two different times compared identical"
echo "solidSPH and oscillatingPlateSPH (total-Lagrangian): solidEnergy.csv and $n .vtp files" \
     "byte-identical, 0 to $end s ($(grep -c . "$b/postProcessing/solidEnergy.csv") energy rows)"
# Two free bodies: refused, naming system/sphSchemes and solidFormulation.
geometry second > "$b/constant/geometryDict"
out=$(cd "$b" && "$bin/solidSPH" 2>&1); code=$?
[ $code -eq 1 ] || fail "two free bodies: exit $code, expected 1"
echo "$out" | grep -q 'system/sphSchemes.*solidFormulation' &&
    echo "$out" | grep -q "no contact between bodies" ||
    fail "two free bodies: the message lacks file, key or reason: $out"
echo "two free bodies with solidFormulation totalLagrangian: refused" \
     "($(echo "$out" | grep -m1 -o "has 2 free bodies[^)]*)"))"
