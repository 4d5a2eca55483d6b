#!/bin/bash
# The ASan + UBSan build's tests (label 'sanitize': all unit tests, a dam-break smoke run, a
# Couette restart, the blow-up runs). bin/setup configures and builds build-asan/.
# Usage: runSanitized.sh BUILD_ASAN_DIR
set -u
dir=$1
[ -f "$dir/CTestTestfile.cmake" ] || { echo "FAIL: no sanitizer build in $dir (bin/setup makes it; SPH_SANITIZERS=0 skips it)"; exit 1; }
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-2}
cd "$dir" && ctest -L sanitize --output-on-failure
