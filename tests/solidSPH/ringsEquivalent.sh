#!/bin/bash
# solidSPH against ringCollisionSPH: tutorials/solidRings2D (the rings of tutorials/ringCollision
# described in constant/geometryDict, 'lattice concentric') and tutorials/ringCollision, both run
# to END with ASCII output at 17 digits (every double exact), must write the same files byte for
# byte: solidEnergy.csv, bodies.csv and every .vtp (ringCollisionSPH names the body label
# 'ringId', solidSPH 'body'); the comparison is shown to fail on two different times.
# Usage: ringsEquivalent.sh BIN_DIR TUTORIALS_DIR WORK_DIR END
set -u
bin=$1 tutorials=$2 work=$3 end=$4
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../../validation/bin/caseFunctions"
export OMP_NUM_THREADS=1
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$work" && mkdir -p "$work" || exit 1
# The same folder name for both: the .pvd and .vtp names are the case's.
for t in ringCollision solidRings2D; do
    dir=$work/$t/rings
    mkdir -p "$work/$t" && cp -r "$tutorials/$t" "$dir" && cd "$dir" || exit 1
    ./Allclean
    sph_set system/controlDict endTime "$end"
    sph_set system/controlDict writeInterval "$(awk -v e="$end" 'BEGIN { print e / 2 }')"
    printf 'writeFormat ascii;\nwritePrecision 17;\n' >> system/controlDict
    sph_set system/sphSchemes reorderInterval 7  # re-sorted often: particles change cells
    app=$(sph_get system/controlDict application)
    "$bin/$app" > "log.$app" 2>&1 || { tail -20 "log.$app"; fail "$t: $app failed"; }
    cd - > /dev/null || exit 1
done
a=$work/ringCollision/rings b=$work/solidRings2D/rings
for f in postProcessing/solidEnergy.csv postProcessing/bodies.csv; do
    cmp "$a/$f" "$b/$f" || fail "$f differs"
done
n=0
for f in "$a"/VTK/rings_*.vtp; do
    g=$b/VTK/$(basename "$f")
    [ -f "$g" ] || fail "solidSPH wrote no $(basename "$g")"
    sed 's/Name="ringId"/Name="body"/' "$f" | cmp - "$g" ||
        fail "solidSPH's $(basename "$g") differs from ringCollisionSPH's"
    n=$((n + 1))
done
[ $n -ge 3 ] || fail "only $n times compared"
# The comparison can fail: the last time against the one before differs.
sed 's/Name="ringId"/Name="body"/' "$f" | cmp -s - "$b/VTK/rings_000001.vtp" &&
    fail "two different times compared identical"
echo "solidSPH and ringCollisionSPH: solidEnergy.csv, bodies.csv and $n .vtp files byte-identical," \
     "0 to $end s ($(grep -c . "$b/postProcessing/solidEnergy.csv") energy rows)"
