#!/usr/bin/env bash
# The filtering study (issue 26): every texture filter against the truth,
# with the time it takes, on
#   plane   the receding checker plane (tests/cli/texrender/ewa.sh's scene);
#   photo   a plane seen at an angle, turned 30 degrees, a real photo of
#           weathered planks (Debian's assimp-testmodels: 3DS/IMAGE2.jpg)
#           mirrored across it;
#   sphere  a sphere filling the frame, a fine checker (8-texel squares of a
#           512^2 texture, 4 x 2 repeats) on it;
# through texrender (nearest, bilinear, trilinear, anisotropic, ewa) and
# Mesa's llvmpipe (tests/reference/glref.cpp: trilinear, and anisotropic 16
# through GL_EXT_texture_filter_anisotropic); and on testtex's own warp of
# the checker and the photo (linear .tx files), through OpenImageIO's
# TextureSystem (testtex, its modes) and texkit's lookups on the same
# footprints (bench/texwarp.cpp).
#
# The truth is the pixel's area average of bilinear level 0: texrender's 16
# x 16 samples a pixel at twice the size, box-filtered down (32 x 32 a
# pixel), and for the warp testtex's level 0, bilinear, at 16 times the
# size, box-filtered down. Every scene fills the frame: no geometric edge,
# which every filter aliases alike, and no horizon, on which no
# supersampling converges.
#
# Time per pixel: texrender and llvmpipe as whole processes at 1280 x 960 on
# one thread (texrender --threads 1, LP_NUM_THREADS=1), the median of
# ROUNDS, divided by the pixels; texkit's warp lookups alone (texwarp's own
# clock, one thread); testtex as a whole process at 1024 x 768 on one
# thread less the same at 16 x 16.
#
# Writes docs/filtering.md, docs/filtering/psnr_time.svg and the error
# images docs/filtering/*_errors.png.
#   bench/filtering_study.sh [ROUNDS]   (default 3)
#   bench/filtering_study.sh --docs     (the page again from the last run's results)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
bin=${TEXKIT_BIN:-$root/build/tools}
build=$(dirname "$bin")
glref=${TEXKIT_GLREF:-$build/tests/reference/texkit_glref}
texwarp=${TEXKIT_TEXWARP:-$build/bench/texkit_bench_texwarp}
out=${BENCH_OUT:-$here/out}/filtering
docs=$root/docs
rounds=${1:-3}
docs_only=false
[ "$rounds" = --docs ] && docs_only=true && rounds=$(cat "$out/rounds" 2>/dev/null || echo "?")
photo=/usr/share/assimp/models/3DS/IMAGE2.jpg
if [ ! -f "$photo" ]; then
  if [ "$(id -u)" = 0 ]; then
    apt-get install -y -qq assimp-testmodels >/dev/null
  else
    echo "filtering_study.sh: needs $photo: sudo apt-get install assimp-testmodels" >&2
    exit 1
  fi
fi
for t in "$glref" "$texwarp"; do
  [ -x "$t" ] || { echo "filtering_study.sh: no $t: build first (make build)" >&2; exit 1; }
done
mkdir -p "$out" "$docs/filtering"
source "$here/lib.sh"
cd "$out"
results=$out/results.tsv
if ! $docs_only; then
echo "$rounds" >"$out/rounds"
BENCH_TIMES=$out/times.txt
: >"$BENCH_TIMES"
export LP_NUM_THREADS=1

psnr() { oiiotool "$1" --ch R,G,B "$2" --ch R,G,B --diff 2>&1 | awk '/Peak SNR/ {print $4}'; }

# The textures: texrender's (as mipgen makes them) and the warp's linear
# float ones (testtex reads a file's values as they are stored).
oiiotool --pattern checker:width=32:height=32 256x256 3 -d uint8 -o checker.png
"$bin/mipgen" checker.png -o checker.tx --wrap periodic
oiiotool --pattern checker:width=8:height=8 512x512 3 -d uint8 -o fine.png
"$bin/mipgen" fine.png -o fine.tx --wrap periodic
"$bin/mipgen" "$photo" -o photo.tx --wrap mirror
oiiotool --pattern checker:width=16:height=16 256x256 3 -d float -o checker_lin.exr
"$bin/mipgen" checker_lin.exr -o checker_lin.tx --wrap periodic
oiiotool "$photo" --colorconvert sRGB linear -d float -o photo_lin.exr
"$bin/mipgen" photo_lin.exr -o photo_lin.tx --wrap periodic

# scene NAME W H SAMPLES: NAME_WxH_S.json.
scene() {
  local f="$1_$2x$3_$4.json" img="\"width\": $2, \"height\": $3, \"background\": [0.5, 0.6, 0.8], \"samples\": $4"
  case $1 in
  plane) cat >"$f" <<JSON
{"camera": {"position": [0, 1, 3], "look_at": [0, -3.5, -5], "fov": 50}, "image": {$img},
 "objects": [{"type": "plane", "scale": [100, 1, 100], "repeat": [50, 50],
              "material": {"texture": "checker.tx", "mode": "replace"}}]}
JSON
  ;;
  photo) cat >"$f" <<JSON
{"camera": {"position": [0, 1, 2], "look_at": [0, -2, -3], "fov": 50}, "image": {$img},
 "objects": [{"type": "plane", "scale": [60, 1, 60], "rotate": [0, 30, 0], "repeat": [12, 16],
              "material": {"texture": "photo.tx", "mode": "replace"}}]}
JSON
  ;;
  sphere) cat >"$f" <<JSON
{"camera": {"position": [0, 0, 1.9], "look_at": [0, 0, 0], "fov": 40}, "image": {$img},
 "objects": [{"type": "sphere", "scale": [2, 2, 2], "segments": 256, "rotate": [20, 30, 0], "repeat": [4, 2],
              "material": {"texture": "fine.tx", "mode": "replace"}}]}
JSON
  ;;
  esac
  echo "$f"
}

printf 'scene\tfilter\tpsnr\tns\n' >"$results"
texkit_modes="nearest bilinear trilinear anisotropic ewa"
for s in plane photo sphere; do
  echo "== $s" >&2
  small=$(scene $s 320 240 1) big=$(scene $s 1280 960 1) truth=$(scene $s 640 480 16)
  "$bin/texrender" "$truth" -o "${s}_truth_big.exr" -d float --sampling bilinear --max-gib 4 -q
  oiiotool "${s}_truth_big.exr" --resize:filter=box 320x240 -o "${s}_truth.exr"
  for m in $texkit_modes; do
    "$bin/texrender" "$small" -o "${s}_$m.exr" -d float --sampling $m -q
  done
  "$glref" "$small" "${s}_gl_trilinear.exr"
  TEXKIT_GLREF_ANISO=16 "$glref" "$small" "${s}_gl_anisotropic.exr"
  for r in $(seq "$rounds"); do
    for m in $texkit_modes; do
      measure "$s-texkit-$m" "$bin/texrender" "$big" -o big.exr -d float --sampling $m --threads 1 -q
    done
    measure "$s-gl-trilinear" "$glref" "$big" big.exr
    measure "$s-gl-anisotropic" env TEXKIT_GLREF_ANISO=16 "$glref" "$big" big.exr
  done
  ns() { awk -v t="$(col "$1" 2)" 'BEGIN {printf "%.0f", t * 1e9 / (1280 * 960)}'; }
  for m in $texkit_modes; do
    printf '%s\ttexkit %s\t%s\t%s\n' $s $m "$(psnr "${s}_truth.exr" "${s}_$m.exr")" "$(ns "$s-texkit-$m")" >>"$results"
  done
  for m in trilinear anisotropic; do
    printf '%s\tllvmpipe %s\t%s\t%s\n' $s $m "$(psnr "${s}_truth.exr" "${s}_gl_$m.exr")" "$(ns "$s-gl-$m")" >>"$results"
  done
done

# testtex's warp: OpenImageIO's modes (mipmode 2 one level, 3 trilinear, 4
# anisotropic; interpmode 1 bilinear, 3 smart bicubic, its default) and
# texkit's lookups on the same footprints.
oiio_modes="2:1:one-level 3:1:trilinear 4:1:anisotropic 4:3:anisotropic-bicubic"
for tex in checker_lin photo_lin; do
  s=warp-${tex%_lin}
  echo "== $s" >&2
  testtex "$tex.tx" --res 5120 3840 --mipmode 1 --interpmode 1 --wrap periodic -o "${s}_truth_big.exr" -d float >/dev/null
  oiiotool "${s}_truth_big.exr" --ch R,G,B --resize:filter=box 320x240 -o "${s}_truth.exr"
  for m in $texkit_modes; do
    "$texwarp" "$tex.tx" "${s}_$m.exr" $m 320 240 >/dev/null
    for r in $(seq "$rounds"); do "$texwarp" "$tex.tx" big.exr $m 1024 768; done | awk '{print $(NF-3)}' | median >"${s}_$m.ns"
    printf '%s\ttexkit %s\t%s\t%.0f\n' $s $m "$(psnr "${s}_truth.exr" "${s}_$m.exr")" "$(cat "${s}_$m.ns")" >>"$results"
  done
  for mode in $oiio_modes; do
    IFS=: read -r mip interp name <<<"$mode"
    testtex "$tex.tx" --res 320 240 --mipmode $mip --interpmode $interp --wrap periodic -o "${s}_oiio_$name.exr" -d float >/dev/null
    for r in $(seq "$rounds"); do
      measure "$s-oiio-$name" testtex "$tex.tx" --res 1024 768 --mipmode $mip --interpmode $interp --wrap periodic --threads 1 -o big.exr -d float
      measure "$s-oiio-$name-start" testtex "$tex.tx" --res 16 16 --mipmode $mip --interpmode $interp --wrap periodic --threads 1 -o tiny.exr -d float
    done
    ns=$(awk -v a="$(col "$s-oiio-$name" 2)" -v b="$(col "$s-oiio-$name-start" 2)" 'BEGIN {printf "%.0f", (a - b) * 1e9 / (1024 * 768 - 256)}')
    printf '%s\toiio %s\t%s\t%s\n' $s $name "$(psnr "${s}_truth.exr" "${s}_oiio_$name.exr")" "$ns" >>"$results"
  done
done

# The error images: |filter - truth| x 8, beside the truth.
errors() {  # errors SCENE OUT FILTER_IMAGES...
  local s=$1 dst=$2; shift 2
  local parts=("${s}_truth.exr" --ch R,G,B --colorconvert linear sRGB)
  for f in "$@"; do
    parts+=("${s}_truth.exr" --ch R,G,B "$f" --ch R,G,B --sub --abs --mulc 8)
  done
  oiiotool "${parts[@]}" --mosaic $(($# + 1))x1 -d uint8 -o "$dst"
}
for s in plane photo sphere; do
  errors $s "$docs/filtering/${s}_errors.png" "${s}_trilinear.exr" "${s}_anisotropic.exr" "${s}_ewa.exr" \
    "${s}_gl_anisotropic.exr"
done
for s in warp-checker warp-photo; do
  errors $s "$docs/filtering/${s}_errors.png" "${s}_anisotropic.exr" "${s}_ewa.exr" "${s}_oiio_anisotropic.exr" \
    "${s}_oiio_anisotropic-bicubic.exr"
done
python3 "$here/plot_psnr_time.py" "$results" "$docs/filtering/psnr_time.svg"

fi

# docs/filtering.md
{
  cat <<'EOF'
# Texture filtering against the truth

Made by `bench/filtering_study.sh` (rerun it to remake this page and its
images; `make bench` runs it with the rest). Every filter is measured
against the truth, the pixel's area average of bilinear level 0, on
scenes that fill the frame (no geometric edge, no horizon):

- **plane**: the receding checker plane (a 256² texture of 32-texel
  squares, 50 × 50 repeats).
- **photo**: a plane seen at an angle and turned 30°, a real photo of
  weathered planks (Debian's `assimp-testmodels`, `3DS/IMAGE2.jpg`, 800 ×
  608) mirrored across it.
- **sphere**: a sphere filling the frame, a fine checker on it (8-texel
  squares of a 512² texture, 4 × 2 repeats): its edges are seen at grazing
  angles.
- **warp-checker**, **warp-photo**: OpenImageIO's `testtex` warp (its own
  fixed homography) of a linear checker and of the same photo, through
  OpenImageIO's TextureSystem in its modes and through texkit's lookups on
  the same footprints (`bench/texwarp.cpp`).

The truth: texrender's 16 × 16 samples a pixel at twice the size,
box-filtered down (32 × 32 a pixel; 16 × 16 alone is 46 dB from it on the
plane); for the warps, testtex's level 0, bilinear, at 16 times the size,
box-filtered down (texkit's own 32 × 32 truth of the warp agrees with it to
138 dB: the two share their conventions).

Time per pixel: texrender and llvmpipe as whole processes at 1280 × 960 on
one thread (`--threads 1`, `LP_NUM_THREADS=1`), the median of the rounds,
divided by the pixels: rasterising, shading and writing are in it, so the
filters' own differences are the differences between the rows. texkit's
warp lookups are timed alone (texwarp's clock, one thread, 1024 × 768);
testtex as a whole process at 1024 × 768 on one thread, less the same at
16 × 16 (so its lookups and its image write).

EOF
  echo "Measured on $(cpu_name), $(nproc) cores, $(date -u +%Y-%m-%d), $rounds rounds."
  echo
  echo "![PSNR against time](filtering/psnr_time.svg)"
  echo
  echo "## What it shows"
  echo
  echo "| scene | texkit ewa (dB) | best other filter (dB) | ewa's time / texkit anisotropic's |"
  echo "| --- | ---: | --- | ---: |"
  for s in plane photo sphere warp-checker warp-photo; do
    awk -F'\t' -v s=$s '$1==s && $2=="texkit ewa" {e=$3; et=$4}
      $1==s && $2=="texkit anisotropic" {at=$4}
      $1==s && $2!="texkit ewa" && $3>b {b=$3; bn=$2}
      END {printf "| %s | %.1f | %s, %.1f | %.2f |\n", s, e, bn, b, et/at}' "$results"
  done
  cat <<'EOF2'

- EWA is the nearest to the truth on every scene. On texrender's scenes
  texkit's anisotropic probes come next and llvmpipe's anisotropic 16 well
  behind; on testtex's warps OpenImageIO's anisotropic mode comes next,
  ahead of texkit's probes. Trilinear (everyone's) blurs along the minor
  axis of every long footprint: 10 to 30 dB off on the receding planes.
- llvmpipe's anisotropic filtering (Mesa 22) is no nearer than its
  trilinear on the photo and the sphere: it trades blur for aliasing.
- The times of texrender and llvmpipe are whole renders: rasterising,
  shading and writing cost the same in every row, and nearest's row is
  about their floor. texkit's warp rows are its lookups alone.
EOF2
  awk -F'\t' '$1 ~ /^warp/ && $2=="texkit ewa" {e[$1]=$4} $1 ~ /^warp/ && $2=="texkit anisotropic" {a[$1]=$4}
    END {lo=1e9; hi=0; for (k in e) {r=e[k]/a[k]; if (r<lo) lo=r; if (r>hi) hi=r}
         printf "  There EWA costs %.1f to %.1f times the anisotropic probes (the goal was at most 2).\n\n", lo, hi}' "$results"
  for s in plane photo sphere warp-checker warp-photo; do
    echo "## $s"
    echo
    echo "| filter | PSNR from the truth (dB) | time per pixel (ns) |"
    echo "| --- | ---: | ---: |"
    awk -F'\t' -v s=$s '$1==s {printf "| %s | %.1f | %s |\n", $2, $3, $4}' "$results"
    echo
    echo "![errors](filtering/${s}_errors.png)"
    echo
    case $s in
    warp-*) echo "Left to right: the truth, then |error| × 8 of texkit anisotropic, texkit ewa, OpenImageIO anisotropic (bilinear), OpenImageIO anisotropic (smart bicubic)." ;;
    *) echo "Left to right: the truth, then |error| × 8 of texkit trilinear, texkit anisotropic, texkit ewa, llvmpipe anisotropic 16." ;;
    esac
    echo
  done
} >"$docs/filtering.md"
cat "$results"
