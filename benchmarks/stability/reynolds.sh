# Reynolds-number study of the channel flows (sourced by ./run for the scene 'reynolds').
# Seed paper §5.1: "pressure waves propagating from the boundary ... become significant during
# simulations of higher Reynolds number flows and the calculation becomes unstable".
#
# Per variant (tutorial settings, or one cure), Re = 5, 20, 50 (Couette: 5, 50); every point
# runs (the time at which a run goes unstable is part of the result). Re enters the case as the tutorials' READMEs say: u_max = Re nu / width,
# Poiseuille bodyForce = 8 nu u_max / width^2, Couette wallVelocity = u_max, and the tutorial's
# sound-speed rule c0 = max(10 u_max, sqrt(bodyForce width / 0.01)) (Morris et al. 1997), which
# a c0 variant multiplies. dx 2e-4 (20 particles across). Run length: 160 s (10 x the tutorial's
# 16 s) up to Re 20; 48 s (3 x) at Re 50 and 100 (the number of steps grows as Re: CPU budget).
# Results: results/reynolds<Scene>.csv, results/reynolds<Scene>.png.
#
# The baseline runs the tutorial application (tutorials/scenes); the artificial-viscosity and
# density-diffusion variants run <scene>StabSPH (channelStabSPH.cpp: the same program plus those
# two terms).

# The scene's application (tutorials/scenes) and its twin with the two extra terms.
sceneApp() { sph_scene "$1" application; }
stabApp() { local app; app=$(sceneApp "$1") && echo "${app%SPH}StabSPH"; }

reynoldsCase()   # reynoldsCase SCENE RE C0FACTOR -> sets RE_EDITS and RE_PB (rho0 c0^2)
{
    local scene=$1 re=$2 f=$3
    local u F c0
    u=$(awk -v r="$re" 'BEGIN { printf "%.6g", r * 1e-6 / 4e-3 }')
    F=$(awk -v u="$u" 'BEGIN { printf "%.6g", 8e-6 * u / 1.6e-5 }')
    if [ "$scene" = poiseuille ]; then
        c0=$(awk -v u="$u" -v F="$F" -v f="$f" 'BEGIN { a = 10 * u; b = sqrt(F * 4e-3 / 0.01); printf "%.6g", f * (a > b ? a : b) }')
        RE_EDITS=("constant/channelProperties:bodyForce=($F 0)" "constant/equationOfState:c0=$c0")
    else
        c0=$(awk -v u="$u" -v f="$f" 'BEGIN { printf "%.6g", f * 10 * u }')
        RE_EDITS=("constant/channelProperties:wallVelocity=($u 0)" "constant/equationOfState:c0=$c0")
    fi
    RE_PB=$(awk -v c="$c0" 'BEGIN { printf "%.6g", 1000 * c * c }')
}

reynoldsVariant()   # reynoldsVariant SCENE NAME C0FACTOR APP [EDIT ...]; @PB@ in an edit = rho0 c0^2
{                   # REYNOLDS_T, when set, is the run length at every Re
    local scene=$1 name=$2 f=$3 app=$4; shift 4
    local re T e edits
    for re in $RE_LIST; do
        T=160
        [ "$re" -ge 50 ] && T=48
        [ -n "${REYNOLDS_T:-}" ] && T=$REYNOLDS_T
        [ $QUICK = 1 ] && T=1
        APP=$app
        BASE=("constant/channelProperties:dx=2e-4" "system/controlDict:endTime=$T"
              "system/controlDict:writeInterval=$([ $QUICK = 1 ] && echo 1 || echo 16)")
        reynoldsCase "$scene" "$re" "$f"
        edits=()
        for e in "$@"; do edits+=("${e//@PB@/$RE_PB}"); done
        point "$scene" "$name" "$re" "${RE_EDITS[@]}" "${edits[@]}"
    done
}

# The cure (benchmarks/stability/README.md): the boundary-particle walls of seed §4.2 (three
# staggered rows behind each plate, 'noSlip extrapolated'), alone, with the transport velocity
# of Adami, Hu & Adams (2013) at p_b = rho0 c0^2, and with it and density diffusion 0.1 (the
# periodic hill's settings, tutorials/poiseuilleRe50); 160 s at every Re (at Re 50 a wall strain of
# 2,000 for Poiseuille, 500 for Couette: the mirror ghosts fail at 180-390).
CURE_WALLS=("system/sphSchemes:wallModel=boundaryParticles" "system/sphSchemes:noSlip=extrapolated")
CURE_TV="system/sphSchemes:transportVelocity={ backgroundPressure @PB@; }"
CURE_DD="system/sphSchemes:densityDiffusion=0.1"
cureVariants()   # cureVariants SCENE
{
    REYNOLDS_T=160 reynoldsVariant "$1" boundaryParticles 1 "$(sceneApp "$1")" "${CURE_WALLS[@]}"
    REYNOLDS_T=160 reynoldsVariant "$1" boundaryParticlesTV 1 "$(sceneApp "$1")" "${CURE_WALLS[@]}" "$CURE_TV"
    REYNOLDS_T=160 reynoldsVariant "$1" boundaryParticlesTVDD 1 "$(sceneApp "$1")" "${CURE_WALLS[@]}" "$CURE_TV" "$CURE_DD"
}

# The cure against the sound speed (a two-parameter map, c0 x Re): the full cure at c0 x 0.5
# and x 2 (p_b = rho0 c0^2 follows c0).
cureC0Variants()   # cureC0Variants SCENE
{
    local f
    for f in 0.5 2; do
        REYNOLDS_T=160 reynoldsVariant "$1" "boundaryParticlesTVDD_c0x$f" "$f" "$(sceneApp "$1")" \
            "${CURE_WALLS[@]}" "$CURE_TV" "$CURE_DD"
    done
}

# Re-run one family of rows in both channels' results/reynolds<Scene>.csv (the other rows stay),
# then redraw the maps.
rerunRows()   # rerunRows TITLE VARIANTS_REGEX FUNCTION
{
    local title=$1 variants=$2 fn=$3
    for RS in poiseuille couette; do
        TUTORIAL=$(sph_scene "$RS" tutorial) || exit 2
        CSVNAME=reynolds${RS^}
        RE_LIST="5 20 50"
        [ "$RS" = couette ] && RE_LIST="5 50"
        echo "== $title, $RS"
        grep -Ev "^[^,]*,($variants)," "$RESULTS/$CSVNAME.csv" > "$RESULTS/$CSVNAME.csv.new"
        mv "$RESULTS/$CSVNAME.csv.new" "$RESULTS/$CSVNAME.csv"
        "$fn" "$RS"
        "$HERE/map" "$RESULTS/$CSVNAME.csv" "$RESULTS/$CSVNAME.png" \
            "$RS: Reynolds number per variant (dx 2e-4; 160 s to Re 20, 48 s above; the cure 160 s)" 2> /dev/null ||
            echo "run: map failed for $CSVNAME" >&2
        unset CSVNAME
    done
}

TIMEOUT=900
KEEP=1
for RS in ${REYNOLDS_SCENES-poiseuille couette}; do
    RE_LIST="5 20 50"
    [ "$RS" = couette ] && RE_LIST="5 50"
    [ $QUICK = 1 ] && RE_LIST="5"
    TUTORIAL=$(sph_scene "$RS" tutorial) || exit 2
    CSVNAME=reynolds${RS^}
    echo "scene,sweep,label,edits,endTime,classification,reason,error,wallSeconds" > "$RESULTS/$CSVNAME.csv"
    echo "== Reynolds study, $RS (work folder $WORK/$RS)"
    reynoldsVariant "$RS" tutorial 1 "$(sceneApp "$RS")"
    reynoldsVariant "$RS" densityDiffusion0.1 1 "$(stabApp "$RS")" "system/sphSchemes:densityDiffusion=0.1"
    if [ "$RS" = poiseuille ]; then
        reynoldsVariant "$RS" noSlipGhosts 1 "$(sceneApp "$RS")" "system/sphSchemes:ghostVelocity=noSlip"
        reynoldsVariant "$RS" c0x0.5 0.5 "$(sceneApp "$RS")"
        reynoldsVariant "$RS" c0x2 2 "$(sceneApp "$RS")"
        reynoldsVariant "$RS" zeta1_0.05 1 "$(stabApp "$RS")" "system/sphSchemes:artificialViscosity={ zeta1 0.05; zeta2 0; }"
    fi
    cureVariants "$RS"
    if [ $QUICK = 0 ]; then
        "$HERE/map" "$RESULTS/$CSVNAME.csv" "$RESULTS/$CSVNAME.png" \
            "$RS: Reynolds number per variant (dx 2e-4; 160 s to Re 20, 48 s above; the cure 160 s)" 2> /dev/null ||
            echo "run: map failed for $CSVNAME" >&2
    fi
    # the smoke version: every variant must have run (1 s at Re 5 is stable for all of them)
    if [ $QUICK = 1 ] && grep -v '^scene,' "$RESULTS/$CSVNAME.csv" | grep -qv ',stable,'; then
        echo "run: a quick Reynolds point of $RS is not stable" >&2; STATUS=1
    fi
    unset CSVNAME
done

# The cures' accuracy cost at the tutorial's own case (Poiseuille Re 5, dx 1e-4, 40 across):
# the tutorial's 16 s, and 160 s (10 x) for the tutorial settings.
# (when REYNOLDS_SCENES is unset, or with REYNOLDS_COST=1; the 160 s run only with
# REYNOLDS_LONG=1)
if [ $QUICK = 0 ] && { [ -z "${REYNOLDS_SCENES+set}" ] || [ "${REYNOLDS_COST:-0}" = 1 ]; }; then
    TUTORIAL=$(sph_scene poiseuille tutorial) || exit 2
    CSVNAME=cureCostPoiseuille
    echo "scene,sweep,label,edits,endTime,classification,reason,error,wallSeconds" > "$RESULTS/$CSVNAME.csv"
    echo "== cures' accuracy cost, Poiseuille Re 5 at the tutorial resolution dx 1e-4"
    BASE=("system/controlDict:endTime=16")
    APP=$(sceneApp poiseuille)
    point poiseuille cost tutorial
    point poiseuille cost c0x0.5 "constant/equationOfState:c0=0.008"
    point poiseuille cost c0x2 "constant/equationOfState:c0=0.032"
    APP=$(stabApp poiseuille)
    point poiseuille cost zeta1_0.05 "system/sphSchemes:artificialViscosity={ zeta1 0.05; zeta2 0; }"
    point poiseuille cost densityDiffusion0.1 "system/sphSchemes:densityDiffusion=0.1"
    if [ "${REYNOLDS_LONG:-0}" = 1 ]; then
        BASE=("system/controlDict:endTime=160" "system/controlDict:writeInterval=16")
        APP=$(sceneApp poiseuille)
        point poiseuille long160 tutorial
    fi
    unset CSVNAME
fi

# A background pressure p0 = 0.05 rho0 c0^2 (PHYSICS-NOTES: p0 > 0 keeps internal flows out of
# the negative pressures where the tensile instability lives), Re 50 and 20, with REYNOLDS_P0=1;
# rows appended to results/reynoldsPoiseuille.csv.
if [ $QUICK = 0 ] && [ "${REYNOLDS_P0:-0}" = 1 ]; then
    TUTORIAL=$(sph_scene poiseuille tutorial) || exit 2
    CSVNAME=reynoldsPoiseuille
    echo "== background pressure, Poiseuille"
    APP=$(sceneApp poiseuille)
    BASE=("constant/channelProperties:dx=2e-4" "system/controlDict:endTime=48" "system/controlDict:writeInterval=16")
    reynoldsCase poiseuille 50 1
    point poiseuille p0_0.05rhoc2 50 "${RE_EDITS[@]}" "constant/equationOfState:p0=0.78125"
    BASE=("constant/channelProperties:dx=2e-4" "system/controlDict:endTime=160" "system/controlDict:writeInterval=16")
    reynoldsCase poiseuille 20 1
    point poiseuille p0_0.05rhoc2 20 "${RE_EDITS[@]}" "constant/equationOfState:p0=0.125"
    unset CSVNAME
fi

# Only the cure's rows (REYNOLDS_CURE=1) or the cure against c0 (REYNOLDS_CURE_C0=1), re-run in
# results/reynolds<Scene>.csv; REYNOLDS_SCENES= skips the variants above:
#   REYNOLDS_SCENES= REYNOLDS_CURE=1 benchmarks/stability/run reynolds
if [ $QUICK = 0 ] && [ "${REYNOLDS_CURE:-0}" = 1 ]; then
    rerunRows "the cure" "boundaryParticles|boundaryParticlesTV|boundaryParticlesTVDD" cureVariants
fi
if [ $QUICK = 0 ] && [ "${REYNOLDS_CURE_C0:-0}" = 1 ]; then
    rerunRows "the cure against c0" "boundaryParticlesTVDD_c0x[0-9.]+" cureC0Variants
fi

# Couette at Re 50 for the full 160 s (10 x the tutorial's 16 s), with REYNOLDS_COUETTE_LONG=1:
# does the plane shear flow go unstable too once its walls have been sheared as long as the
# Poiseuille runs that failed? Row appended to results/reynoldsCouette.csv.
if [ $QUICK = 0 ] && [ "${REYNOLDS_COUETTE_LONG:-0}" = 1 ]; then
    TUTORIAL=$(sph_scene couette tutorial) || exit 2
    CSVNAME=reynoldsCouette
    APP=$(sceneApp couette)
    BASE=("constant/channelProperties:dx=2e-4" "system/controlDict:endTime=160" "system/controlDict:writeInterval=16")
    reynoldsCase couette 50 1
    point couette tutorial160s 50 "${RE_EDITS[@]}"
    unset CSVNAME
fi

# Stronger artificial viscosity, zeta1 0.2, Re 50 and 20, with REYNOLDS_AV=1 (rows appended to
# results/reynoldsPoiseuille.csv): zeta1 0.05 delayed the Re-50 blow-up the most.
if [ $QUICK = 0 ] && [ "${REYNOLDS_AV:-0}" = 1 ]; then
    TUTORIAL=$(sph_scene poiseuille tutorial) || exit 2
    CSVNAME=reynoldsPoiseuille
    RE_LIST="50 20"
    reynoldsVariant poiseuille zeta1_0.2 1 "$(stabApp poiseuille)" "system/sphSchemes:artificialViscosity={ zeta1 0.2; zeta2 0; }"
    unset CSVNAME
fi

# The tutorial settings at the tutorial's own resolution dx 1e-4, Re 50 over 48 s, with
# REYNOLDS_FINE=1 (row appended to results/reynoldsPoiseuille.csv): is the onset strain the
# same as at dx 2e-4?
if [ $QUICK = 0 ] && [ "${REYNOLDS_FINE:-0}" = 1 ]; then
    TUTORIAL=$(sph_scene poiseuille tutorial) || exit 2
    CSVNAME=reynoldsPoiseuille
    APP=$(sceneApp poiseuille)
    BASE=("system/controlDict:endTime=48" "system/controlDict:writeInterval=16")
    reynoldsCase poiseuille 50 1
    point poiseuille tutorial_dx1e-4 50 "${RE_EDITS[@]}"
    unset CSVNAME
fi
