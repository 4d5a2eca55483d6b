#!/bin/bash
# A refactor keeps behaviour: run every tutorial for a short physical time with two builds and
# compare their output byte for byte (every .vtp, the .pvd and every CSV under postProcessing/).
# Usage: compareBuilds.sh BIN_BEFORE BIN_AFTER WORK_DIR [scene:end ...]
# Without scenes: every scene of tutorials/scenes to its compareEnd (about ten times its
# smoke-test time). Exit 1 on any difference, naming the files; prints a line per scene.
set -u
before=$(cd "$1" && pwd) after=$(cd "$2" && pwd) work=$3
shift 3
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../../validation/bin/caseFunctions"
cases=("$@")
[ ${#cases[@]} -gt 0 ] || mapfile -t cases < <(sph_scenes name compareEnd | tr ' ' :)
[ ${#cases[@]} -gt 0 ] || exit 2
status=0
for entry in "${cases[@]}"; do
    name=${entry%%:*} end=${entry#*:}
    tutorial=$(sph_scene "$name" tutorial) && app=$(sph_scene "$name" application) || exit 2
    for side in before after; do
        bin=$before; [ $side = after ] && bin=$after
        dir="$work/$side/$name"
        rm -rf "$dir" && mkdir -p "$(dirname "$dir")" && cp -r "$tutorial" "$dir" || exit 2
        (cd "$dir" && rm -rf VTK postProcessing ./*.pvd log.* checkpoints &&
         sph_set system/controlDict endTime "$end" &&
         sph_set system/controlDict writeInterval "$(awk -v e="$end" 'BEGIN { print e / 4 }')" &&
         OMP_NUM_THREADS=${OMP_NUM_THREADS:-1} "$bin/$app" > log 2>&1) ||
            { echo "$name: the $side run failed (log: $dir/log)"; status=1; continue 2; }
    done
    n=0 bad=""
    for f in $(cd "$work/before/$name" && find VTK postProcessing -type f | sort) "$name.pvd"; do
        [ -f "$work/before/$name/$f" ] || continue
        n=$((n + 1))
        cmp -s "$work/before/$name/$f" "$work/after/$name/$f" || bad="$bad $f"
    done
    extra=$(cd "$work/after/$name" && find VTK postProcessing -type f | sort |
            while read -r f; do [ -f "$work/before/$name/$f" ] || echo "$f"; done)
    if [ -n "$bad" ]; then
        echo "$name (t = $end): DIFFERS in$bad"; status=1
    else
        echo "$name (t = $end): $n files byte-identical${extra:+ (new in after: $extra)}"
    fi
done
exit $status
