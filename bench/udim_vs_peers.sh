#!/usr/bin/env bash
# A UDIM set of 10 tiles of 2048^2 (RGB 8-bit PNG, 1001-1005 and
# 1011-1015) into one .tx a tile (issue 25), whole processes side by side in
# one run, medians of ROUNDS:
#   set      mipgen 'tile.<UDIM>.png' -o 'out.<UDIM>.tx'   (filtered across the edges)
#   oneby1   mipgen on each tile, one after the other      (each tile alone)
#   maketx   maketx on each tile, one after the other      (maketx has no sets)
# each with the box filter (maketx's default) and with mitchell (mipgen's).
# Goals: set <= 1.2x oneby1, <= 0.2x maketx.
#   bench/udim_vs_peers.sh [ROUNDS]   (default 3)
# Environment: TEXKIT_BIN (default build/tools), BENCH_OUT (default /tmp/texkit-bench)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
bin=${TEXKIT_BIN:-$root/build/tools}
out=${BENCH_OUT:-/tmp/texkit-bench}/udim
rounds=${1:-3}
mkdir -p "$out"
source "$here/lib.sh"
cd "$out"
tiles="1001 1002 1003 1004 1005 1011 1012 1013 1014 1015"
seed=1
for t in $tiles; do
  seed=$((seed + 1))
  [ -f "tile.$t.png" ] || oiiotool --pattern fill:topleft=0.8,0.3,0.1:topright=0.2,0.7,0.3:bottomleft=0.1,0.2,0.8:bottomright=0.9,0.9,0.8 \
    2048x2048 3 --pattern noise:type=gaussian:mean=0:stddev=0.06:seed=$seed 2048x2048 3 --add -d uint8 -o "tile.$t.png"
done
one_by_one() {  # one_by_one TOOL FILTER
  for t in $tiles; do
    "$1" "tile.$t.png" -o "$1_one.$t.tx" --filter "$2"
  done
}
export -f one_by_one
export tiles
BENCH_TIMES="$out/times.txt"
: >"$BENCH_TIMES"
for r in $(seq "$rounds"); do
  for f in box mitchell; do
    measure "set_$f" "$bin/mipgen" 'tile.<UDIM>.png' -o "set_$f.<UDIM>.tx" --filter "$f"
    measure "oneby1_$f" env PATH="$bin:$PATH" bash -c "one_by_one mipgen $f"
    measure "maketx_$f" bash -c "one_by_one maketx $f"
  done
done
echo "machine: $(cpu_name), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg) at the end; $rounds rounds (medians)"
for f in box mitchell; do
  s=$(col "set_$f" 2) o=$(col "oneby1_$f" 2) m=$(col "maketx_$f" 2)
  printf '%-8s set %6.2f s %6d MiB | one by one %6.2f s %5d MiB | maketx %6.2f s %5d MiB | set/oneby1 %.2f (<= 1.2) set/maketx %.3f (<= 0.2)\n' \
    "$f" "$s" $(( $(col "set_$f" 3) / 1024 )) "$o" $(( $(col "oneby1_$f" 3) / 1024 )) "$m" $(( $(col "maketx_$f" 3) / 1024 )) \
    "$(awk -v a="$s" -v b="$o" 'BEGIN {print a / b}')" "$(awk -v a="$s" -v b="$m" 'BEGIN {print a / b}')"
done
