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
        echo "FAIL: expected $want (exit $([ "$want" = pass ] && echo 0 || echo 1)), got exit $rc: $what"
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
        $1 == key { $c[name] = value } { print }' "$1" > "$out" || { echo "no column $3 in $1" >&2; exit 2; }
    echo "$out"
}
# rows IN N: the header and the first N rows of IN
rows() { n=$((n + 1)); head -$(($2 + 1)) "$1" > "$work/rows$n.csv"; echo "$work/rows$n.csv"; }

echo "== a summary without runs"
head -1 "$V/damBreak/results/summary.csv" > "$work/noRuns.csv"
for g in damBreak/Allrun oscillatingPlate/Allrun ringCollision/Allrun periodicHill/Allrun periodicHill/checkWalls; do
    expect fail "$g on a header alone" "$V/$g" check "$work/noRuns.csv"
done

echo "== dam break (a/50 within 5% of interFoam; the difference falls with resolution)"
D=$V/damBreak/results/summary.csv
expect pass "committed study" "$V/damBreak/Allrun" check "$D"
expect fail "a/50 5.2%" "$V/damBreak/Allrun" check "$(wrong "$D" 50 maxRelDiffInterFoam 5.2)"
expect fail "a/50 empty" "$V/damBreak/Allrun" check "$(wrong "$D" 50 maxRelDiffInterFoam "")"
expect fail "a/50 -nan" "$V/damBreak/Allrun" check "$(wrong "$D" 50 maxRelDiffInterFoam -nan)"
expect fail "a/100 4.5% (not below a/50)" "$V/damBreak/Allrun" check "$(wrong "$D" 100 maxRelDiffInterFoam 4.5)"
expect pass "CI pair a/25, a/50" "$V/damBreak/Allrun" check "$(rows "$D" 2)"
expect fail "CI pair, a/25 4.0% (a/50 not below it)" "$V/damBreak/Allrun" check "$(wrong "$(rows "$D" 2)" 25 maxRelDiffInterFoam 4.0)"

echo "== oscillating plate (H/dx 20 within 5% of theory; committed period +-1%; error falls)"
P=$V/oscillatingPlate/results/summary.csv
expect pass "committed study" "$V/oscillatingPlate/Allrun" check "$P"
expect fail "H/dx 20 +5.2%" "$V/oscillatingPlate/Allrun" check "$(wrong "$P" 20 relativeError 0.052)"
expect fail "H/dx 20 -6%" "$V/oscillatingPlate/Allrun" check "$(wrong "$P" 20 relativeError -0.06)"
expect fail "H/dx 20 nan" "$V/oscillatingPlate/Allrun" check "$(wrong "$P" 20 relativeError nan)"
expect fail "H/dx 10 +4% (H/dx 20 not below it)" "$V/oscillatingPlate/Allrun" check "$(wrong "$P" 10 relativeError 0.04)"
expect pass "CI run H/dx 5 against the committed period" "$V/oscillatingPlate/Allrun" check "$(rows "$P" 1)" "$P"
T5=$(awk -F, '$1 == 5 { printf "%.8g", $7 * 1.015 }' "$P")
expect fail "CI run H/dx 5, period 1.5% off the committed" "$V/oscillatingPlate/Allrun" check "$(wrong "$(rows "$P" 1)" 5 periodSPH "$T5")" "$P"

echo "== ring collision (intact, rebound, separated, momentum, energy balance; fracture without artificial stress)"
R=$V/ringCollision/results/summary.csv
expect pass "committed study" "$V/ringCollision/Allrun" check "$R"
expect fail "energy balance error 0.2" "$V/ringCollision/Allrun" check "$(wrong "$R" asOn energyBalanceError 0.2)"
expect fail "energy balance error empty" "$V/ringCollision/Allrun" check "$(wrong "$R" asOn energyBalanceError "")"
expect fail "energy balance error -nan" "$V/ringCollision/Allrun" check "$(wrong "$R" asOn energyBalanceError -nan)"
expect fail "balance without the viscous work (= energyLoss)" "$V/ringCollision/Allrun" check \
    "$(wrong "$R" asOn energyBalanceError "$(awk -F, '$1 == "asOn" { print $NF }' "$R")")"
expect fail "momentum error 1e-9" "$V/ringCollision/Allrun" check "$(wrong "$R" asOn momentumError 1e-9)"
expect fail "momentum error -nan" "$V/ringCollision/Allrun" check "$(wrong "$R" asOn momentumError -nan)"
expect fail "ring 0 not rebounding" "$V/ringCollision/Allrun" check "$(wrong "$R" asOn finalUx0 5.0)"
expect fail "rings not separated" "$V/ringCollision/Allrun" check "$(wrong "$R" asOn finalGap 0.001)"
expect fail "ring 1 in two pieces" "$V/ringCollision/Allrun" check "$(wrong "$R" asOn maxClusters1 2)"
expect fail "no fracture without artificial stress" "$V/ringCollision/Allrun" check \
    "$(wrong "$(wrong "$R" asOff maxClusters0 1)" asOff maxClusters1 1)"

echo "== channels (observed order of the unsheared-lattice error >= 1.2)"
for f in couette/results/summary.csv poiseuille/results/Re0.5summary.csv poiseuille/results/Re5summary.csv; do
    expect pass "committed $f" "$V/bin/channelStudy" check "$V/$f"
done
expect pass "committed Re 50 (not checkable: reported)" "$V/bin/channelStudy" check "$V/poiseuille/results/Re50summary.csv"
C=$V/couette/results/summary.csv
half=$(awk -F, '$1 == 20 { printf "%.6g", $14 / 2 }' "$C")
expect fail "Couette 40 across only half the 20's error (first order)" "$V/bin/channelStudy" check "$(wrong "$C" 40 sphUnshearedMax "$half")"
expect fail "Couette 80 across error missing" "$V/bin/channelStudy" check "$(wrong "$C" 80 sphUnshearedMax "")"
expect fail "Couette 40 across nan" "$V/bin/channelStudy" check "$(wrong "$C" 40 sphUnshearedMax nan)"

echo "== periodic hill (h/20: RMS 0.05 U_b, separation 0.15h, reattachment 5%, steady; errors fall)"
H=$V/periodicHill/results/summary_Re100.csv
# the summary's first column is Re: the rows are keyed by resolution in a copy
hill() { n=$((n + 1)); awk -F, -v OFS=, '{ t = $1; $1 = $2; $2 = t } 1' "$1" > "$work/hill$n.csv"; echo "$work/hill$n.csv"; }
unhill() { n=$((n + 1)); awk -F, -v OFS=, '{ t = $1; $1 = $2; $2 = t } 1' "$1" > "$work/unhill$n.csv"; echo "$work/unhill$n.csv"; }
K=$(hill "$H")
expect pass "committed study" "$V/periodicHill/Allrun" check "$H"
expect fail "h/20 RMS 0.06" "$V/periodicHill/Allrun" check "$(unhill "$(wrong "$K" 20 rmsVelocity 0.06)")"
expect fail "h/20 separation error 0.16h" "$V/periodicHill/Allrun" check "$(unhill "$(wrong "$K" 20 separationError 0.16)")"
expect fail "h/20 reattachment -6%" "$V/periodicHill/Allrun" check "$(unhill "$(wrong "$K" 20 reattachmentError -0.06)")"
expect fail "h/20 not steady" "$V/periodicHill/Allrun" check "$(unhill "$(wrong "$K" 20 steady no)")"
expect fail "h/15 reattachment 0.1% (h/20 not below it)" "$V/periodicHill/Allrun" check "$(unhill "$(wrong "$K" 15 reattachmentError 0.001)")"
W=$(rows "$V/periodicHill/results/channelCheck.csv" 1)
expect pass "wall check h/10 (committed)" "$V/periodicHill/checkWalls" check "$W"
expect fail "wall check force error 4%" "$V/periodicHill/checkWalls" check "$(wrong "$W" 10 forceRelativeError 0.04)"
expect fail "wall check RMS nan" "$V/periodicHill/checkWalls" check "$(wrong "$W" 10 rmsVelocity nan)"

echo "== the example application's drag gate (0.3% of the predicted mean velocity)"
# u(t) = U (1 - e^{-a t}) sampled every ms to T = 2 s; with drag k the exact mean velocity is
# int_0^T e^{-k s} u'(s) ds = U a (1 - e^{-(a + k) T}) / (a + k)
awk 'BEGIN { print "time,step,meanUx"; for (i = 0; i <= 2000; i++) { t = i / 1000; printf "%.6g,%d,%.12g\n", t, i, 1e-3 * (1 - exp(-3 * t)) } }' > "$work/plain.csv"
drag() { awk -v f="$1" 'BEGIN { print "time,step,meanUx"; printf "2,2000,%.12g\n", f * 1e-3 * 3 * (1 - exp(-4 * 2)) / 4 }' > "$work/drag$2.csv"; echo "$work/drag$2.csv"; }
expect pass "exact drag run" "$top/tests/examples/dragChannel.sh" check "$work/plain.csv" "$(drag 1 a)" 1 0.003
expect fail "drag run 1% fast" "$top/tests/examples/dragChannel.sh" check "$work/plain.csv" "$(drag 1.01 b)" 1 0.003
printf 'time,step,meanUx\n' > "$work/dragEmpty.csv"
expect fail "drag run without rows" "$top/tests/examples/dragChannel.sh" check "$work/plain.csv" "$work/dragEmpty.csv" 1 0.003

echo "$((cases - fail)) passed, $fail failed" > /dev/null
[ $fail -eq 0 ] && echo "gate checks: all $cases cases as expected" || echo "gate checks: FAILED"
exit $fail
