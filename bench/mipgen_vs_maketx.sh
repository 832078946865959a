#!/usr/bin/env bash
# mipgen vs maketx, side by side in one run, on the same 8192x4096 RGBA 8-bit
# PNG: same filter (box), same output format (TIFF .tx), same tile size
# (64x64), same compression (zip). Reports the median wall time and peak
# memory of each over ROUNDS alternating rounds, their ratios, and the floor:
# the time to decode the input and encode a tiled zip TIFF of all its levels
# (bench/floor.cpp, built as build/bench/texkit_bench_floor).
#
#   bench/mipgen_vs_maketx.sh [ROUNDS]      (default 3)
# Environment: TEXKIT_BIN (default build/tools), BENCH_OUT (default bench/out)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
bin=${TEXKIT_BIN:-$root/build/tools}
floor_bin=${TEXKIT_FLOOR:-$root/build/bench/texkit_bench_floor}
out=${BENCH_OUT:-$here/out}
rounds=${1:-3}
mkdir -p "$out"
source "$here/lib.sh"
src=$out/bench_8192x4096_rgba8.png
if [ ! -f "$src" ]; then
  echo "making $src ..." >&2
  # A colour gradient with alpha, plus gaussian noise so that it compresses
  # like a photograph rather than like a flat gradient.
  oiiotool --pattern fill:topleft=1,0,0,1:topright=0,1,0,1:bottomleft=0,0,1,0.5:bottomright=1,1,1,1 8192x4096 4 \
    --pattern noise:type=gaussian:mean=0:stddev=0.05:seed=1 8192x4096 4 --add -d uint8 -o "$src"
fi
for t in maketx oiiotool /usr/bin/time; do command -v $t >/dev/null || { echo "missing $t (make deps)" >&2; exit 1; }; done

BENCH_TIMES="$out/times.txt"
: >"$BENCH_TIMES"
for r in $(seq "$rounds"); do
  measure mipgen "$bin/mipgen" "$src" -o "$out/mipgen.tx" --filter box --tile 64 64 --compression zip
  measure maketx maketx "$src" -o "$out/maketx.tx" --filter box --tile 64 64 --compression zip
  measure floor "$floor_bin" "$src" "$out/floor.tx"
  measure parfloor "$floor_bin" "$src" "$out/parfloor.tx" texkit
done
mt=$(col mipgen 2); mm=$(col mipgen 3); xt=$(col maketx 2); xm=$(col maketx 3); ft=$(col floor 2)
pt=$(col parfloor 2); pm=$(col parfloor 3)
"$bin/mipgen" "$src" -o "$out/mipgen.tx" --filter box -v 2>&1 | grep " in " | sed 's/^/  /' >"$out/phases.txt" || true
cpu=$(cpu_name)
echo "machine: $cpu, $(nproc) cores, $(free -g | awk '/Mem:/ {print $2}') GiB"
echo "input: 8192x4096 RGBA uint8 PNG ($(du -h "$src" | cut -f1)); $rounds rounds; medians"
printf '%-8s %8s %10s\n' tool "wall s" "peak MiB"
printf '%-8s %8.2f %10d\n' mipgen "$mt" $((mm / 1024)) maketx "$xt" $((xm / 1024))
printf '%-8s %8.2f %10s\n' floor "$ft" "(decode + encode all levels through OpenImageIO, no filtering: bench/floor.cpp)"
printf '%-8s %8.2f %10d %s\n' parfloor "$pt" $((pm / 1024)) "(decode, then the parallel TIFF writer: bench/floor.cpp ... texkit)"
awk -v a="$mt" -v b="$xt" -v c="$mm" -v d="$xm" -v f="$ft" -v p="$pt" 'BEGIN {
  printf "time ratio mipgen/maketx: %.2f (goal <= 0.20)\n", a / b
  printf "peak memory ratio mipgen/maketx: %.2f (goal <= 0.50)\n", c / d
  printf "mipgen / floor: %.2f\n", a / f
  printf "mipgen / parallel floor: %.2f\n", a / p }'
echo "mipgen phases (one run):"; cat "$out/phases.txt"
