#!/bin/bash
# The square-duct validation's gates can fail (validation/squareDuct/Allrun check): the committed
# summary passes; copies with one figure made wrong each fail: the error at 40 across above the
# issue's 1%, at 10 across above its gate, an error that does not fall with resolution, an
# empty figure. No solver runs.
# Usage: squareDuctGates.sh SOURCE_DIR WORK_DIR
set -u
top=$(realpath "$1") work=$(realpath -m "$2")
rm -rf "$work" && mkdir -p "$work" || exit 2
allrun=$top/validation/squareDuct/Allrun summary=$top/validation/squareDuct/results/summary.csv
fail=0
# expect pass|fail WHAT FILE
expect()
{
    "$allrun" check "$3" > "$work/last.log" 2>&1
    local rc=$?
    if { [ "$1" = pass ] && [ $rc -eq 0 ]; } || { [ "$1" = fail ] && [ $rc -eq 1 ]; }; then
        echo "ok   $1: $2"
    else
        echo "FAIL: expected $1, got exit $rc: $2"; sed 's/^/     /' "$work/last.log"; fail=1
    fi
}
# wrong N VALUE: the summary with the steadyMax of the row N set to VALUE
k=0
wrong()
{
    k=$((k + 1))
    awk -F, -v OFS=, -v n="$1" -v v="$2" 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i }
        NR > 1 && $1 == n { $c["steadyMax"] = v } { print }' "$summary" > "$work/wrong$k.csv"
    echo "$work/wrong$k.csv"
}
expect pass "the committed figures" "$summary"
expect fail "1.2% at 40 across" "$(wrong 40 0.012)"
expect fail "3.5% at 10 across" "$(wrong 10 0.035)"
expect fail "20 across no better than 10" "$(wrong 20 0.029)"
expect fail "an empty figure at 40" "$(wrong 40 '')"
[ $fail -eq 0 ] && echo "squareDuct gates: every wrong figure fails"
exit $fail
