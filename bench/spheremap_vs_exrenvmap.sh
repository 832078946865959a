#!/usr/bin/env bash
# spheremap vs exrenvmap, side by side in one run, on the same 4096x2048
# lat-long environment (made here: a sky gradient with a sun and noise).
# exrenvmap converts it to a cube of 6 x 1024^2 faces at its default
# quality (-f 1 5: 5x5 samples); spheremap makes the same cube (--layout cube)
# and a sphere map with as many texels (2508^2 ~ 6 x 1024^2).
#   bench/spheremap_vs_exrenvmap.sh [ROUNDS] [SAMPLES]   (defaults 1, 4)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
bin=${TEXKIT_BIN:-$root/build/tools}
out=${BENCH_OUT:-$here/out}
rounds=${1:-1}
samples=${2:-4}
mkdir -p "$out"
source "$here/lib.sh"
src=$out/bench_latlong_4096.exr
if [ ! -f "$src" ]; then
  echo "making $src ..." >&2
  oiiotool --pattern constant:color=60,55,40 64x64 3 \
    --pattern fill:top=0.15,0.3,0.9:bottom=0.8,0.85,0.9 4096x2048 3 --paste +2600+500 \
    --pattern noise:type=gaussian:mean=0:stddev=0.02:seed=2 4096x2048 3 --add -d half -o "$src"
fi
BENCH_TIMES="$out/env_times.txt"
: >"$BENCH_TIMES"
for r in $(seq "$rounds"); do
  measure exrenvmap exrenvmap -c -w 1024 "$src" "$out/exr_cube.exr"
  measure sm_cube "$bin/spheremap" "$src" -o "$out/sm_cube.exr" --layout cube --size 1024 --samples "$samples"
  measure sm_sphere "$bin/spheremap" "$src" -o "$out/sm_sphere.exr" --size 2508 --samples "$samples"
done
ex=$(col exrenvmap 2)
echo "machine: $(cpu_name), $(nproc) cores; $rounds rounds; spheremap --samples $samples"
for l in exrenvmap sm_cube sm_sphere; do
  printf '%-10s %8.2f s %8d MiB\n' "$l" "$(col $l 2)" $(( $(col $l 3) / 1024 ))
done
awk -v a="$(col sm_cube 2)" -v b="$ex" -v c="$(col sm_sphere 2)" 'BEGIN {
  printf "cube, spheremap / exrenvmap: %.3f (goal <= 0.05)\n", a / b
  printf "sphere, spheremap / exrenvmap: %.3f (goal <= 0.05)\n", c / b }'
