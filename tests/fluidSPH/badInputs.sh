#!/bin/bash
# fluidSPH's bad input: each check edits a copy of a case into something wrong, runs fluidSPH
# (or damBreakSPH) and checks exit code 1 and a message naming the file and key (or the option)
# and what is wrong: a dimension mismatch, no fluid region, a solid region, a hydrostatic gravity
# other than constant/g's, an unknown term, walls fluidSPH is not compiled with, 'noSlip
# extrapolated' without a wall region, a wallSuction that is not a switch, the square duct's
# periodic axis off the dx lattice, shorter than 4 h, a wall ending at its face, a fluid region
# cut by it, a periodic entry that is not a sub-dictionary, -dryRun with -parallel, -dryRun for
# another application; and a blow-up: a particle that crossed a wall.
# Usage: badInputs.sh BIN_DIR TUTORIALS_DIR CASE3D_DIR WORK_DIR
set -u
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../../validation/bin/caseFunctions"
bin=$(realpath "$1") tutorials=$(realpath "$2") case3D=$(realpath "$3") work=$(realpath -m "$4")
export OMP_NUM_THREADS=1 OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
rm -rf "$work" && mkdir -p "$work" || exit 1
pass=0 fail=0

source "$here/../regression/badInputCheck.sh"  # check NAME CASE APP OPTIONS FILE PATTERN EDIT

T=$tutorials/fluidDamBreak2D G=constant/geometryDict S=system/sphSchemes
check gravityDimension "$case3D" fluidSPH "" "constant/g\", line 13, key 'value'" \
      "vector of 3 components, found 2" "sed -i 's/^value .*/value (0 -9.81);/' constant/g"
check geometryDimension "$T" fluidSPH "" "geometryDict\", line" "rectangle.*2D|3D" \
      "sed -i 's/^dimensions .*/dimensions 3;/' $G && sed -i 's/^value .*/value (0 0 -9.81);/' constant/g && sed -i 's/gravity (0 -9.81)/gravity (0 0 -9.81)/' $G"
check noFluidRegion "$T" fluidSPH "" "geometryDict\", line 19, key 'regions'" "no fluid region" \
      "python3 -c \"s=open('$G').read(); open('$G','w').write(s[:s.index('    water')] + s[s.index('    tank'):])\""
check solidRegion "$T" fluidSPH "" "key 'type'" "region 'water' is a solid" \
      "sed -i 's/type        fluid;/type        solid;/' $G"
check hydrostaticGravity "$T" fluidSPH "" "key 'gravity'" "differs from constant/g" \
      "sed -i 's/gravity (0 -9.81)/gravity (0 -9.8)/' $G"
check unknownTerm "$T" fluidSPH "" "sphSchemes\", line 27, key 'densityDifusion'" \
      "did you mean 'densityDiffusion'" "echo 'densityDifusion 0.1;' >> $S"
check termNotCompiled "$T" fluidSPH "" "key 'kernelCorrection'" "compiled without kernelCorrection" \
      "echo 'kernelCorrection on;' >> $S"
check ghostWalls "$T" fluidSPH "" "key 'wallModel'" "compiled with wallModel boundaryParticles" \
      "sed -i 's/^wallModel .*/wallModel ghostParticles;/' $S"
D=$tutorials/squareDuct
check noSlipNoWall "$D" fluidSPH "" "key 'noSlip'" "noSlip extrapolated' extrapolates the velocity into the walls: constant/geometryDict has no wall" \
      "python3 -c \"s=open('$G').read(); open('$G','w').write(s[:s.index('    duct')] + '}\\\\n')\""
check wallSuctionWord "$D" fluidSPH "" "key 'wallSuction'" "switch" \
      "sed -i 's/^wallSuction .*/wallSuction maybe;/' $S"
check periodOffLattice "$D" fluidSPH "" "geometryDict\", line 22, key 'x'" "not a whole multiple of dx" \
      "sed -i 's/(0 3e-4);/(0 3.2e-4);/' $G"
check periodShort "$D" fluidSPH "" "geometryDict\", line 22, key 'x'" "shorter than two kernel supports" \
      "sed -i 's/(0 3e-4);/(0 2.5e-4);/; s/max (3e-4 1e-3 1e-3)/max (2.5e-4 1e-3 1e-3)/' $G"
check wallEndsAtFace "$D" fluidSPH "" "key 'duct'" "reaches a periodic face .x. but does not continue" \
      "sed -i 's/min (-1e-3 /min (0 /g' $G"
check regionCutByFace "$D" fluidSPH "" "key 'water'" "region 'water' crosses a periodic face" \
      "sed -i 's/max (3e-4 1e-3 1e-3)/max (4e-4 1e-3 1e-3)/; s/min (0 0 0); max/min (1e-4 0 0); max/' $G"
# A blow-up: the guard stops a fluid particle that went into a wall region (the density band and
# the time-step floor widened so that they do not stop it first).
check wallCrossing "$T" fluidSPH "" "blew up" "fluid\) failed: the particle crossed a wall" \
      "cp '$here/wallImpact.geometryDict' $G && echo 'value (0 0);' > constant/g && sph_set constant/equationOfState c0 40 && sph_set system/controlDict endTime 0.05 && echo 'minDeltaT 0;' >> system/controlDict && echo 'densityBand (0.1 10);' >> $S && sph_set $S densityDiffusion 0 && sph_set $S interfaceDensity fixed"
check periodicNotDict "$T" fluidSPH "" "key 'periodic'" "periodic expects a sub-dictionary" \
      "sed -i 's/^dx .*/&\\nperiodic (x);/' $G"
check dryRunParallel "$T" fluidSPH "-dryRun -parallel" "-dryRun" "without -parallel" true
check dryRunOtherApp "$tutorials/damBreak" damBreakSPH "-dryRun" "unknown option '-dryRun'" "." true
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
