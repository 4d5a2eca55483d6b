#!/bin/bash
# Every validation gate can fail: each gate script's check mode (validation/*/Allrun check FILE,
# validation/periodicHill/checkWalls check, validation/bin/channelStudy check,
# tests/examples/dragChannel.sh check) is fed the committed figures, which pass, and copies with
# one figure made wrong (beyond the tolerance, empty, nan, not falling with resolution), each of
# which must fail. No solver runs.
# Usage: gateChecks.sh SOURCE_DIR WORK_DIR
set -u
top=$(realpath "$1") work=$(realpath -m "$2")
rm -rf "$work" && mkdir -p "$work" || exit 2
V=$top/validation
source "$V/bin/caseFunctions"  # sph_field
fail=0 cases=0

# expect pass|fail WHAT CMD...: the check's exit status must say pass (0) or fail (1)
expect()
{
    local want=$1 what=$2 rc; shift 2
    cases=$((cases + 1))
    "$@" > "$work/last.log" 2>&1; rc=$?
    if { [ "$want" = pass ] && [ $rc -eq 0 ]; } || { [ "$want" = fail ] && [ $rc -eq 1 ]; }; then
        echo "ok   $want: $what"
    else
        echo "FAIL: expected $want, got exit $rc: $what"
        sed 's/^/     /' "$work/last.log"; fail=1
    fi
}
# wrong IN KEY COLUMN VALUE: IN with the COLUMN of the row whose first field is KEY set to VALUE
# (a file in WORK; its path on stdout)
n=0
wrong()
{
    n=$((n + 1))
    local out=$work/wrong$n.csv
    awk -F, -v OFS=, -v key="$2" -v name="$3" -v value="$4" '
        NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; if (!(name in c)) exit 3; print; next }
        $1 == key { $c[name] = value } { print }' "$1" > "$out" ||
        { echo "no column $3 in $1" >&2; exit 2; }
    echo "$out"
}
# rows IN N: the header and the first N rows of IN
rows() { n=$((n + 1)); head -$(($2 + 1)) "$1" > "$work/rows$n.csv"; echo "$work/rows$n.csv"; }

echo "== a summary without runs"
head -1 "$V/damBreak/results/summary.csv" > "$work/noRuns.csv"
for g in damBreak/Allrun oscillatingPlate/Allrun ringCollision/Allrun periodicHill/Allrun \
         periodicHill/checkWalls; do
    expect fail "$g on a header alone" "$V/$g" check "$work/noRuns.csv"
done

# wrongFigures GATE FILE [MORE...]: each line of stdin, 'KEY|COLUMN|VALUE|WHAT', is FILE with
# that one figure wrong, which GATE's check mode (with MORE after the file) must fail
wrongFigures()
{
    local gate=$1 file=$2 key column value what; shift 2
    while IFS='|' read -r key column value what; do
        expect fail "$what" "$gate" check "$(wrong "$file" "$key" "$column" "$value")" "$@"
    done
}

echo "== dam break (a/50 within 2% of interFoam; the difference falls with resolution above 2%, stays within 2% below)"
G=$V/damBreak/Allrun D=$V/damBreak/results/summary.csv
expect pass "committed study" "$G" check "$D"
wrongFigures "$G" "$D" <<'END'
50|maxRelDiffInterFoam|2.1|a/50 2.1%
50|maxRelDiffInterFoam||a/50 empty
50|maxRelDiffInterFoam|-nan|a/50 -nan
100|maxRelDiffInterFoam|2.2|a/100 2.2% (a/50 within 2%, a/100 not)
END
D2=$(rows "$D" 2)
expect pass "CI pair a/25, a/50" "$G" check "$D2"
wrongFigures "$G" "$D2" <<'END'
50|maxRelDiffInterFoam|2.05|CI pair, a/50 2.05%
END

echo "== oscillating plate (H/dx 20 within 5% of theory; committed period +-1%; error falls)"
G=$V/oscillatingPlate/Allrun P=$V/oscillatingPlate/results/summary.csv
expect pass "committed study" "$G" check "$P"
wrongFigures "$G" "$P" <<'END'
20|relativeError|0.052|H/dx 20 +5.2%
20|relativeError|-0.06|H/dx 20 -6%
20|relativeError|nan|H/dx 20 nan
10|relativeError|0.04|H/dx 10 +4% (H/dx 20 not below it)
END
P1=$(rows "$P" 1)
expect pass "CI run H/dx 5 against the committed period" "$G" check "$P1" "$P"
T5=$(awk -F, '$1 == 5 { printf "%.8g", $7 * 1.015 }' "$P")
wrongFigures "$G" "$P1" "$P" <<< "5|periodSPH|$T5|CI run H/dx 5, period 1.5% off the committed"

echo "== oscillating plate, total-Lagrangian (H/dx 20 within 2% of the continuum, 2.47% of theory; H/dx 10 within 7%; energy; error falls)"
G=$V/oscillatingPlate/AllrunTotalLagrangian P=$V/oscillatingPlate/results/totalLagrangian/summary.csv
expect pass "committed study" "$G" check "$P"
T20=$(awk -F, '$1 == 20 { printf "%.8g", 0.25521 * 1.0205 }' "$P")
T10=$(awk -F, '$1 == 10 { printf "%.8g", 0.25521 * 1.0705 }' "$P")
wrongFigures "$G" "$P" <<END
20|periodSPH|$T20|H/dx 20 2.05% off the continuum
20|relativeError|0.025|H/dx 20 +2.5% off thin-plate theory
20|periodSPH|nan|H/dx 20 period nan
10|periodSPH|$T10|H/dx 10 7.05% off the continuum
20|energyRise|2e-4|H/dx 20 energy rose 2e-4 E0
20|energyRise||H/dx 20 energy rise empty
10|viscousWork|0|H/dx 10 loss without viscous work
10|energyLoss|-0.01|H/dx 10 energy gained 1%
END
P1=$(rows "$P" 1)
expect pass "CI run H/dx 10" "$G" check "$P1"
wrongFigures "$G" "$P1" <<< "10|periodSPH|$T10|CI run H/dx 10, 7.05% off the continuum"
expect fail "total-Lagrangian plate on a header alone" "$G" check "$work/noRuns.csv"

echo "== ring collision (intact, rebound, separated, momentum, energy balance; fracture)"
G=$V/ringCollision/Allrun R=$V/ringCollision/results/summary.csv
expect pass "committed study" "$G" check "$R"
lost=$(sph_field "$R" asOn energyLoss)
wrongFigures "$G" "$R" <<END
asOn|energyBalanceError|0.2|energy balance error 0.2
asOn|energyBalanceError||energy balance error empty
asOn|energyBalanceError|-nan|energy balance error -nan
asOn|energyBalanceError|$lost|balance without the viscous work (= energyLoss)
asOn|momentumError|1e-9|momentum error 1e-9
asOn|momentumError|-nan|momentum error -nan
asOn|finalUx0|5.0|ring 0 not rebounding
asOn|finalGap|0.001|rings not separated
asOn|maxClusters1|2|ring 1 in two pieces
END
wrongFigures "$G" "$(wrong "$R" asOff maxClusters0 1)" <<< \
    "asOff|maxClusters1|1|no fracture without artificial stress"

echo "== channels (observed order of the unsheared-lattice error >= 1.2)"
G=$V/bin/channelStudy
for f in couette/results/summary.csv poiseuille/results/Re0.5summary.csv \
         poiseuille/results/Re5summary.csv poiseuille/results/Re50summary.csv; do
    expect pass "committed $f (Re 50: not checkable, reported)" "$G" check "$V/$f"
done
C=$V/couette/results/summary.csv
half=$(awk -F, '$1 == 20 { printf "%.6g", $14 / 2 }' "$C")
wrongFigures "$G" "$C" <<END
40|sphUnshearedMax|$half|Couette 40 across only half the 20's error (first order)
80|sphUnshearedMax||Couette 80 across error missing
40|sphUnshearedMax|nan|Couette 40 across nan
END

echo "== periodic hill (h/20: RMS 0.05 U_b, separation 0.15h, reattachment 5%, steady; falling)"
G=$V/periodicHill/Allrun H=$V/periodicHill/results/summary_Re100.csv
expect pass "committed study" "$G" check "$H"
# the summary's rows are keyed by its second column (resolution): swapped for wrong(), back
swap() { n=$((n + 1)); awk -F, -v OFS=, '{ t = $1; $1 = $2; $2 = t } 1' "$1" > "$work/swap$n.csv"
         echo "$work/swap$n.csv"; }
K=$(swap "$H")
while IFS='|' read -r key column value what; do
    expect fail "$what" "$G" check "$(swap "$(wrong "$K" "$key" "$column" "$value")")"
done <<'END'
20|rmsVelocity|0.06|h/20 RMS 0.06
20|separationError|0.16|h/20 separation error 0.16h
20|reattachmentError|-0.06|h/20 reattachment -6%
20|steady|no|h/20 not steady
15|reattachmentError|0.001|h/15 reattachment 0.1% (h/20 not below it)
END
G=$V/periodicHill/checkWalls W=$V/periodicHill/results/channelCheck.csv
expect pass "wall check h/10 and h/20 (committed)" "$G" check "$W"
wrongFigures "$G" "$W" <<'END'
10|forceRelativeError|0.04|wall check force error 4%
10|rmsVelocity|nan|wall check RMS nan
20|forceRelativeError|-0.0317|wall check h/20 force error -3.17%
END

echo "== the example application's drag gate (0.3% of the predicted mean velocity)"
# u(t) = U (1 - e^{-a t}) sampled every ms to T = 2 s; with drag k the exact mean velocity is
# int_0^T e^{-k s} u'(s) ds = U a (1 - e^{-(a + k) T}) / (a + k)
awk 'BEGIN { print "time,step,meanUx"
            for (i = 0; i <= 2000; i++)
                printf "%.6g,%d,%.12g\n", i / 1000, i, 1e-3 * (1 - exp(-3e-3 * i)) }' \
    > "$work/plain.csv"
drag() { awk -v f="$1" 'BEGIN { print "time,step,meanUx"
                                printf "2,2000,%.12g\n", f * 1e-3 * 3 * (1 - exp(-4 * 2)) / 4 }' \
             > "$work/drag$2.csv"; echo "$work/drag$2.csv"; }
G=$top/tests/examples/dragChannel.sh
expect pass "exact drag run" "$G" check "$work/plain.csv" "$(drag 1 a)" 1 0.003
expect fail "drag run 1% fast" "$G" check "$work/plain.csv" "$(drag 1.01 b)" 1 0.003
printf 'time,step,meanUx\n' > "$work/dragEmpty.csv"
expect fail "drag run without rows" "$G" check "$work/plain.csv" "$work/dragEmpty.csv" 1 0.003

echo "== SPHERIC Test 2 (H4(0) = 0.55 m within dx; the H2 RMS difference falls with dx)"
G=$V/damBreak3D/Allrun
for S in "$V"/damBreak3D/results/summary_T*.csv; do
    expect pass "committed study $(basename "$S")" "$G" check "$S"
    keys=($(awk -F, 'NR > 1 { print $1 }' "$S"))
    first=${keys[0]} last=${keys[${#keys[@]} - 1]}
    far=$(awk -v dx="$last" 'BEGIN { print 0.55 + 1.5 * dx }')
    wrongFigures "$G" "$S" <<END
$last|H4at0|$far|dx $last: H4(0) $far m (1.5 dx off 0.55)
$first|H4at0||dx $first: H4(0) empty
$last|H2rms|nan|dx $last: H2 RMS nan
END
    if [ ${#keys[@]} -ge 2 ]; then
        coarser=$(sph_field "$S" "${keys[${#keys[@]} - 2]}" H2rms)
        wrongFigures "$G" "$S" <<< "$last|H2rms|$coarser|dx $last: H2 RMS not below the coarser one's"
    fi
done
expect fail "SPHERIC Test 2 on a header alone" "$G" check "$work/noRuns.csv"
# the interFoam reference's summary (same columns, first column the cell size): H4(0) within it
S=$V/damBreak3D/reference/openfoam/results/summary_T6.csv
expect pass "SPHERIC Test 2 interFoam reference $(basename "$S")" "$G" check "$S"
wrongFigures "$G" "$S" <<< "0.04|H4at0|0.61|interFoam 0.04: H4(0) 0.61 m (1.5 cells off 0.55)"

echo "== 3D sphere collision (intact, rebound, separated, momentum from the monitor and the .vtp, energy balance)"
G=$V/solidSpheres3D/Allrun R=$V/solidSpheres3D/results/summary.csv
expect pass "committed study" "$G" check "$R"
expect fail "3D spheres on a header alone" "$G" check "$work/noRuns.csv"
lost=$(sph_field "$R" R10 energyLoss)
wrongFigures "$G" "$R" <<END
R10|energyBalanceError|0.2|energy balance error 0.2
R10|energyBalanceError|0.08|energy balance error 0.08 at R10 (within 0.10, but not below R5's)
R10|energyBalanceError|$lost|balance without the viscous work (= energyLoss)
R10|momentumError|1e-9|momentum error 1e-9
R5|momentumErrorFromVtp|1e-9|momentum error from the .vtp 1e-9
R10|momentumErrorFromVtp||momentum error from the .vtp empty
R10|finalUx0|5.0|sphere 0 not rebounding
R5|finalUx1|-1|sphere 1 not rebounding
R10|finalGap|0.001|spheres not separated
R10|maxClusters0|2|sphere 0 in two pieces
R5|minLargest1|0.99|sphere 1 lost a particle
END

[ $fail -eq 0 ] && echo "gate checks: all $cases cases as expected" || echo "gate checks: FAILED"
exit $fail
