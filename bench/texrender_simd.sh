#!/usr/bin/env bash
# texrender's fragment batches on the compiler's vector extension against
# simd.h's scalar path (a second build with -DTEXKIT_SIMD=OFF, made here in
# build-scalar/ when it is missing), alternating, on texrender_vs_llvmpipe's
# scenes (run that script once first). Reports the median of texrender -v's
# own "assets, geometry and shading" seconds (not start-up, not the write)
# and checks that both builds' images are the same bytes.
#   bench/texrender_simd.sh [ROUNDS]   (default 7)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
simd=${TEXKIT_BIN:-$root/build/tools}/texrender
scalar_build=${TEXKIT_SCALAR_BUILD:-$root/build-scalar}
out=${BENCH_OUT:-$here/out}/texrender
rounds=${1:-7}
source "$here/lib.sh"
[ -f "$out/plane.json" ] && [ -f "$out/mesh.json" ] ||
  { echo "texrender_simd.sh: run bench/texrender_vs_llvmpipe.sh 1 first (it makes the scenes)" >&2; exit 2; }
if [ ! -x "$scalar_build/tools/texrender" ]; then
  cmake -S "$root" -B "$scalar_build" -DTEXKIT_SIMD=OFF -DTEXKIT_BUILD_TESTS=OFF >/dev/null
  cmake --build "$scalar_build" -j"$(nproc)" --target texrender >/dev/null
fi
scalar=$scalar_build/tools/texrender
cd "$out"
: >simd_times.txt
# "texrender: N triangles, F fragments shaded (T textured) in S s (...)"
seconds() { "$1" "$2" -o "$3" -d float -v 2>&1 | awk '/fragments shaded/ {print $(NF-8)}'; }
for r in $(seq "$rounds"); do
  for scene in plane mesh; do
    echo "simd_$scene $(seconds "$simd" $scene.json simd_$scene.exr)" >>simd_times.txt
    echo "scalar_$scene $(seconds "$scalar" $scene.json scalar_$scene.exr)" >>simd_times.txt
  done
done
for scene in plane mesh; do
  cmp -s simd_$scene.exr scalar_$scene.exr || { echo "$scene: the two builds' images differ" >&2; exit 1; }
done
med() { awk -v l="$1" '$1==l {print $2}' simd_times.txt | median; }
echo "machine: $(cpu_name), $(nproc) cores; $rounds rounds (medians); images: same bytes"
for scene in plane mesh; do
  awk -v s="$scene" -v a="$(med simd_$scene)" -v b="$(med scalar_$scene)" \
    'BEGIN {printf "%-5s vector %.3f s, scalar %.3f s: %.2f\n", s, a, b, a / b}'
done
