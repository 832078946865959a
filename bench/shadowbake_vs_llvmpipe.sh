#!/usr/bin/env bash
# shadowbake vs Mesa's llvmpipe, each as a whole process, side by side in one
# run, on the same scene file:
#   depth:   a 2048^2 depth shadow map of a million-triangle UV sphere (an OBJ
#            made by bench/make_sphere_obj.py) over a floor, from a spot
#            light: shadowbake vs bench/gldepth.cpp (built as
#            build/bench/texkit_bench_gldepth: OSMesa, a depth buffer, colour
#            writes off, glDrawElements, glReadPixels of the depth as float,
#            eye depth written through OpenImageIO). Both read the scene and
#            the OBJ with texkit's reader and fit the light's camera with
#            light_cameras, so the frustum is the same. Wall time and peak
#            memory, each side's phases (shadowbake -v, gldepth's own line),
#            and how far the two maps' depths are apart (oiiotool --diff).
#   texture: shadowbake --bake-object (no GL peer): the sphere's own shadow
#            texture at 512, 1024, 2048 and 4096 texels a side (100k
#            triangles), at 2048 for 10k, 100k and 1M triangles, and the
#            floor's at 2048 under the 100k sphere; light maps of 2048^2.
#   bench/shadowbake_vs_llvmpipe.sh [ROUNDS]   (default 3)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
bin=${TEXKIT_BIN:-$root/build/tools}
gldepth=${TEXKIT_GLDEPTH:-$root/build/bench/texkit_bench_gldepth}
out=${BENCH_OUT:-$here/out}/shadowbake
rounds=${1:-3}
mkdir -p "$out"
source "$here/lib.sh"
cd "$out"
# 2 NU NV triangles each.
[ -f sphere1m.obj ] || python3 "$here/make_sphere_obj.py" sphere1m.obj 1000 500
[ -f sphere100k.obj ] || python3 "$here/make_sphere_obj.py" sphere100k.obj 316 158
[ -f sphere10k.obj ] || python3 "$here/make_sphere_obj.py" sphere10k.obj 100 50
for n in 10k 100k 1m; do
  cat >scene$n.json <<JSON
{
  "lights": [{"name": "key", "type": "spot", "position": [0, 5, 2], "direction": [0, -5, -2], "cone": 30}],
  "objects": [{"name": "ball", "type": "obj", "file": "sphere$n.obj", "translate": [0, 1, 0]},
              {"name": "floor", "type": "plane", "scale": [8, 1, 8]}]
}
JSON
done
BENCH_TIMES="$out/times.txt"
phases_file="$out/phases.txt"
: >"$BENCH_TIMES"
: >"$phases_file"

# phases LABEL: LABEL's phase times from its stderr, as "LABEL phase seconds".
phases() {
  sed -n -e 's/^shadowbake: read \([0-9.]*\) s .*, bounds and hash \([0-9.]*\) s$/read \1\nhash \2/p' \
    -e 's/^shadowbake: [0-9]* triangles, [0-9]* fragments in \([0-9.]*\) s (geometry \([0-9.]*\) s, raster \([0-9.]*\) s)$/render \1\ngeometry \2\nraster \3/p' \
    -e 's/^shadowbake: texels baked in \([0-9.]*\) s$/bake \1/p' \
    -e 's/^shadowbake: written in \([0-9.]*\) s$/write \1/p' \
    -e 's/^gldepth: read \([0-9.]*\) s, arrays \([0-9.]*\) s, draw \([0-9.]*\) s (.*), readback \([0-9.]*\) s, write \([0-9.]*\) s$/read \1\narrays \2\ndraw \3\nreadback \4\nwrite \5/p' \
    "$out/$1.err" | awk -v l="$1" '{print l, $1, $2}' >>"$phases_file"
}
# phase LABEL PHASE: the median.
phase() { awk -v l="$1" -v p="$2" '$1==l && $2==p {print $3}' "$phases_file" | median; }

for r in $(seq "$rounds"); do
  measure llvmpipe_depth "$gldepth" scene1m.json key 2048 gl_depth.exr
  phases llvmpipe_depth
  measure shadowbake_depth "$bin/shadowbake" scene1m.json --light key -o sb_depth.exr --size 2048 -v
  phases shadowbake_depth
done
textures="tex100k_512 tex100k_1024 tex100k_2048 tex100k_4096 tex10k_2048 tex1m_2048 floor100k_2048"
for r in $(seq "$rounds"); do
  for t in $textures; do
    n=${t#*tex}; n=${n#floor}; n=${n%_*}; size=${t##*_}
    object=ball; [ "${t#floor}" = "$t" ] || object=floor
    measure "$t" "$bin/shadowbake" scene$n.json --light key --bake-object $object -o $t.exr --size "$size" -v
    phases "$t"
  done
done

echo "machine: $(cpu_name), $(nproc) cores; $rounds rounds (medians)"
echo "depth: 2048^2 map of the sphere1m scene ($(grep -c '^f ' sphere1m.obj) + 2 triangles)"
for l in llvmpipe_depth shadowbake_depth; do
  printf '%-17s %7.2f s %6d MiB\n' "$l" "$(col $l 2)" $(( $(col $l 3) / 1024 ))
done
printf '  llvmpipe:   read %.2f s (scene, OBJ parse, bounds), arrays %.2f s (make_mesh, floats), draw %.2f s (context, draws, glFinish), readback %.2f s, write %.2f s\n' \
  "$(phase llvmpipe_depth read)" "$(phase llvmpipe_depth arrays)" "$(phase llvmpipe_depth draw)" \
  "$(phase llvmpipe_depth readback)" "$(phase llvmpipe_depth write)"
printf '  shadowbake: read %.2f s (scene, OBJ parse), bounds + hash %.2f s, render %.2f s (geometry %.2f s, raster %.2f s), write %.2f s\n' \
  "$(phase shadowbake_depth read)" "$(phase shadowbake_depth hash)" "$(phase shadowbake_depth render)" \
  "$(phase shadowbake_depth geometry)" "$(phase shadowbake_depth raster)" "$(phase shadowbake_depth write)"
awk -v a="$(col shadowbake_depth 2)" -v b="$(col llvmpipe_depth 2)" \
  'BEGIN {printf "depth, shadowbake / llvmpipe: %.2f (goal <= 1)\n", a / b}'
awk -v a="$(phase shadowbake_depth render)" -v b="$(phase llvmpipe_depth arrays)" -v c="$(phase llvmpipe_depth draw)" \
  'BEGIN {printf "depth, shadowbake render / llvmpipe arrays + draw: %.2f; / draw alone: %.2f\n", a / (b + c), a / c}'
echo "depth, llvmpipe vs shadowbake (eye depths; infinite where nothing is):"
oiiotool gl_depth.exr sb_depth.exr --diff 2>&1 | grep -E 'Mean error|RMS error|Max error|over' | sed 's/^ */  /' | uniq || true
for f in gl_depth.exr sb_depth.exr; do
  echo "  $f: $(iinfo --stats "$f" | awk '/InfCount/ {i=$3} /FiniteCount/ {n=$3} END {print n " finite, " i " infinite"}')"
done
echo "texture (--bake-object; light map 2048^2):"
printf '  %-16s %8s %8s %8s %8s\n' run "wall s" "MiB" "maps s" "texels s"
for t in $textures; do
  printf '  %-16s %8.2f %8d %8.2f %8.2f\n' "$t" "$(col $t 2)" $(( $(col $t 3) / 1024 )) \
    "$(phase $t render)" "$(phase $t bake)"
done
