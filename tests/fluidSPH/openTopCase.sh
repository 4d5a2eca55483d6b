#!/bin/bash
# Run inside a copy of tutorials/fluidDamBreak2D: makes it the open-tank case of openSides.sh
# (openTop.geometryDict, no gravity, c0 40 m/s, no density diffusion: its hydrostatic part needs
# gravity). With 'open': also 'openSides (yMax);'; with a second argument 'xsph': also XSPH
# (its correction is stored apart from the other rates, and must be removed with them).
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../../validation/bin/caseFunctions"
cp "$here/openTop.geometryDict" constant/geometryDict || exit 1
sed -i 's/^value .*/value (0 0);/' constant/g
sph_set constant/equationOfState c0 40
sph_set system/sphSchemes densityDiffusion 0
[ "${1:-}" != open ] || echo "openSides (yMax);" >> system/sphSchemes
[ "${2:-}" != xsph ] || sph_set system/sphSchemes xsph 0.5
