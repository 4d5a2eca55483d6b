#!/bin/bash
# channelCompare on a flow along -x: the tutorials' Couette and Poiseuille cases and their mirror
# images (wallVelocity or bodyForce negated), measured from the committed OpenFOAM profiles at
# 40 cells (a 't,y,u' CSV; u negated for the mirror). The mirror must give the same errors
# (errors relative to the reference speed's magnitude) and pass as the original does; the flow
# the wrong way round (the mirror case with the original profiles, and the reverse) must fail.
# No solver runs.
# Usage: channelCompareSign.sh BIN_DIR SOURCE_DIR WORK_DIR
set -u
bin=$(realpath "$1") top=$(realpath "$2") work=$(realpath -m "$3")
source "$top/validation/bin/caseFunctions"
rm -rf "$work" && mkdir -p "$work" || exit 2
fail=0
bad() { echo "FAIL: $1"; fail=1; }

# scene, its drive key, the committed profile
reference=reference/openfoam/results
for entry in "couette wallVelocity validation/couette/$reference/profile_N40.csv" \
             "poiseuille bodyForce validation/poiseuille/$reference/profile_Re5_N40.csv"; do
    read -r scene key profile <<< "$entry"
    for c in plus minus; do
        cp -r "$top/tutorials/$scene" "$work/${scene}_$c" &&
            rm -rf "$work/${scene}_$c"/{VTK,postProcessing,*.pvd}
    done
    props=$work/${scene}_minus/constant/channelProperties
    drive=$(sph_get "$props" "$key")
    sph_set "$props" "$key" "$(echo "$drive" | sed 's/^( */(-/')"
    awk -F, -v OFS=, 'NR == 1 { print; next } { $3 = ($3 ~ /^-/) ? substr($3, 2) : "-" $3 } 1' \
        "$top/$profile" > "$work/${scene}_mirrored.csv"
    compare() { "$bin/channelCompare" -case "$work/${scene}_$1" -reference "$2" -label "$3" \
                    -steadyTolerance 0.01 -transientTolerance 0.02 \
                    > "$work/${scene}_$1_$3.log" 2>&1; }
    compare plus "$top/$profile" same; plus=$?
    compare minus "$work/${scene}_mirrored.csv" same; minus=$?
    compare minus "$top/$profile" wrongWay; wrongMinus=$?
    compare plus "$work/${scene}_mirrored.csv" wrongWay; wrongPlus=$?
    echo "$scene: $key $drive and its mirror: exit $plus / $minus;" \
         "the flow the wrong way round: exit $wrongMinus / $wrongPlus"
    [ $plus -eq 0 ] || bad "$scene: the tutorial's OpenFOAM profile does not pass"
    [ $minus -eq 0 ] || bad "$scene: its mirror image does not pass"
    cmp -s "$work/${scene}_plus/postProcessing/channelErrors_same.csv" \
           "$work/${scene}_minus/postProcessing/channelErrors_same.csv" ||
        bad "$scene: the mirror image's errors differ from the original's"
    largest=$(awk -F, 'NR > 1 && $3 > m { m = $3 } END { print m }' \
                  "$work/${scene}_minus/postProcessing/channelErrors_same.csv")
    echo "   largest error, original and mirror: $largest of the reference speed"
    [ $wrongMinus -eq 1 ] || bad "$scene: a flow along +x passes against $key along -x"
    [ $wrongPlus -eq 1 ] || bad "$scene: a flow along -x passes against $key along +x"
done
[ $fail -eq 0 ] && echo "channelCompare sign: PASSED" || echo "channelCompare sign: FAILED"
exit $fail
