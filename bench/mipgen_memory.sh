#!/usr/bin/env bash
# mipgen's peak memory against the image's size: square RGBA 8-bit PNGs of
# 4096, 8192, 16384 and 32768 texels a side (bench/makebig.cpp) made into a
# tiled zip .tx with the box filter, as bench/mipgen_vs_maketx.sh does (or,
# with EXT=exr, a tiled zip OpenEXR with MIP levels; both tools write half).
# maketx runs beside it up to MAKETX_MAX (default 16384): at 32768 it would
# need more memory than most machines have (its peak grows as 11 bytes a
# texel). One round each; the memory does not depend on the machine's load.
#
#   bench/mipgen_memory.sh [SIZES...]      (default 4096 8192 16384 32768)
# Environment: TEXKIT_BIN (default build/tools), BENCH_OUT (default bench/out),
# EXT (the output's extension: tx, the default, or exr)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
bin=${TEXKIT_BIN:-$root/build/tools}
makebig=${TEXKIT_MAKEBIG:-$root/build/bench/texkit_bench_makebig}
out=${BENCH_OUT:-$here/out}
maketx_max=${MAKETX_MAX:-16384}
ext=${EXT:-tx}
mkdir -p "$out"
source "$here/lib.sh"
sizes=("$@")
[ ${#sizes[@]} -gt 0 ] || sizes=(4096 8192 16384 32768)
BENCH_TIMES="$out/memory_times.txt"
: >"$BENCH_TIMES"
echo "machine: $(cpu_name), $(nproc) cores, $(free -g | awk '/Mem:/ {print $2}') GiB; output .$ext"
printf '%-6s %9s %10s %11s %10s %11s\n' size "PNG MiB" "mipgen s" "mipgen MiB" "maketx s" "maketx MiB"
for n in "${sizes[@]}"; do
  src=$out/big_$n.png
  [ -f "$src" ] || "$makebig" "$n" "$src"
  measure "mipgen_$n" "$bin/mipgen" "$src" -o "$out/big_$n.$ext" --filter box --tile 64 64 --compression zip
  xt=- xm=-
  if [ "$n" -le "$maketx_max" ]; then
    measure "maketx_$n" maketx "$src" -o "$out/big_maketx_$n.$ext" --filter box --tile 64 64 --compression zip
    xt=$(col "maketx_$n" 2); xm=$(( $(col "maketx_$n" 3) / 1024 ))
  fi
  rm -f "$out/big_$n.$ext" "$out/big_maketx_$n.$ext"
  printf '%-6s %9d %10.2f %11d %10s %11s\n' "$n" $(( $(stat -c %s "$src") >> 20 )) \
    "$(col "mipgen_$n" 2)" $(( $(col "mipgen_$n" 3) / 1024 )) "$xt" "$xm"
done
