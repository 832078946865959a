#!/usr/bin/env bash
# texrender vs Mesa's llvmpipe (OpenGL fixed function through OSMesa:
# tests/reference/glref.cpp, built as build/tests/reference/texkit_glref),
# each as a whole process, side by side in one run, on the same scene files:
#   plane: the 1920x1080 trilinear checkerboard plane receding to the
#          horizon (a 512^2 mipgen texture, replace); both write a float EXR.
#   mesh:  a million-triangle textured, lit UV sphere (an OBJ made by
#          bench/make_sphere_obj.py) at 1920x1080: triangles per second and
#          textured pixels per second, from texrender -v's own count and
#          timing of assets, geometry and shading (not the OBJ parse or the
#          write), and both tools' wall time.
#   bench/texrender_vs_llvmpipe.sh [ROUNDS]   (default 3)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
bin=${TEXKIT_BIN:-$root/build/tools}
glref=${TEXKIT_GLREF:-$root/build/tests/reference/texkit_glref}
out=${BENCH_OUT:-$here/out}/texrender
rounds=${1:-3}
mkdir -p "$out"
source "$here/lib.sh"
cd "$out"
[ -f checker.tx ] || {
  oiiotool --pattern checker:width=32:height=32 512x512 3 -d uint8 -o checker.png
  "$bin/mipgen" checker.png -o checker.tx --wrap periodic
}
[ -f sphere1m.obj ] || python3 "$here/make_sphere_obj.py" sphere1m.obj 1000 500
cat >plane.json <<'JSON'
{
  "camera": {"position": [0, 1, 3], "look_at": [0, 0, -5], "fov": 50, "far": 1000},
  "image": {"width": 1920, "height": 1080, "background": [0.5, 0.6, 0.8]},
  "objects": [{"type": "plane", "scale": [400, 1, 400], "repeat": [200, 200],
               "material": {"texture": "checker.tx", "mode": "replace"}}]
}
JSON
cat >mesh.json <<'JSON'
{
  "camera": {"position": [0, 0, 3], "look_at": [0, 0, 0], "fov": 45},
  "image": {"width": 1920, "height": 1080},
  "lights": [{"type": "directional", "direction": [-1, -1, -1]}],
  "objects": [{"type": "obj", "file": "sphere1m.obj",
               "material": {"texture": "checker.tx", "mode": "modulate", "diffuse": 1}}]
}
JSON
BENCH_TIMES="$out/times.txt"
: >"$BENCH_TIMES"
for r in $(seq "$rounds"); do
  measure llvmpipe_plane "$glref" plane.json gl_plane.exr
  measure texrender_plane "$bin/texrender" plane.json -o tr_plane.exr -d float
  measure llvmpipe_mesh "$glref" mesh.json gl_mesh.exr
  measure texrender_mesh "$bin/texrender" mesh.json -o tr_mesh.exr -d float -v
  grep "triangles" "$out/texrender_mesh.err" >>mesh_stats.txt
done
echo "machine: $(cpu_name), $(nproc) cores; $rounds rounds (medians)"
for l in llvmpipe_plane texrender_plane llvmpipe_mesh texrender_mesh; do
  printf '%-16s %7.2f s %6d MiB\n' "$l" "$(col $l 2)" $(( $(col $l 3) / 1024 ))
done
awk -v a="$(col texrender_plane 2)" -v b="$(col llvmpipe_plane 2)" \
  'BEGIN {printf "plane, texrender / llvmpipe: %.2f (goal <= 1)\n", a / b}'
# "texrender: N triangles, F fragments shaded (T textured) in S s (...)"
secs=$(tail -n "$rounds" mesh_stats.txt | sed 's/.* in \([0-9.]*\) s .*/\1/' | median)
set -- $(tail -n 1 mesh_stats.txt | sed 's/texrender: \([0-9]*\) triangles, [0-9]* fragments shaded (\([0-9]*\) textured).*/\1 \2/')
awk -v tri="$1" -v tex="$2" -v s="$secs" 'BEGIN {
  printf "mesh: %d triangles, %d textured pixels in %.3f s: %.2f M triangles/s, %.2f M textured pixels/s\n",
         tri, tex, s, tri / s / 1e6, tex / s / 1e6 }'
# (texrender writes coverage as alpha; the GL image has none: colour only.)
psnr=$(oiiotool gl_plane.exr tr_plane.exr --ch R,G,B --diff 2>&1 | awk '/Peak SNR/ {print $4}' || true)
echo "plane, texrender vs llvmpipe: PSNR ${psnr:-?} dB"
