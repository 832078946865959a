#!/usr/bin/env bash
# OBJ reading (issue 20): texkit's parallel parser against tinyobjloader,
# the old tools against the new, side by side in one run, alternating
# rounds. Each run is shadowbake making a 2048^2 directional depth map of
# one OBJ; the figure is shadowbake -v's "read" phase (the scene and its OBJ
# files: parse, checks, triangles), with the whole run's wall time and peak
# memory beside it. The two maps are compared byte for byte every round.
#   terrain: a 708 x 708 height field, 1,002,528 triangles, v and f lines
#            only (37 MB), made here;
#   sphere:  bench/make_sphere_obj.py 1000 500, 1,000,000 triangles, v, vt,
#            vn and f a/b/c (105 MB): the mesh of shadowbake_vs_llvmpipe.sh.
#   TEXKIT_OLD_BIN=DIR bench/obj_parse.sh [ROUNDS]   (default 5)
# TEXKIT_OLD_BIN: the tools of the commit before, for example
#   git worktree add /tmp/texkit-old 7da9ee2 && cd /tmp/texkit-old &&
#   cmake -S . -B build -DCMAKE_BUILD_TYPE=Release &&
#   cmake --build build --target shadowbake     (then DIR=/tmp/texkit-old/build/tools)
# The inputs go to $BENCH_OUT/obj_parse (default /tmp/texkit-bench).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
new=${TEXKIT_BIN:-$root/build/tools}
old=${TEXKIT_OLD_BIN:?"TEXKIT_OLD_BIN: the folder of the old tools (see the top of $0)"}
out=${BENCH_OUT:-/tmp/texkit-bench}/obj_parse
rounds=${1:-5}
mkdir -p "$out"
source "$here/lib.sh"
cd "$out"
[ -f terrain.obj ] || python3 "$here/make_terrain_obj.py" terrain.obj 708
[ -f sphere.obj ] || python3 "$here/make_sphere_obj.py" sphere.obj 1000 500
for m in terrain sphere; do
  cat >$m.json <<JSON
{"lights": [{"name": "sun", "type": "directional", "direction": [-1, -2, -1.5]}],
 "objects": [{"name": "mesh", "type": "obj", "file": "$m.obj"}]}
JSON
done
BENCH_TIMES="$out/times.txt"
reads="$out/reads.txt"
: >"$BENCH_TIMES"
: >"$reads"
for r in $(seq "$rounds"); do
  for m in terrain sphere; do
    for side in old new; do
      bin=$old; [ $side = new ] && bin=$new
      measure "${side}_$m" "$bin/shadowbake" $m.json --light sun -o "${side}_$m.exr" --size 2048 -v
      sed -n 's/^shadowbake: read \([0-9.]*\) s .*/\1/p' "$out/${side}_$m.err" | awk -v l="${side}_$m" '{print l, $1}' >>"$reads"
    done
    cmp -s "old_$m.exr" "new_$m.exr" || { echo "$m: the old and the new depth maps differ" >&2; exit 1; }
  done
done
read_median() { awk -v l="$1" '$1==l {print $2}' "$reads" | median; }
echo "machine: $(cpu_name), $(nproc) cores; $rounds rounds (medians); the depth maps the same bytes"
printf '%-8s %-4s %8s %8s %8s\n' mesh tool "read s" "wall s" "MiB"
for m in terrain sphere; do
  for side in old new; do
    printf '%-8s %-4s %8.3f %8.2f %8d\n' $m $side "$(read_median ${side}_$m)" "$(col ${side}_$m 2)" \
      $(( $(col ${side}_$m 3) / 1024 ))
  done
  awk -v a="$(read_median new_$m)" -v b="$(read_median old_$m)" -v m=$m \
    'BEGIN {printf "%s: read, new / old: %.2f (goal: new <= 0.3 s)\n", m, a / b}'
done
