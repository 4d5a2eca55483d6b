#!/bin/bash
# openSides (system/sphSchemes): fluid leaving the domain through an open side is removed.
# A block of water thrown out of an open tank (openTop.geometryDict, no gravity): without
# openSides the blow-up guard stops the run once the block is a box size above the domain
# (exit 1, "left the domain"); with 'openSides (yMax);' the run reaches its end, the log counts
# the removed particles, the last .vtp holds that many fewer particles, none above the domain's
# top, and the block resting on the floor is all still there. Bad input: a side that is not one
# of the domain box's, and openSides in an application whose Model does not allow it.
# Usage: openSides.sh BIN_DIR TUTORIALS_DIR WORK_DIR
set -u
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../../validation/bin/caseFunctions"
bin=$(realpath "$1") tutorials=$(realpath "$2") work=$(realpath -m "$3")
export OMP_NUM_THREADS=1
rm -rf "$work" && mkdir -p "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }

prepare()  # NAME: the fluidDamBreak2D tutorial made into the open-tank case
{
    cp -r "$tutorials/fluidDamBreak2D" "$work/$1" && cd "$work/$1" || exit 1
    rm -rf VTK postProcessing checkpoints ./*.pvd
    "$here/openTopCase.sh" || exit 1
    sph_set system/controlDict endTime 0.2
    sph_set system/controlDict writeInterval 0.05
}

prepare closed
timeout 120 "$bin/fluidSPH" > log 2> err; code=$?
[ $code -eq 1 ] || fail "without openSides: exit code $code, expected 1 (the guard)"
grep -q "left the domain" err || fail "without openSides: no 'left the domain' in the message"
echo "ok   without openSides: the guard stops the run ($(grep -m1 'failed:' err | sed 's/^ *//'))"

prepare open
echo "openSides (yMax);" >> system/sphSchemes
timeout 120 "$bin/fluidSPH" > log 2> err || { cat err; fail "with openSides: exit code $?"; }
grep -q "open sides yMax" log || fail "the log does not name the open side"
removed=$(awk '/^Open sides, in all:/ { print $5 }' log)
[ -n "$removed" ] && [ "$removed" -gt 0 ] || fail "no particle removed (log: '$removed')"
/usr/bin/python3 - "$work/open" "$removed" <<'PY' || fail "the output does not show the removal"
import sys, glob, re
case, removed = sys.argv[1], int(sys.argv[2])
import xml.etree.ElementTree as ET
import vtk
def points(path):  # the point count and the fluid particles' y
    r = vtk.vtkXMLPolyDataReader(); r.SetFileName(path); r.Update()
    pd = r.GetOutput()
    t = pd.GetPointData().GetArray("type")
    ys = [pd.GetPoint(k)[1] for k in range(pd.GetNumberOfPoints()) if t.GetValue(k) == 0]
    return pd.GetNumberOfPoints(), ys
files = [d.get("file") for d in ET.parse(case + "/open.pvd").getroot().iter("DataSet")]
n0, y0 = points(case + "/" + files[0])
n1, y1 = points(case + "/" + files[-1])
print("first %d particles (%d fluid), last %d (%d fluid), log removed %d, highest fluid y %.4f"
      % (n0, len(y0), n1, len(y1), removed, max(y1)))
pool = sum(1 for y in y0 if y < 0.05)
assert n0 - n1 == removed, "count"
assert max(y1) <= 0.3, "a fluid particle above the open top"
assert len(y1) >= pool, "fluid of the resting pool removed"
assert removed == len(y0) - pool, "not all of the thrown block left"
PY
echo "ok   with openSides (yMax): $removed particles removed, the run reached its end"

prepare badSide
echo "openSides (zMax);" >> system/sphSchemes
timeout 60 "$bin/fluidSPH" > log 2> err; code=$?
[ $code -eq 1 ] && grep -q "key 'openSides'" err && grep -q "not a side of the 2D domain box" err ||
    fail "openSides (zMax) in 2D: exit $code, $(cat err)"
echo "ok   openSides (zMax) in 2D refused: $(grep -m1 -A1 FATAL err | tail -1 | sed 's/^ *//')"

cp -r "$tutorials/couette" "$work/couette" && cd "$work/couette" || exit 1
echo "openSides (yMax);" >> system/sphSchemes
timeout 60 "$bin/couetteSPH" > log 2> err; code=$?
[ $code -eq 1 ] && grep -q "openSides" err || fail "openSides in couetteSPH: exit $code"
echo "ok   openSides in couetteSPH refused: $(grep -m1 -A1 FATAL err | tail -1 | sed 's/^ *//')"

if command -v mpirun > /dev/null && [ -n "${SPH_TEST_MPI:-}" ]; then
    prepare parallel  # its decomposeParDict: 3 subdomains
    echo "openSides (yMax);" >> system/sphSchemes
    OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 timeout 60 \
        mpirun --oversubscribe -np 3 "$bin/fluidSPH" -parallel > log 2> err; code=$?
    [ $code -ne 0 ] && grep -q "not available in a decomposed run" err ||
        fail "openSides with -parallel: exit $code, $(head -5 err)"
    echo "ok   openSides with -parallel refused: $(grep -m1 -A1 FATAL err | tail -1 | sed 's/^ *//')"
fi
echo "openSides: all checks passed"
