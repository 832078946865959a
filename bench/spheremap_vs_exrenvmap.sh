#!/usr/bin/env bash
# spheremap vs exrenvmap, side by side in one run, on the same 4096x2048
# lat-long environment (made here: a sky gradient with a sun and noise).
# exrenvmap converts it to a cube of 6 x 1024^2 faces at its default
# quality (-f 1 5: 5x5 samples); spheremap makes the same cube (--layout cube)
# at --samples 1 and 2 (the default), and a sphere map with as many texels
# (2508^2 ~ 6 x 1024^2); cubemap2sphere makes that sphere map from
# exrenvmap's six faces. The floor is decoding the input and encoding a
# 1024x6144 half zip EXR, with no mapping (bench/envfloor.cpp).
#
# Quality, on the same environment at 2048x1024 -> 512^2 faces (a quarter of
# the texels, so that the reference takes seconds, not minutes): the RMS error
# of each cube against a 16x16-sample reference (spheremap --samples 16:
# 256 bilinear level-0 lookups per texel, the texel's box average of the
# bilinearly reconstructed environment), by oiiotool --diff.
#   bench/spheremap_vs_exrenvmap.sh [ROUNDS]   (default 1)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
bin=${TEXKIT_BIN:-$root/build/tools}
floor=${TEXKIT_FLOOR:-$root/build/bench/texkit_bench_envfloor}
out=${BENCH_OUT:-$here/out}
rounds=${1:-1}
mkdir -p "$out"
source "$here/lib.sh"
src=$out/bench_latlong_4096.exr
if [ ! -f "$src" ]; then
  echo "making $src ..." >&2
  oiiotool --pattern constant:color=60,55,40 64x64 3 \
    --pattern fill:top=0.15,0.3,0.9:bottom=0.8,0.85,0.9 4096x2048 3 --paste +2600+500 \
    --pattern noise:type=gaussian:mean=0:stddev=0.02:seed=2 4096x2048 3 --add -d half -o "$src"
fi
BENCH_TIMES="$out/env_times.txt"
: >"$BENCH_TIMES"
rm -f "$out"/exr_face_*.exr
exrenvmap -c -w 1024 "$src" "$out/exr_face_%.exr" >/dev/null 2>&1
for r in $(seq "$rounds"); do
  measure exrenvmap exrenvmap -c -w 1024 "$src" "$out/exr_cube.exr"
  measure floor "$floor" "$src" "$out/floor.exr" 1024 6144
  measure sm_cube_s1 "$bin/spheremap" "$src" -o "$out/sm_cube1.exr" --layout cube --size 1024 --samples 1
  measure sm_cube_s2 "$bin/spheremap" "$src" -o "$out/sm_cube2.exr" --layout cube --size 1024
  measure sm_sphere "$bin/spheremap" "$src" -o "$out/sm_sphere.exr" --size 2508
  measure c2s_sphere "$bin/cubemap2sphere" "$out/exr_face_%.exr" -o "$out/c2s_sphere.exr" --size 2508
done
ex=$(col exrenvmap 2)
echo "machine: $(cpu_name), $(nproc) cores; $rounds rounds (medians)"
for l in exrenvmap floor sm_cube_s1 sm_cube_s2 sm_sphere c2s_sphere; do
  printf '%-11s %7.2f s %6d MiB  ratio to exrenvmap %.3f (goal <= 0.05)\n' "$l" "$(col $l 2)" \
    $(( $(col $l 3) / 1024 )) "$(awk -v a="$(col $l 2)" -v b="$ex" 'BEGIN {print a / b}')"
done

# Quality against the reference.
q=$out/quality
mkdir -p "$q"
[ -f "$q/ll2k.exr" ] || oiiotool "$src" --resize 2048x1024 -o "$q/ll2k.exr"
[ -f "$q/ref.exr" ] ||
  "$bin/spheremap" "$q/ll2k.exr" -o "$q/ref.exr" --layout cube --size 512 --samples 16 -d float
exrenvmap -c -w 512 "$q/ll2k.exr" "$q/exrenvmap.exr" >/dev/null 2>&1
for n in 1 2 4; do
  "$bin/spheremap" "$q/ll2k.exr" -o "$q/s$n.exr" --layout cube --size 512 --samples $n -d float
done
echo "quality: RMS error against the 16x16-sample reference (2048x1024 -> 6 x 512^2)"
for f in exrenvmap s1 s2 s4; do
  diff=$(oiiotool "$q/ref.exr" "$q/$f.exr" --diff 2>&1 || true)  # exits 1 when they differ
  rms=$(awk '/RMS error/ {print $4}' <<<"$diff")
  psnr=$(awk '/Peak SNR/ {print $4}' <<<"$diff")
  label=$f; [ "$f" = exrenvmap ] || label="spheremap --samples ${f#s}"
  printf '  %-22s RMS %.5f  PSNR %s dB\n' "$label" "$rms" "$psnr"
done
