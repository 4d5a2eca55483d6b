#!/bin/bash
# Fuzz the dictionary parser for a fixed budget, seeded with every dictionary of the tutorials.
# Exit non-zero on a finding (crash, sanitizer report, timeout, memory blow-up, non-FatalError
# exception); the reproducer is left in WORK_DIR/findings/. Prints executions and exec/s.
# Usage: runFuzz.sh FUZZER TUTORIALS_DIR WORK_DIR SECONDS
set -u
fuzzer=$(realpath "$1") tutorials=$2 work=$3 seconds=$4
[ -x "$fuzzer" ] || { echo "FAIL: no fuzzer at $fuzzer (bin/setup builds it into build-fuzz/; needs clang)"; exit 1; }
rm -rf "$work" && mkdir -p "$work/seeds" "$work/corpus" "$work/findings" || exit 1
n=0
for f in "$tutorials"/*/system/* "$tutorials"/*/constant/*; do
    [ -f "$f" ] || continue
    cp "$f" "$work/seeds/$(echo "${f#$tutorials/}" | tr / _)"
    n=$((n + 1))
done
[ $n -ge 10 ] || { echo "FAIL: only $n seed dictionaries found"; exit 1; }
cat > "$work/tokens.dict" <<'TOKENS'
"FoamFile"
"{"
"}"
"("
")"
";"
"$"
"${"
"#include"
"#includeIfPresent"
"/*"
"*/"
"//"
"\""
"yes"
"1e-300"
"-1e308"
"nan"
"inf"
"$:"
"../"
TOKENS
cd "$work" || exit 1
"$fuzzer" -max_total_time="$seconds" -max_len=4096 -timeout=10 -rss_limit_mb=1536 \
    -print_final_stats=1 -dict=tokens.dict -artifact_prefix=findings/ corpus seeds > fuzz.log 2>&1
code=$?
runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' fuzz.log | awk '{ print $NF }')
rate=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' fuzz.log | awk '{ print $NF }')
if [ $code -ne 0 ] || [ -n "$(ls -A findings)" ]; then
    grep -E "ERROR|SUMMARY|terminate|Test unit written" fuzz.log | head -20
    echo "FAIL: the fuzzer found a problem (exit $code); reproducer(s) in $work/findings"
    exit 1
fi
echo "fuzzDictionary: $seconds s, $runs executions ($rate exec/s), $n seed dictionaries, corpus $(ls corpus | wc -l) inputs: no finding"
