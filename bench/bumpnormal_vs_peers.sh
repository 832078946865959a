#!/usr/bin/env bash
# bumpnormal vs nvcompress -tonormal and vs maketx --bumpslopes, side by side
# in one run, on the same 4096x4096 8-bit grey height map (made here: fBm
# from bumpnormal itself, quantised to 8 bits by oiiotool).
#   normal maps: nvcompress -tonormal -rgb -nomips (uncompressed DDS, no MIP)
#                vs bumpnormal --kind normal to a PNG (issue 10: texkit's
#                parallel PNG encoder, zlib level 6 as OpenImageIO's) and
#                to an uncompressed TIFF
#   slopes:      maketx --bumpslopes (tiled MIP OpenEXR, zip)
#                vs bumpnormal --kind slopes --mip to the same
# Reports median wall times over ROUNDS alternating rounds and the ratios.
#   bench/bumpnormal_vs_peers.sh [ROUNDS]     (default 3)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
bin=${TEXKIT_BIN:-$root/build/tools}
out=${BENCH_OUT:-$here/out}
rounds=${1:-3}
mkdir -p "$out"
source "$here/lib.sh"
src=$out/bench_height_4096.png
if [ ! -f "$src" ]; then
  echo "making $src ..." >&2
  "$bin/bumpnormal" --procedural fbm:freq=8:octaves=8:seed=1 --size 4096x4096 --kind height -o "$out/h.exr" -d float
  oiiotool "$out/h.exr" --mulc 0.5 --addc 0.5 --clamp:min=0:max=1 -d uint8 -o "$src"
fi
for t in nvcompress maketx /usr/bin/time; do command -v $t >/dev/null || { echo "missing $t (make deps)" >&2; exit 1; }; done
BENCH_TIMES="$out/bn_times.txt"
: >"$BENCH_TIMES"
for r in $(seq "$rounds"); do
  measure nvcompress nvcompress -tonormal -rgb -nomips "$src" "$out/nv.dds"
  measure bn_normal "$bin/bumpnormal" "$src" -o "$out/bn_normal.tif" --compression none
  measure bn_normal_png "$bin/bumpnormal" "$src" -o "$out/bn_normal.png"
  measure maketx maketx "$src" --bumpslopes -o "$out/mx_slopes.exr" --compression zip --tile 64 64
  measure bn_slopes "$bin/bumpnormal" "$src" -o "$out/bn_slopes.exr" --kind slopes --mip --compression zip
done
nv=$(col nvcompress 2); bn=$(col bn_normal 2); bp=$(col bn_normal_png 2); mx=$(col maketx 2); bs=$(col bn_slopes 2)
cpu=$(cpu_name)
echo "machine: $cpu, $(nproc) cores; input 4096x4096 uint8 grey PNG; $rounds rounds; medians"
printf '%-22s %8s %10s\n' run "wall s" "peak MiB"
for l in nvcompress bn_normal bn_normal_png maketx bn_slopes; do
  printf '%-22s %8.2f %10d\n' "$l" "$(col $l 2)" $(( $(col $l 3) / 1024 ))
done
awk -v a="$bn" -v b="$nv" -v c="$bs" -v d="$mx" -v p="$bp" 'BEGIN {
  printf "normal map, PNG out, bumpnormal / nvcompress: %.3f (goal <= 0.10)\n", p / b
  printf "normal map, uncompressed TIFF out, bumpnormal / nvcompress: %.3f\n", a / b
  printf "slopes, bumpnormal / maketx --bumpslopes: %.3f (goal <= 0.20)\n", c / d }'
# The floor of the PNG row: encoding the normal map's codes alone, with
# OpenImageIO's writer and with texkit's on 1 and 2 threads.
floor=$root/build/bench/texkit_bench_pngfloor
if [ -x "$floor" ]; then
  echo "PNG encoding floor (bn_normal.png's codes):"
  "$floor" "$out/bn_normal.png" "$out" 3
fi
