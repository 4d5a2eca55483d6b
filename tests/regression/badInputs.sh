#!/bin/bash
# Bad input, end to end: each case edits a copy of a tutorial into something wrong, runs the
# application, and checks that it stops with exit code 1 and a message that names the file,
# the key and what is wrong (never a crash, never a silent default).
# Usage: badInputs.sh BIN_DIR TUTORIALS_DIR WORK_DIR
set -u
bin=$1 tutorials=$2 work=$3
mkdir -p "$work"
pass=0 fail=0

# check NAME TUTORIAL EXPECTED_FILE EXPECTED_TEXT EDIT_COMMAND...
# EDIT_COMMAND runs inside the copied case; EXPECTED_TEXT is a grep -E pattern for stderr.
check()
{
    local name=$1 tutorial=$2 file=$3 text=$4
    shift 4
    local dir=$work/$name
    rm -rf "$dir" && cp -r "$tutorials/$tutorial" "$dir"
    rm -rf "$dir"/VTK "$dir"/postProcessing "$dir"/*.pvd
    ( cd "$dir" && eval "$@" )
    local app
    app=$(awk '$1 == "application" { gsub(";", "", $2); print $2 }' "$tutorials/$tutorial/system/controlDict")
    ( cd "$dir" && timeout 60 "$bin/$app" > stdout.txt 2> stderr.txt )
    local code=$?
    if [ $code -ne 1 ]; then
        echo "FAIL $name: exit code $code, expected 1"; sed 's/^/    /' "$dir/stderr.txt" | head -5; fail=$((fail + 1)); return
    fi
    if ! grep -qF "$file" "$dir/stderr.txt" || ! grep -qE "$text" "$dir/stderr.txt"; then
        echo "FAIL $name: message lacks '$file' or /$text/:"; sed 's/^/    /' "$dir/stderr.txt"; fail=$((fail + 1)); return
    fi
    echo "ok   $name: $(grep -m1 -A1 'FATAL' "$dir/stderr.txt" | tail -1 | sed 's/^ *//' | cut -c1-110)"
    pass=$((pass + 1))
}

C=constant/channelProperties T=constant/transportProperties E=constant/equationOfState
S=system/sphSchemes D=system/controlDict
check missingKey couette $T "missing required keyword 'nu'" "sed -i '/^nu /d' $T"
check misspeltKey couette $C "unknown keyword 'widht'.*did you mean 'width'" "sed -i 's/^width /widht /' $C"
check misspeltMissing poiseuille $C "unknown keyword 'bodyforce'.*did you mean 'bodyForce'" "sed -i 's/^bodyForce /bodyforce /' $C"
check wrongType couette $T "expected a number, found .abc." "sed -i 's/^nu .*/nu abc;/' $T"
check negativeViscosity couette $T "'nu' must be positive" "sed -i 's/^nu .*/nu -1e-6;/' $T"
check zeroDensity poiseuille $T "'rho0' must be positive" "sed -i 's/^rho0 .*/rho0 0;/' $T"
check dxLargerThanChannel couette $C "not smaller than the channel width" "sed -i 's/^dx .*/dx 5e-3;/' $C"
check dxNotDividing couette $C "whole number of particle spacings" "sed -i 's/^dx .*/dx 3e-4;/' $C"
check tooFewLayers couette $C "at least 4 are needed" "sed -i 's/^dx .*/dx 2e-3;/' $C"
check periodicTooShort poiseuille $C "shorter than two kernel supports" "sed -i 's/^length .*/length 3e-4;/' $C"
check vectorSize couette $C "2 components" "sed -i 's/^wallVelocity .*/wallVelocity (1 2 3);/' $C"
check plateNormalVelocity couette $C "slide along x" "sed -i 's/^wallVelocity .*/wallVelocity (1.25e-4 1e-5);/' $C"
check zeroBodyForce poiseuille $C "not zero" "sed -i 's/^bodyForce .*/bodyForce (0 0);/' $C"
check supersonic couette $E "Mach" "sed -i 's/^c0 .*/c0 1e-5;/' $E"
check gammaRange poiseuille $E "gamma" "sed -i 's/^gamma .*/gamma 0.5;/' $E"
check unknownEos poiseuille $E "Valid: \(Tait\)" "sed -i 's/^equationOfState .*/equationOfState Murnaghan;/' $E"
check endTimeZero couette $D "'endTime' must be positive" "sed -i 's/^endTime .*/endTime 0;/' $D"
check writeAfterEnd couette $D "longer than endTime" "sed -i 's/^writeInterval .*/writeInterval 100;/' $D"
check fixedStepMissing couette $D "missing required keyword 'deltaT'" "sed -i 's/^adjustTimeStep .*/adjustTimeStep no;/' $D"
check wrongApplication couette $D "this case is for 'poiseuilleSPH'" "sed -i 's/^application .*/application poiseuilleSPH;/' $D"
check badSwitch couette $D "adjustTimeStep" "sed -i 's/^adjustTimeStep .*/adjustTimeStep maybe;/' $D"
check schemeMismatch couette $S "compiled with viscosity Morris; the case asks for 'artificial'" "sed -i 's/^viscosity .*/viscosity artificial;/' $S"
check kernelMismatch poiseuille $S "compiled with kernel cubicSpline" "sed -i 's/^kernel .*/kernel wendlandC2;/' $S"
check termNotCompiled couette $S "compiled without densityDiffusion" "echo 'densityDiffusion 0.1;' >> $S"
check smoothingRange couette $S "smoothingLengthRatio" "sed -i 's/^smoothingLengthRatio .*/smoothingLengthRatio 0.5;/' $S"
check missingSemicolon couette $T "missing ';' at the end of entry 'nu'" "sed -i 's/^nu .*/nu 1e-6/' $T"
check unbalancedBrace poiseuille $S "never closed|unexpected" "echo 'artificialViscosity { zeta1 0.1;' >> $S"
check truncatedFile couette $D "end of file" "head -c \$(( \$(grep -bo '^endTime' $D | cut -d: -f1) + 12 )) $D > tmp && mv tmp $D"
check missingFile poiseuille $E "cannot|does not exist|No such" "rm $E"
check binaryGarbage couette $C "$C" "head -c 300 /bin/ls > $C"
check unknownMacro couette $C "'missingName'" "sed -i 's/^dx .*/dx \$missingName;/' $C"

# Dam break.
B=constant/damBreakProperties G=constant/g
check columnWiderThanTank damBreak $B "does not fit in the tank" "sed -i 's/^columnWidth .*/columnWidth 0.5;/' $B"
check columnHigherThanTank damBreak $B "higher than the tank" "sed -i 's/^columnHeight .*/columnHeight 0.2286;/' $B"
check dxLargerThanColumn damBreak $B "fewer than 4 particles across the column" "sed -i 's/^dx .*/dx 0.028575;/' $B"
check tankNotWhole damBreak $B "tankLength / dx = .* whole number" "sed -i 's/^tankLength .*/tankLength 0.4577;/' $B"
check gravityUp damBreak $G "gravity must point down" "sed -i 's/^value .*/value (0 9.81);/' $G"
check freeSurfaceP0 damBreak $E "free surface needs p0 = 0" "sed -i 's/^p0 .*/p0 100;/' $E"
check damBreakSupersonic damBreak $E "below the front speed" "sed -i 's/^c0 .*/c0 1;/' $E"
check xsphRange damBreak $S "'xsph' must be in the range" "sed -i 's/^xsph .*/xsph 2;/' $S"
check stressExponent damBreak $S "n must be a whole number" "sed -i 's/^artificialStress .*/artificialStress { xi 0.3; n 4.5; }/' $S"
check viscosityMisspelt damBreak $S "unknown keyword 'zeta3'" "sed -i 's/^artificialViscosity .*/artificialViscosity { zeta1 0.1; zeta3 0; }/' $S"
check ghostsNotInDamBreak damBreak $S "compiled with wallModel boundaryParticles" "sed -i 's/^wallModel .*/wallModel ghostParticles;/' $S"
check xsphNotInChannel poiseuille $S "compiled without xsph" "echo 'xsph 0.5;' >> $S"

# Periodic hill.
P=constant/periodicHillProperties
check hillResolutionFraction periodicHill $P "resolution .*whole number" "sed -i 's/^resolution .*/resolution 12.5;/' $P"
check hillResolutionTooLow periodicHill $P "'resolution' must be in the range" "sed -i 's/^resolution .*/resolution 2;/' $P"
check hillNuAndRe periodicHill $T "either nu here or Re" "echo 'nu 0.01;' >> $T"
check hillNoNu periodicHill $T "give nu .* or Re" "sed -i '/^Re /d' $P"
check hillTurbulentRe periodicHill $P "laminar" "sed -i 's/^Re .*/Re 5000;/' $P"
check hillNegativeBulk periodicHill $P "'bulkVelocity' must be positive" "sed -i 's/^bulkVelocity .*/bulkVelocity -1;/' $P"
check hillSupersonic periodicHill $E "below the peak speed" "sed -i 's/^c0 .*/c0 1;/' $E"
check hillLowerWallWord periodicHill $P "Valid: \\(hills flat\\)" "echo 'lowerWall wavy;' >> $P"
check hillSteadyMisspelt periodicHill $P "unknown keyword 'windw'" "sed -i 's/window 9;/windw 9;/' $P"
check hillNoSlipWord periodicHill $S "Valid: \\(wallVelocity extrapolated\\)" "sed -i 's/^noSlip .*/noSlip partial;/' $S"
check interfaceDensityOnGhosts couette $S "interfaceDensity applies to boundary particles only" "echo 'interfaceDensity evolving;' >> $S"
check extrapolatedNoWallDistance damBreak $S "needs the distances" "echo 'noSlip extrapolated;' >> $S"

# Elastic solids (rings, plate).
R=constant/ringProperties M=constant/solidProperties P=constant/plateProperties
check poissonHalf ringCollision $M "must be below 0.5" "sed -i 's/^nu .*/nu 0.5;/' $M"
check poissonAbove ringCollision $M "must be below 0.5" "sed -i 's/^nu .*/nu 0.7;/' $M"
check poissonNegative oscillatingPlate $M "is negative" "sed -i 's/^nu .*/nu -0.2;/' $M"
check youngNegative ringCollision $M "'E' must be positive" "sed -i 's/^E .*/E -1e7;/' $M"
check solidMisspelt ringCollision $M "unknown keyword 'poisson'.*Valid" "sed -i 's/^nu /poisson /' $M"
check ringsOverlap ringCollision $R "the rings overlap" "sed -i 's/^gap .*/gap -0.001;/' $R"
check ringsTouch ringCollision $R "the rings touch" "sed -i 's/^gap .*/gap 0;/' $R"
check ringRadiiSwapped ringCollision $R "must be larger than innerRadius" "sed -i 's/^outerRadius .*/outerRadius 0.02;/' $R"
check ringNegativeRadius ringCollision $R "'innerRadius' must be positive" "sed -i 's/^innerRadius .*/innerRadius -0.03;/' $R"
check ringNegativeDx ringCollision $R "'dx' must be positive" "sed -i 's/^dx .*/dx -0.001;/' $R"
check ringMisspelt ringCollision $R "unknown keyword 'outerRadious'.*did you mean 'outerRadius'" "sed -i 's/^outerRadius /outerRadious /' $R"
check ringWallNotWhole ringCollision $R "whole number of particle spacings" "sed -i 's/^dx .*/dx 0.0015;/' $R"
check ringTooFewLayers ringCollision $R "at least 3 are needed" "sed -i 's/^dx .*/dx 0.005;/' $R"
check ringSupersonic ringCollision $R "must be below 1" "sed -i 's/^machNumber .*/machNumber 1.2;/' $R"
check solidWallModel ringCollision $S "compiled with wallModel none" "sed -i 's/^wallModel .*/wallModel ghostParticles;/' $S"
check solidViscosityTerm ringCollision $S "compiled without viscosity" "echo 'viscosity Morris;' >> $S"
check solidStressMisspelt ringCollision $S "unknown keyword 'eps'" "sed -i 's/^artificialStress .*/artificialStress { eps 0.3; n 4; }/' $S"
check velocityGradientWord ringCollision $S "Valid: \(standard corrected\)" "echo 'velocityGradient exact;' >> $S"
check velocityGradientInFluid couette $S "no velocity gradient" "echo 'velocityGradient corrected;' >> $S"
check plateThick oscillatingPlate $P "not a thin plate" "sed -i 's/^thickness .*/thickness 0.06;/' $P"
check plateShortClamp oscillatingPlate $P "shorter than the kernel support" "sed -i 's/^clampLength .*/clampLength 0.002;/' $P"
check plateFewLayers oscillatingPlate $P "at least 4 are needed" "sed -i 's/^dx .*/dx 0.01;/' $P"
check plateVf oscillatingPlate $P "must be <= 0.5" "sed -i 's/^Vf .*/Vf 0.9;/' $P"
check plateNegativeLength oscillatingPlate $P "'length' must be positive" "sed -i 's/^length .*/length -0.2;/' $P"
check plateMisspelt oscillatingPlate $P "unknown keyword 'lenght'.*did you mean 'length'" "sed -i 's/^length /lenght /' $P"

# Command-line errors.
out=$("$bin/couetteSPH" -case "$work/doesNotExist" 2>&1); code=$?
if [ $code -eq 1 ] && echo "$out" | grep -q "does not exist"; then echo "ok   missingCase"; pass=$((pass + 1)); else echo "FAIL missingCase ($code)"; fail=$((fail + 1)); fi
out=$("$bin/couetteSPH" -foo 2>&1); code=$?
if [ $code -eq 1 ] && echo "$out" | grep -q "unknown option '-foo'"; then echo "ok   unknownOption"; pass=$((pass + 1)); else echo "FAIL unknownOption ($code)"; fail=$((fail + 1)); fi
out=$("$bin/poiseuilleSPH" -help 2>&1); code=$?
if [ $code -eq 0 ] && echo "$out" | grep -q "Usage: poiseuilleSPH"; then echo "ok   help"; pass=$((pass + 1)); else echo "FAIL help ($code)"; fail=$((fail + 1)); fi

echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
