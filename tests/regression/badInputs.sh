#!/bin/bash
# Bad input, end to end: each case edits a copy of a tutorial into something wrong, runs the
# application, and checks that it stops with exit code 1 and a message that names the file,
# the key and what is wrong (never a crash, never a silent default).
# Every case that passes is a row of a markdown table (bad input -> error message), written to
# TABLE (default WORK_DIR/BAD-INPUTS.md; the committed copy is tests/regression/BAD-INPUTS.md).
# Usage: badInputs.sh BIN_DIR TUTORIALS_DIR WORK_DIR [TABLE]
set -u
# (absolute paths: each case runs inside its own folder)
bin=$(realpath "$1") tutorials=$(realpath "$2") work=$(realpath -m "$3")
mkdir -p "$work"
table=${4:-$work/BAD-INPUTS.md}
rows=$work/table.rows
: > "$rows"
pass=0 fail=0
export OMP_NUM_THREADS=1

# addRow NAME APP EDIT OPTIONS MESSAGE_FILE: one table row (the error's location line and reason).
addRow()
{
    local where reason input
    where=$(grep -m1 'FATAL ERROR' "$5" | sed 's/^--> sphSuite FATAL ERROR//; s/^ in //; s/:$//')
    reason=$(grep -m1 -A1 'FATAL' "$5" | tail -1 | sed 's/^ *//' | cut -c1-160)
    [ -n "$where" ] || where="(command line)"
    input=""
    [ "$3" = true ] || input="\`$(echo "$3" | sed "s|$work/checkpointSources/|SRC/|g; s/|/\\\\|/g" | cut -c1-140)\`"
    [ -z "$4" ] || input="$input options \`$4\`"
    printf '| %s | %s | %s | %s | %s | %s |\n' "$((pass + 1))" "$1" "$2" "$input" \
        "$(echo "$where" | sed 's/|/\\|/g')" "$(echo "$reason" | sed 's/|/\\|/g')" >> "$rows"
}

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
    # shellcheck disable=SC2086  # ARGS: extra command-line options, word-split on purpose
    ( cd "$dir" && timeout 20 "$bin/$app" ${ARGS:-} > stdout.txt 2> stderr.txt )
    local code=$?
    if [ $code -ne 1 ]; then
        echo "FAIL $name: exit code $code, expected 1"; sed 's/^/    /' "$dir/stderr.txt" | head -5; fail=$((fail + 1)); return
    fi
    if ! grep -qF "$file" "$dir/stderr.txt" || ! grep -qE "$text" "$dir/stderr.txt"; then
        echo "FAIL $name: message lacks '$file' or /$text/:"; sed 's/^/    /' "$dir/stderr.txt"; fail=$((fail + 1)); return
    fi
    echo "ok   $name: $(grep -m1 -A1 'FATAL' "$dir/stderr.txt" | tail -1 | sed 's/^ *//' | cut -c1-110)"
    addRow "$name" "$app" "$*" "${ARGS:-}" "$dir/stderr.txt"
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
check integratorUnknown damBreak $S "offers timeIntegration predictorCorrector or leapfrog; the case asks for 'verlet'" "sed -i 's/^timeIntegration .*/timeIntegration verlet;/' $S"
check integratorNotInSolid ringCollision $S "compiled with timeIntegration predictorCorrector" "sed -i 's/^timeIntegration .*/timeIntegration leapfrog;/' $S"
check termNotCompiled damBreak $S "compiled without transportVelocity" "echo 'transportVelocity on;' >> $S"
check hydrostaticWithoutGravity couette $S "needs gravity" "echo 'densityDiffusion { delta 0.1; hydrostatic yes; }' >> $S"
check densityDiffusionKey damBreak $S "unknown keyword 'hydrostatc'" "echo 'densityDiffusion { delta 0.1; hydrostatc yes; }' >> $S"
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
check artificialViscosityNotInChannel poiseuille $S "compiled without artificialViscosity" "echo 'artificialViscosity { zeta1 0.05; zeta2 0; }' >> $S"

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
check hillSteadyMisspelt periodicHill $P "unknown keyword 'windw'" "sed -i 's/window 27;/windw 27;/' $P"
check hillTransportMisspelt periodicHill $S "unknown keyword 'backgroundPresure'" "sed -i 's/backgroundPressure 225/backgroundPresure 225/' $S"
check hillTransportNegative periodicHill $S "'backgroundPressure' must be positive" "sed -i 's/backgroundPressure 225/backgroundPressure -225/' $S"
check hillTransportWord periodicHill $S "Valid: \\(off\\)" "sed -i 's/^transportVelocity .*/transportVelocity on;/' $S"
check transportNotInDamBreak damBreak $S "compiled without transportVelocity" "echo 'transportVelocity { backgroundPressure 1; }' >> $S"
check hillNoSlipWord periodicHill $S "Valid: \\(wallVelocity extrapolated\\)" "sed -i 's/^noSlip .*/noSlip partial;/' $S"
check interfaceDensityOnGhosts couette $S "interfaceDensity applies to boundary particles only" "echo 'interfaceDensity evolving;' >> $S"
check wallDensityFloorOnGhosts couette $S "wallDensityFloor applies to boundary particles only" "echo 'wallDensityFloor yes;' >> $S"
check wallDensityFloorOnHill periodicHill $S "always wetted and may pull" "echo 'wallDensityFloor yes;' >> $S"
check wallDensityFloorWord damBreak $S "wallDensityFloor" "echo 'wallDensityFloor maybe;' >> $S"
check openSidesWord damBreak $S "'top' is not a side of the 2D domain box" "echo 'openSides (top);' >> $S"
check openSidesInChannel couette $S "compiled without openSides" "echo 'openSides (yMax);' >> $S"
check extrapolatedNoWallDistance damBreak $S "needs the distances" "echo 'noSlip extrapolated;' >> $S"
check channelWallModelUnknown couette $S "offers wallModel ghostParticles or boundaryParticles" "sed -i 's/^wallModel .*/wallModel fixedParticles;/' $S"
check ghostVelocityOnBoundaryParticles poiseuille $S "ghostVelocity applies to ghostParticles walls only" "sed -i 's/^wallModel .*/wallModel boundaryParticles;/' $S && echo 'ghostVelocity noSlip;' >> $S"
check extrapolatedOnGhosts poiseuille $S "needs boundary-particle walls" "echo 'noSlip extrapolated;' >> $S"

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
check velocityGradientWord ringCollision $S "Valid: \(standard corrected kernelCorrected\)" "echo 'velocityGradient exact;' >> $S"
check velocityGradientInFluid couette $S "compiled without velocityGradient" "echo 'velocityGradient corrected;' >> $S"
check plateThick oscillatingPlate $P "not a thin plate" "sed -i 's/^thickness .*/thickness 0.06;/' $P"
check plateShortClamp oscillatingPlate $P "shorter than the kernel support" "sed -i 's/^clampLength .*/clampLength 0.002;/' $P"
check plateFewLayers oscillatingPlate $P "at least 4 are needed" "sed -i 's/^dx .*/dx 0.01;/' $P"
check plateVf oscillatingPlate $P "must be <= 0.5" "sed -i 's/^Vf .*/Vf 0.9;/' $P"
check plateNegativeLength oscillatingPlate $P "'length' must be positive" "sed -i 's/^length .*/length -0.2;/' $P"
check plateMisspelt oscillatingPlate $P "unknown keyword 'lenght'.*did you mean 'length'" "sed -i 's/^length /lenght /' $P"

# More dictionary damage, in every application's files.
check binaryControlDict damBreak $D "$D" "head -c 400 /bin/ls > $D"
check binarySchemes poiseuille $S "$S" "head -c 257 /bin/ls > $S"
check nulInDictionary couette $T "$T" "printf 'nu 1e-6\\000;\\n' >> $T"
check emptyControlDict poiseuille $D "missing required keyword 'application'" ": > $D"
check truncatedSchemes damBreak $S "end of file|never closed|missing ';'" "head -c \$(( \$(grep -bo '^xsph' $S | cut -d: -f1) + 10 )) $S > tmp && mv tmp $S"
check truncatedGeometry damBreak $B "end of file|missing ';'|missing required" "head -c \$(( \$(grep -bo '^tankHeight' $B | cut -d: -f1) + 14 )) $B > tmp && mv tmp $B"
check truncatedTransport poiseuille $T "end of file|missing ';'|missing required" "head -c \$(( \$(grep -bo '^nu ' $T | cut -d: -f1) + 5 )) $T > tmp && mv tmp $T"
check negativeDx damBreak $B "'dx' must be positive" "sed -i 's/^dx .*/dx -1e-3;/' $B"
check zeroColumn damBreak $B "'columnHeight' must be positive" "sed -i 's/^columnHeight .*/columnHeight 0;/' $B"
check gravityVectorSize damBreak $G "2 components" "sed -i 's/^value .*/value (0 -9.81 0);/' $G"
check densityBandInverted couette $S "0 < low < 1 < high" "echo 'densityBand (1.2 1.5);' >> $S"
check reorderZero poiseuille $S "reorderInterval" "echo 'reorderInterval 0;' >> $S"
check logIntervalFraction couette $D "logInterval must be a whole number" "sed -i 's/^logInterval .*/logInterval 2.5;/' $D"
check stepWriteFraction damBreak $D "counts steps and must be a whole number" "sed -i 's/^writeControl .*/writeControl timeStep;/; s/^writeInterval .*/writeInterval 2.5;/' $D"
check safetyTooLarge poiseuille $D "'safetyFactor' must be in the range" "sed -i 's/^safetyFactor .*/safetyFactor 5;/' $D"

# The new controlDict keys: checkpoints, restarts, the time-step floor.
check checkpointNegative couette $D "'checkpointInterval' must be non-negative" "echo 'checkpointInterval -1;' >> $D"
check checkpointWord poiseuille $D "expected a number, found .often." "echo 'checkpointInterval often;' >> $D"
check checkpointAfterEnd damBreak $D "checkpointInterval = 100 is longer than endTime" "echo 'checkpointInterval 100;' >> $D"
check checkpointStepsFraction couette $D "counts steps and must be a whole number" "printf 'checkpointControl timeStep;\\ncheckpointInterval 2.5;\\n' >> $D"
check checkpointControlUnknown poiseuille $D "Valid: \(runTime timeStep clockTime\)" "printf 'checkpointControl wallTime;\\ncheckpointInterval 1;\\n' >> $D"
check checkpointControlAlone damBreak $D "checkpointInterval is not" "echo 'checkpointControl timeStep;' >> $D"
check checkpointMisspelt couette $D "unknown keyword 'checkpointIntervall'.*did you mean 'checkpointInterval'" "echo 'checkpointIntervall 1;' >> $D"
check startFromUnknown poiseuille $D "Valid: \(startTime latestTime\)" "echo 'startFrom firstTime;' >> $D"
check startFromMisspelt damBreak $D "unknown keyword 'startfrom'.*did you mean 'startFrom'" "echo 'startfrom latestTime;' >> $D"
check startTimeNonZero couette $D "startTime must be 0" "sed -i 's/^startTime .*/startTime 5;/' $D"
check minDeltaTNegative poiseuille $D "'minDeltaT' must be non-negative" "echo 'minDeltaT -1e-6;' >> $D"
check minDeltaTFixedStep couette $D "only applies with 'adjustTimeStep yes;'" "sed -i 's/^adjustTimeStep .*/adjustTimeStep no;/; /^safetyFactor/d' $D && printf 'deltaT 1e-3;\\nminDeltaT 1e-6;\\n' >> $D"
check minDeltaTAboveEnd damBreak $D "minDeltaT = 1 is not below endTime" "echo 'minDeltaT 1;' >> $D"
# The output format and stopping: each entry accepted is used, or refused.
check writeFormatUnknown couette $D "Unknown writeFormat 'banana'. Valid: \(binary ascii\)" "printf 'writeFormat banana;\\nwritePrecision 3;\\n' >> $D"
check writeFormatSolid ringCollision $D "Unknown writeFormat 'ASCII'. Valid: \(binary ascii\)" "echo 'writeFormat ASCII;' >> $D"
check writePrecisionBinary poiseuille $D "only applies with 'writeFormat ascii;'" "echo 'writePrecision 3;' >> $D"
check writePrecisionRange damBreak $D "'writePrecision' must be in the range \[1, 17\]" "printf 'writeFormat ascii;\\nwritePrecision 30;\\n' >> $D"
check writePrecisionFraction couette $D "writePrecision must be a whole number of digits" "printf 'writeFormat ascii;\\nwritePrecision 6.5;\\n' >> $D"
check timePrecisionRefused oscillatingPlate $D "timePrecision is not a sphSuite entry" "echo 'timePrecision 6;' >> $D"
check stopAtUnknown poiseuille $D "Unknown stopAt 'nextWrite'. Valid: \(endTime writeNow noWriteNow\)" "echo 'stopAt nextWrite;' >> $D"

# Function objects (system/controlDict 'functions'): the type, the entry's keys, the probes.
check functionUnknownType couette $D "Unknown function object type probe. Valid types are: \(fieldMinMax fluidMonitor interfaceHeight probes\)" "printf 'functions\\n{\\n    probe1 { type probe; fields (U); }\\n}\\n' >> $D"
check functionUnknownTypeSolid ringCollision $D "Valid types are: \(fieldMinMax probes ringBodies solidEnergy\)" "printf 'functions { monitor { type fluidMonitor; } }\\n' >> $D"
check functionUnknownKey poiseuille $D "unknown keyword 'probeLocation'.*did you mean 'probeLocations'" "printf 'functions { probe1 { type probes; fields (U); probeLocation ((1e-3 5e-4)); } }\\n' >> $D"
check functionDisabledUnknownKey damBreak $D "unknown keyword 'feilds'" "printf 'functions { minMax { type fieldMinMax; enabled no; feilds (p); } }\\n' >> $D"
check probeOutsideDomain damBreak $D "probe 1 at \(0.1 2\) is outside the domain" "printf 'functions { probe1 { type probes; fields (p); probeLocations ((0.1 0.05) (0.1 2)); } }\\n' >> $D"
check probeUnknownField couette $D "unknown field 'T' in 'fields'. Valid: \(p U rho\)" "printf 'functions { probe1 { type probes; fields (p T); probeLocations ((1e-3 2e-3)); } }\\n' >> $D"
check probeNoLocation oscillatingPlate $D "missing required keyword 'probeLocations'" "printf 'functions { tip { type probes; fields (U); } }\\n' >> $D"
check functionWriteControl couette $D "Valid: \(timeStep writeTime runTime\)" "printf 'functions { minMax { type fieldMinMax; fields (U); writeControl adjustableRunTime; } }\\n' >> $D"
check functionsNotDictionary poiseuille $D "'functions' must be a dictionary of function objects" "echo 'functions (probes);' >> $D"
check functionEntryNotDictionary couette $D "must be a function object's sub-dictionary" "printf 'functions { probes yes; }\\n' >> $D"
check functionReplacesMonitor damBreak $D "must have 'type fluidMonitor;'" "printf 'functions { fluidMonitor { type fieldMinMax; fields (p); } }\\n' >> $D"
# An application's own monitors are its types only (each application's list shows its own).
check functionOtherAppType periodicHill $D "Unknown function object type damBreakFront. Valid types are: \(fieldMinMax fluidMonitor hillSample interfaceHeight probes\)" "printf 'functions { front { type damBreakFront; } }\\n' >> $D"
check functionOtherAppTypeSolid oscillatingPlate $D "Unknown function object type ringBodies. Valid types are: \(fieldMinMax plateTip probes solidEnergy\)" "printf 'functions { bodies { type ringBodies; } }\\n' >> $D"
check functionReplacesAppMonitor damBreak $D "the entry 'damBreak' replaces the built-in damBreakFront and must have 'type damBreakFront;'" "printf 'functions { damBreak { type fieldMinMax; fields (p); } }\\n' >> $D"
check appMonitorUnknownKey ringCollision $D "unknown keyword 'fields'" "printf 'functions { bodies { type ringBodies; fields (U); } }\\n' >> $D"
check hillSampleFractionalInterval periodicHill $D "writeInterval counts written times and must be a whole number" "printf 'functions { sample { type hillSample; writeInterval 1.5; } }\\n' >> $D"

# Checkpoint files: made once per application by a short run (tutorial:endTime, checkpoints at
# half of it and at the end), then damaged; valid HDF5 files of another program are written by
# tests/writeForeignHdf5 (built next to the applications' bin/).
ck=$work/checkpointSources
rm -rf "$ck" && mkdir -p "$ck"
for entry in couette:0.1 poiseuille:0.1 ringCollision:2e-6 oscillatingPlate:0.002; do
    t=${entry%%:*} end=${entry#*:}
    half=$(awk -v e="$end" 'BEGIN { printf "%.10g", e / 2 }')
    cp -r "$tutorials/$t" "$ck/$t" && rm -rf "$ck/$t"/VTK "$ck/$t"/postProcessing "$ck/$t"/checkpoints
    sed -i "s/^endTime .*/endTime $end;/; s/^writeInterval .*/writeInterval $half;/; /^checkpoint/d" "$ck/$t/system/controlDict"
    echo "checkpointInterval $half;" >> "$ck/$t/system/controlDict"
    app=$(awk '$1 == "application" { gsub(";", "", $2); print $2 }' "$ck/$t/system/controlDict")
    ( cd "$ck/$t" && "$bin/$app" > log 2>&1 ) || { echo "FAIL: making the $t checkpoint"; tail -5 "$ck/$t/log"; exit 1; }
done
"$bin/../tests/writeForeignHdf5" "$ck/foreign.h5" plain && "$bin/../tests/writeForeignHdf5" "$ck/formatOnly.h5" formatOnly ||
    { echo "FAIL: writing the foreign HDF5 files ($bin/../tests/writeForeignHdf5)"; exit 1; }
newest='$(ls checkpoints/checkpoint_*.h5 | tail -1)'
K="checkpoints/checkpoint_"
ARGS=-restart check restartWithoutCheckpoint couette "checkpoint_" "no checkpoint to continue from" "rm -rf checkpoints"
ARGS=-restart check checkpointTruncated couette "$K" "not a usable sphSuite checkpoint: HDF5 cannot open it" "cp -r $ck/couette/checkpoints . && f=$newest && head -c 30000 \$f > tmp && mv tmp \$f"
ARGS=-restart check checkpointEmpty poiseuille "$K" "not a usable sphSuite checkpoint: it is not an HDF5 file" "cp -r $ck/poiseuille/checkpoints . && : > $newest"
ARGS=-restart check checkpointGarbage couette "$K" "not a usable sphSuite checkpoint: it is not an HDF5 file" "cp -r $ck/couette/checkpoints . && head -c 70000 /bin/ls > $newest"
ARGS=-restart check checkpointIsDictionary poiseuille "$K" "it is not an HDF5 file" "cp -r $ck/poiseuille/checkpoints . && cp $D $newest"
ARGS=-restart check checkpointBitFlipped couette "$K" "not a usable sphSuite checkpoint" "cp -r $ck/couette/checkpoints . && f=$newest && printf '\\377\\377\\377\\377' | dd of=\$f bs=1 seek=40000 conv=notrunc status=none"
ARGS=-restart check checkpointOtherApp couette "$K" "written by poiseuilleSPH, not by couetteSPH" "cp -r $ck/poiseuille/checkpoints ."
ARGS=-restart check checkpointGeometryChanged couette "$K" "the geometry or dx changed" "cp -r $ck/couette/checkpoints . && sed -i 's/^dx .*/dx 2.5e-5;/' $C"
check latestTimeTruncated poiseuille "$K" "not a usable sphSuite checkpoint" "cp -r $ck/poiseuille/checkpoints . && f=$newest && head -c 2000 \$f > tmp && mv tmp \$f && echo 'startFrom latestTime;' >> $D"
ARGS="-restartFrom nowhere.h5" check restartFromMissing poiseuille "nowhere.h5" "checkpoint file does not exist" "true"
ARGS="-restart -restartFrom x.h5" check restartTwice couette "" "either -restart .* or -restartFrom FILE, not both" "true"
ARGS="-restartFrom" check restartFromNoFile damBreak "" "-restartFrom needs a checkpoint file" "true"
ARGS="-restartFrom constant/g" check restartFromDictionary damBreak "constant/g" "it is not an HDF5 file" "true"
ARGS="-restartFrom foreign.h5" check restartFromForeignHdf5 damBreak "foreign.h5" "HDF5 file of another program: the root attribute 'format' = .sphSuite checkpoint. is missing \(the file holds /fields" "cp $ck/foreign.h5 ."
ARGS=-restart check checkpointForeignHdf5 poiseuille "$K" "HDF5 file of another program" "cp -r $ck/poiseuille/checkpoints . && cp $ck/foreign.h5 $newest"
ARGS="-restartFrom formatOnly.h5" check restartFromFormatOnly couette "formatOnly.h5" "attribute 'version' is missing" "cp $ck/formatOnly.h5 ."

# Restarts of the elastic solids, and checkpoints crossing between fluid and solid applications.
ARGS="-restartFrom nowhere.h5" check solidRestartFromMissing ringCollision "nowhere.h5" "checkpoint file does not exist" "true"
ARGS=-restart check solidRestartWithoutCheckpoint oscillatingPlate "checkpoint_" "no checkpoint to continue from" "rm -rf checkpoints"
ARGS="-restartFrom foreign.h5" check solidRestartFromForeignHdf5 oscillatingPlate "foreign.h5" "HDF5 file of another program: the root attribute 'format'" "cp $ck/foreign.h5 ."
ARGS=-restart check solidCheckpointTruncated ringCollision "$K" "not a usable sphSuite checkpoint: HDF5 cannot open it" "cp -r $ck/ringCollision/checkpoints . && f=$newest && head -c \$(( \$(stat -c %s \$f) / 2 )) \$f > tmp && mv tmp \$f"
check solidLatestTimeTruncated oscillatingPlate "$K" "not a usable sphSuite checkpoint" "cp -r $ck/oscillatingPlate/checkpoints . && f=$newest && head -c 3000 \$f > tmp && mv tmp \$f && echo 'startFrom latestTime;' >> $D"
ARGS=-restart check solidGeometryChanged ringCollision "$K" "the geometry or dx changed" "cp -r $ck/ringCollision/checkpoints . && sed -i 's/^innerRadius .*/innerRadius 0.029;/' $R"
ARGS=-restart check fluidCheckpointToSolid ringCollision "$K" "written by couetteSPH, not by ringCollisionSPH" "cp -r $ck/couette/checkpoints ."
ARGS=-restart check solidCheckpointToFluid damBreak "$K" "written by ringCollisionSPH, not by damBreakSPH" "cp -r $ck/ringCollision/checkpoints ."
ARGS="-restartFrom rings.h5" check solidCheckpointToOtherSolid oscillatingPlate "rings.h5" "written by ringCollisionSPH, not by oscillatingPlateSPH" "cp \$(ls $ck/ringCollision/checkpoints/checkpoint_*.h5 | tail -1) rings.h5"

# The solid's formulation (issue 16): the total-Lagrangian solid is the plate's only; it has no
# contact between bodies, so ringCollisionSPH does not offer it; the terms it has no use for are
# refused (its run honours the controlDict as the updated-Lagrangian one does).
# The tutorial's schemes are the total-Lagrangian solid's; UL is the seed's updated-Lagrangian one.
UL=$tutorials/../validation/oscillatingPlate/updatedLagrangian/system/sphSchemes
check ringTotalLagrangian ringCollision $S "no contact between bodies" "echo 'solidFormulation totalLagrangian;' >> $S"
check plateFormulationUnknown oscillatingPlate $S "solidFormulation" "echo 'solidFormulation eulerian;' >> $S"
check plateLeapfrogUpdatedLagrangian oscillatingPlate $S "leapfrog steps the total-Lagrangian solid" "cp $UL $S && sed -i 's/^timeIntegration .*/timeIntegration leapfrog;/' $S"
check plateTotalLagrangianPredictorCorrector oscillatingPlate $S "use 'timeIntegration leapfrog;'" "sed -i 's/^timeIntegration .*/timeIntegration predictorCorrector;/' $S"
check plateTotalLagrangianArtificialStress oscillatingPlate $S "artificialStress.*no tensile instability" "echo 'artificialStress { xi 0.3; n 4; }' >> $S"
check plateTotalLagrangianXsph oscillatingPlate $S "xsph is a term of the updated-Lagrangian solid" "echo 'xsph 0.5;' >> $S"
check plateTotalLagrangianVelocityGradient oscillatingPlate $S "velocityGradient is a term of the updated-Lagrangian solid" "echo 'velocityGradient kernelCorrected;' >> $S"
check plateTotalLagrangianReorder oscillatingPlate $S "never re-sorts" "echo 'reorderInterval 100;' >> $S"

# Command-line errors.
out=$("$bin/couetteSPH" -case "$work/doesNotExist" 2>&1); code=$?
if [ $code -eq 1 ] && echo "$out" | grep -q "does not exist"; then echo "ok   missingCase"; echo "$out" > "$work/missingCase.txt"; addRow missingCase couetteSPH true "-case doesNotExist" "$work/missingCase.txt"; pass=$((pass + 1)); else echo "FAIL missingCase ($code)"; fail=$((fail + 1)); fi
out=$("$bin/couetteSPH" -foo 2>&1); code=$?
if [ $code -eq 1 ] && echo "$out" | grep -q "unknown option '-foo'"; then echo "ok   unknownOption"; echo "$out" > "$work/unknownOption.txt"; addRow unknownOption couetteSPH true "-foo" "$work/unknownOption.txt"; pass=$((pass + 1)); else echo "FAIL unknownOption ($code)"; fail=$((fail + 1)); fi
out=$("$bin/poiseuilleSPH" -help 2>&1); code=$?
if [ $code -eq 0 ] && echo "$out" | grep -q "Usage: poiseuilleSPH"; then echo "ok   help"; else echo "FAIL help ($code)"; fail=$((fail + 1)); fi

{
    echo "# Bad inputs and the errors they give"
    echo
    echo "Generated by \`tests/regression/badInputs.sh\` (CTest \`badInputs\`): each row edits a copy of a"
    echo "tutorial (the command runs in the copied case folder; \`-restart\` etc. are the command-line"
    echo "options given), runs the application and checks that it exits with status 1 and a message"
    echo "naming the file and what is wrong. None crashes, none is silently accepted. SRC/<app>/"
    echo "checkpoints are made by a short run of the tutorial with checkpoints at half its endTime"
    echo "and at the end (channels 0.1 s, rings 2 us, plate 2 ms); SRC/foreign.h5 (another program's"
    echo "HDF5 file) and SRC/formatOnly.h5 (only the checkpoint's format attribute) by"
    echo "tests/regression/writeForeignHdf5.c. $pass cases."
    echo
    echo "| # | case | application | bad input (edit in the case folder; options) | where (file, line, key) | error |"
    echo "|---|---|---|---|---|---|"
    cat "$rows"
} > "$table"
echo "$pass passed, $fail failed; table: $table"
[ $fail -eq 0 ]
