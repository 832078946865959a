#!/usr/bin/env bash
# spheremap --prefilter (issue 23), whole processes, medians of ROUNDS:
#   chain:  a 2048x1024 lat-long -> a GGX cube chain of 6 x 256^2, 9 levels
#           (goal <= 1.0 s on 2 cores; anchors: cmft 6.0 s with a GPU, from
#           its README, CubeMapGen 87.7 s);
#   irr:    the same source -> an irradiance cube of 6 x 32^2 and its SH
#           (goal <= 0.2 s);
#   big:    a 4096x2048 lat-long -> a GGX lat-long chain of 2048 rows, 12
#           levels: peak memory against the source's float size (96 MiB for
#           RGB; goal <= 2x).
# (No cmft or cmgen on Debian 12: their figures are the anchors above; the
# truth goals are tests/unit/test_prefilter.cpp's.)
#   bench/spheremap_prefilter.sh [ROUNDS]   (default 5)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
bin=${TEXKIT_BIN:-$root/build/tools}
out=${BENCH_OUT:-/tmp/texkit-bench}/prefilter
rounds=${1:-5}
mkdir -p "$out"
source "$here/lib.sh"
cd "$out"
for s in 2048x1024 4096x2048; do
  [ -f "sky_$s.exr" ] || oiiotool --pattern constant:color=60,55,40 32x32 3 \
    --pattern fill:top=0.15,0.3,0.9:bottom=0.8,0.85,0.9 "$s" 3 --paste +1300+250 \
    --pattern noise:type=gaussian:mean=0:stddev=0.02:seed=2 "$s" 3 --add -d half -o "sky_$s.exr"
done
BENCH_TIMES="$out/times.txt"
: >"$BENCH_TIMES"
for r in $(seq "$rounds"); do
  measure chain "$bin/spheremap" sky_2048x1024.exr --input-layout latlong -o chain.exr --layout cube --size 256 --prefilter ggx
  measure irr "$bin/spheremap" sky_2048x1024.exr --input-layout latlong -o irr.exr --layout cube --size 32 --prefilter lambert --sh sh.json
done
measure big "$bin/spheremap" sky_4096x2048.exr --input-layout latlong -o big.exr --layout latlong --size 2048 --prefilter ggx
echo "machine: $(cpu_name), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg) at the end; $rounds rounds (medians)"
printf '%-6s %7.3f s %6d MiB\n' chain "$(col chain 2)" $(( $(col chain 3) / 1024 ))
printf '%-6s %7.3f s %6d MiB\n' irr "$(col irr 2)" $(( $(col irr 3) / 1024 ))
printf '%-6s %7.3f s %6d MiB (one run; the source as float RGB: 96 MiB)\n' big "$(col big 2)" $(( $(col big 3) / 1024 ))
awk -v m="$(col big 3)" 'BEGIN {printf "big, peak / source float size: %.2f (goal <= 2)\n", m / 1024 / 96}'
