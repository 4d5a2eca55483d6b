# Sourced by the scripts of tests/parallel: the case helpers (validation/bin/caseFunctions), the
# environment of every mpirun here (one thread a process; root allowed) and a fresh WORK folder,
# which becomes the current one.
# Usage: source "$(dirname "$0")/common.sh" WORK
source "$(dirname "${BASH_SOURCE[0]}")/../../validation/bin/caseFunctions"
export OMP_NUM_THREADS=1 OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
rm -rf "$1" && mkdir -p "$1" && cd "$1" || exit 1
