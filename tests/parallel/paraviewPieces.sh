#!/bin/bash
# ParaView opens a decomposed run's pieces (tests/parallel/paraviewPieces.py): the dam break to
# t = 0.002 s serially and on 3 processes (default output: a .pvtp per time), then Debian's
# pvbatch (under xvfb-run, as tests/paraview/paraviewOpens.sh) loads both .pvd files.
#   paraviewPieces.sh BIN TUTORIAL WORK MPIEXEC
# SPH_PARAVIEW_PYTHON: ParaView's Python modules (bin/setup unpacks python3-paraview there).
set -u
bin=$(realpath "$1") tutorial=$(realpath "$2") work=$(realpath -m "$3") mpiexec=$4
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../../validation/bin/caseFunctions"
export OMP_NUM_THREADS=1 OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
command -v pvbatch > /dev/null && command -v xvfb-run > /dev/null ||
    { echo "FAIL: pvbatch or xvfb-run missing (bin/setup installs paraview and xvfb)"; exit 1; }
pyDir=${SPH_PARAVIEW_PYTHON:+$SPH_PARAVIEW_PYTHON/usr/lib/python3/dist-packages}
[ -z "$pyDir" ] || [ -d "$pyDir/paraview" ] ||
    { echo "FAIL: no ParaView Python modules in $pyDir (bin/setup unpacks them)"; exit 1; }
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 2
for c in serial pieces; do
    cp -r "$tutorial" $c && rm -rf $c/VTK $c/postProcessing $c/*.pvd $c/checkpoints
    sph_set $c/system/controlDict endTime 0.002 && sph_set $c/system/controlDict writeInterval 0.001
    sph_set $c/system/decomposeParDict numberOfSubdomains 3
done
"$bin/damBreakSPH" -case serial > log.serial 2>&1 ||
    { tail -5 log.serial; echo "FAIL: serial"; exit 1; }
"$mpiexec" --oversubscribe -np 3 "$bin/damBreakSPH" -parallel -case pieces > log.pieces 2>&1 ||
    { tail -5 log.pieces; echo "FAIL: mpirun -np 3"; exit 1; }
grep -q 'file="VTK/pieces_000002.pvtp"' pieces/pieces.pvd ||
    { echo "FAIL: no .pvtp listed"; exit 1; }
PYTHONPATH=$pyDir${PYTHONPATH:+:$PYTHONPATH} LIBGL_ALWAYS_SOFTWARE=1 \
    xvfb-run -a -s "-screen 0 640x480x24" pvbatch "$here/paraviewPieces.py" \
    "$work/pieces/pieces.pvd" "$work/serial/serial.pvd" > log.pvbatch 2>&1
code=$?
grep -E "^(OK|FAIL|pieces)" log.pvbatch | cut -c1-200
[ $code -eq 0 ] && grep -q "^OK" log.pvbatch ||
    { tail -5 log.pvbatch; echo "FAIL: pvbatch (exit $code)"; exit 1; }
