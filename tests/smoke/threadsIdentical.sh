#!/bin/bash
# End to end: a tutorial run for a short time on 1 and on 2 OpenMP threads writes byte-identical
# .vtp files (gather-form loops: every particle sums its neighbours in the same order).
# Usage: threadsIdentical.sh BIN_DIR TUTORIAL_DIR WORK_DIR END
set -u
bin=$1 tutorial=$2 work=$3 end=$4
here=$(dirname "$0")
for t in 1 2; do
    OMP_NUM_THREADS=$t "$here/smokeTutorial.sh" "$bin" "$tutorial" "$work/threads$t" "$end" > /dev/null ||
        { echo "FAIL: run on $t thread(s) failed"; exit 1; }
done
name=$(basename "$tutorial")
n=0
for f in "$work/threads1/$name"/VTK/*.vtp; do
    g="$work/threads2/$name/VTK/$(basename "$f")"
    cmp -s "$f" "$g" || { echo "FAIL: $(basename "$f") differs between 1 and 2 threads"; exit 1; }
    n=$((n + 1))
done
[ $n -ge 2 ] || { echo "FAIL: only $n files compared"; exit 1; }
echo "$name: $n .vtp files byte-identical on 1 and 2 threads"
