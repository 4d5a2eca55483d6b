# check(), sourced by the bad-input tables of tests/fluidSPH and tests/solidSPH (which set bin,
# work, pass and fail): one bad case, edited from a good one, must exit 1 with a message naming
# the file and key.
#
# check NAME CASE APP "OPTIONS" FILE PATTERN EDIT: FILE (fixed text) and PATTERN (grep -E) must
# be in the message.
check()
{
    local name=$1 case=$2 app=$3 options=$4 file=$5 text=$6 edit=$7 dir=$work/$1
    cp -r "$case" "$dir" && ( cd "$dir" && eval "$edit" ) || { echo "FAIL $name: edit"; fail=$((fail + 1)); return; }
    # shellcheck disable=SC2086  # options: word-split on purpose
    ( cd "$dir" && timeout 60 "$bin/$app" $options > stdout.txt 2> stderr.txt )
    local code=$?
    if [ $code -ne 1 ]; then
        echo "FAIL $name: exit code $code, expected 1"; head -5 "$dir/stderr.txt"; fail=$((fail + 1)); return
    fi
    if ! grep -qF -- "$file" "$dir/stderr.txt" || ! grep -qE -- "$text" "$dir/stderr.txt"; then
        echo "FAIL $name: the message lacks '$file' or /$text/:"; cat "$dir/stderr.txt"; fail=$((fail + 1)); return
    fi
    echo "ok   $name: $(grep -m1 -A1 'FATAL' "$dir/stderr.txt" | tail -1 | sed 's/^ *//' | cut -c1-100)"
    pass=$((pass + 1))
}
