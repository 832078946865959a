#!/usr/bin/env bash
# texrender and shadowbake against the programs a user of OpenGL would write
# instead (issue 20's goals), each a whole process, side by side in one run,
# alternating, on the same inputs. The peers link neither texkit nor
# OpenImageIO (ldd is printed to show it):
#   plane: the 1920x1080 trilinear checker plane of texrender_vs_llvmpipe.sh,
#          PNG out. Peer: bench/plain_glplane.c (libpng reads checker.png,
#          llvmpipe makes its MIP levels and draws, libpng writes);
#          texrender reads the mipgen .tx of the same PNG. (texrender
#          filters and writes in linear light and encodes sRGB; the peer
#          filters the stored values, as a plain GL program does.)
#   depth: a 2048^2 directional depth map of a generated terrain OBJ of
#          1,002,528 triangles (obj_parse.sh's). Peer:
#          bench/plain_gldepth.cpp (tinyobjloader's LoadObj, an orthographic
#          light camera fitted to the mesh's box, llvmpipe's depth buffer,
#          OpenEXR's zip writer); shadowbake fits its own camera the same way.
#   bench/plain_peers.sh [ROUNDS]   (default 5)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
bin=${TEXKIT_BIN:-$root/build/tools}
benchbin=${TEXKIT_BENCH_BIN:-$root/build/bench}
out=${BENCH_OUT:-/tmp/texkit-bench}/plain_peers
rounds=${1:-5}
mkdir -p "$out"
source "$here/lib.sh"
cd "$out"
[ -f checker.png ] || oiiotool --pattern checker:width=32:height=32 512x512 3 -d uint8 -o checker.png
"$bin/mipgen" checker.png -o checker.tx --wrap periodic -u
cat >plane.json <<'JSON'
{
  "camera": {"position": [0, 1, 3], "look_at": [0, 0, -5], "fov": 50, "far": 1000},
  "image": {"width": 1920, "height": 1080, "background": [0.5, 0.6, 0.8]},
  "objects": [{"type": "plane", "scale": [400, 1, 400], "repeat": [200, 200],
               "material": {"texture": "checker.tx", "mode": "replace"}}]
}
JSON
[ -f terrain.obj ] || python3 "$here/make_terrain_obj.py" terrain.obj 708
cat >terrain.json <<'JSON'
{"lights": [{"name": "sun", "type": "directional", "direction": [-1, -2, -1.5]}],
 "objects": [{"name": "mesh", "type": "obj", "file": "terrain.obj"}]}
JSON
BENCH_TIMES="$out/times.txt"
: >"$BENCH_TIMES"
for r in $(seq "$rounds"); do
  measure gl_plane "$benchbin/texkit_bench_plain_glplane" checker.png 1920 1080 gl_plane.png
  measure texrender_plane "$bin/texrender" plane.json -o tr_plane.png
  measure gl_depth "$benchbin/texkit_bench_plain_gldepth" terrain.obj -1 -2 -1.5 2048 gl_depth.exr
  measure shadowbake_depth "$bin/shadowbake" terrain.json --light sun -o sb_depth.exr --size 2048 -v
done
echo "machine: $(cpu_name), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg) at the end; $rounds rounds (medians)"
for p in plain_glplane plain_gldepth; do
  echo "$p links: $(ldd "$benchbin/texkit_bench_$p" | grep -cE 'texkit|OpenImageIO') texkit or OpenImageIO libraries"
done
for l in gl_plane texrender_plane gl_depth shadowbake_depth; do
  printf '%-17s %7.3f s %6d MiB\n' "$l" "$(col $l 2)" $(( $(col $l 3) / 1024 ))
done
awk -v a="$(col texrender_plane 2)" -v b="$(col gl_plane 2)" \
  'BEGIN {printf "plane, texrender / plain llvmpipe: %.2f (goal <= 0.5)\n", a / b}'
awk -v a="$(col shadowbake_depth 2)" -v b="$(col gl_depth 2)" \
  'BEGIN {printf "depth, shadowbake / plain llvmpipe: %.2f (goal <= 0.5)\n", a / b}'
echo "phases, last round:"
sed 's/^/  /' gl_depth.err
grep -E "^shadowbake: (read|[0-9]+ triangles|written)" shadowbake_depth.err | sed 's/^/  /'
echo "depths, plain llvmpipe vs shadowbake (frusta fitted alike, not the same):"
for f in gl_depth.exr sb_depth.exr; do
  echo "  $f: $(iinfo --stats "$f" | awk '/Stats Min/ {m=$3} /Stats Max/ {x=$3} /FiniteCount/ {n=$3} END {print n " finite texels, depths " m " to " x}')"
done
