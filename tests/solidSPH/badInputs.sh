#!/bin/bash
# solidSPH's bad input: each check edits a copy of a case into something wrong, runs solidSPH
# and checks exit code 1 and a message naming the file, line and key (or the option) and what is
# wrong: a fluid or a wall region, a clamp without fixedParticles and fixedParticles without a
# clamp, walls solidSPH is not compiled with, every region fixed, an initial speed at c0, a
# vector of the other dimension, a term it is not compiled with, a misspelt or impossible
# material entry, a 2D shape in 3D, 'lattice concentric' on a sphere, modeShape misused,
# -dryRun with -parallel.
# Usage: badInputs.sh BIN_DIR TUTORIALS_DIR WORK_DIR
set -u
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../../validation/bin/caseFunctions"
bin=$(realpath "$1") tutorials=$(realpath "$2") work=$(realpath -m "$3")
export OMP_NUM_THREADS=1
rm -rf "$work" && mkdir -p "$work" || exit 1
pass=0 fail=0
source "$here/../regression/badInputCheck.sh"  # check NAME CASE APP OPTIONS FILE PATTERN EDIT

T=$tutorials/solidSpheres3D R=$tutorials/solidRings2D G=constant/geometryDict S=system/sphSchemes
check fluidRegion "$T" solidSPH "" "geometryDict\", line 25, key 'type'" \
      "region 'left' is a fluid: solidSPH runs solid regions only" \
      "sed -i '25s/solid;/fluid;/' $G"
check wallRegion "$T" solidSPH "" "geometryDict\", line 31, key 'type'" "region 'right' is a wall" \
      "sed -i '31s/solid;/wall;/; 33d' $G"
check clampWithoutFixedParticles "$T" solidSPH "" "geometryDict\", line 31, key 'fixed'" \
      "must say 'wallModel fixedParticles;'" "sed -i '31s/solid;/solid; fixed yes;/; 33d' $G"
check fixedParticlesWithoutClamp "$T" solidSPH "" "sphSchemes\", line 15, key 'wallModel'" \
      "no region of constant/geometryDict is 'fixed yes;'" \
      "sed -i 's/^wallModel .*/wallModel fixedParticles;/' $S"
check ghostWalls "$T" solidSPH "" "sphSchemes\", line 15, key 'wallModel'" "ghostParticles" \
      "sed -i 's/^wallModel .*/wallModel ghostParticles;/' $S"
check everyRegionFixed "$T" solidSPH "" "geometryDict\", line 21, key 'regions'" \
      "no solid region that moves" \
      "sed -i '25s/solid;/solid; fixed yes;/; 31s/solid;/solid; fixed yes;/; 27d; 33d' $G && sed -i 's/^wallModel .*/wallModel fixedParticles;/' $S"
check speedOfSound "$T" solidSPH "" "geometryDict\", line 27, key 'velocity'" \
      "initial speed 4100 m/s of region 'left' must be below c0" \
      "sed -i '27s/(81[^)]*)/(4100 0 0)/' $G"
check velocityDimension "$T" solidSPH "" "geometryDict\", line 27, key 'velocity'" \
      "vector of 3 components, found 2" "sed -i '27s/(81[^)]*)/(81 0)/' $G"
check termNotCompiled "$T" solidSPH "" "key 'densityDiffusion'" \
      "compiled without densityDiffusion" "echo 'densityDiffusion 0.1;' >> $S"
check misspeltMaterial "$T" solidSPH "" "solidProperties\", line 16, key 'nuu'" "did you mean 'nu'" \
      "sed -i 's/^nu /nuu /' constant/solidProperties"
check incompressible "$T" solidSPH "" "solidProperties\", line 16, key 'nu'" "must be below 0.5" \
      "sed -i 's/^nu .*/nu 0.5;/' constant/solidProperties"
check annulusIn3D "$T" solidSPH "" "geometryDict\", line 26, key 'annulus'" "is a 2D shape" \
      "sed -i '26s/.*/annulus { centre (0 0); innerRadius 0.1; outerRadius 0.2; }/' $G"
check concentricSphere "$T" solidSPH "" "geometryDict\", line 26, key 'lattice'" \
      "fills an annulus" "sed -i '26s/^/lattice concentric; /' $G"
check concentricOddWidth "$R" solidSPH "" "geometryDict\", line 27, key 'outerRadius'" \
      "whole number of dx" "sed -i '27s/outerRadius 0.04;/outerRadius 0.0405;/' $G"
# geometryDict's modeShape (a region's start in the first bending mode of a clamped beam)
check modeShapeWithVelocity "$R" solidSPH "" "geometryDict\", line 30, key 'modeShape'" \
      "either velocity or modeShape" \
      "sed -i '29a modeShape { clampAt 0; length 0.1; tipVelocity (0 1); }' $G"
check modeShapeConcentric "$R" solidSPH "" "geometryDict\", line 28, key 'lattice'" \
      "takes no fixedPart or modeShape" \
      "sed -i '29s/velocity.*/modeShape { clampAt -0.1; length 0.2; tipVelocity (0 1); }/' $G"
check modeShapeAxial "$R" solidSPH "" "geometryDict\", line 29, key 'tipVelocity'" \
      "x component must be 0" \
      "sed -i '28s/.*//; 29s/velocity.*/modeShape { clampAt -0.1; length 0.2; tipVelocity (1 0); }/' $G"
check modeShapeOutsideBeam "$R" solidSPH "" "geometryDict\", line 29, key 'clampAt'" \
      "lies outside the beam" \
      "sed -i '28s/.*//; 29s/velocity.*/modeShape { clampAt 0; length 0.01; tipVelocity (0 1); }/' $G"
check dryRunParallel "$T" solidSPH "-dryRun -parallel" "-dryRun" "without -parallel" true
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
