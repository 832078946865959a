#!/usr/bin/env bash
# GPU textures (issue 24), side by side with the peers a user would run,
# whole processes, medians of ROUNDS:
#   bc1     2048^2 RGB photo -> BC1 with MIPs: mipgen vs nvcompress -bc1
#   bc3     2048^2 RGBA -> BC3:                mipgen vs nvcompress -bc3 -alpha
#   bc5     2048^2 normal map -> BC5:          mipgen --normal-map vs nvcompress -bc5 -normal
#   bc7     2048^2 photo -> BC7 with MIPs (Debian's nvcompress 2.0 has no BC7:
#           its BC1 is the anchor; goal +6 dB, <= 2 s)
#   bc6h    a sky lat-long -> BC6H cube, 6 x 512^2 with MIPs (spheremap):
#           tonemapped PSNR at exposures -2..+2 against the uncompressed cube
#   astc    2048^2 photo -> ASTC 6x6 medium with MIPs vs astcenc -cs on level 0 alone
# PSNR is of level 0 against the source, in the format's own space (the
# codes of an sRGB format), decoded by OpenImageIO's DDS reader (bcdec) for
# the DDS files, by texkit's reader (texkit_gpu_decode) for KTX2 and by
# astcenc -ds for astcenc's file.
#   bench/gpu_vs_peers.sh [ROUNDS]   (default 5)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
bin=${TEXKIT_BIN:-$root/build/tools}
benchbin=${TEXKIT_BENCH_BIN:-$(dirname "$bin")/bench}
decode=${TEXKIT_GPU_DECODE:-$(dirname "$bin")/tests/reference/texkit_gpu_decode}
q="$benchbin/texkit_bench_gpu_quality"
out=${BENCH_OUT:-/tmp/texkit-bench}/gpu
rounds=${1:-5}
mkdir -p "$out"
source "$here/lib.sh"
cd "$out"
models=/usr/share/assimp/models
[ -d "$models" ] || { echo "the photos come from Debian's assimp-testmodels: apt-get install assimp-testmodels" >&2; exit 1; }
m=$models/LWO/LWO2/MappingModes
# Two real photographs (NASA's Earth in two projections), 2048 x 2048.
[ -f photo.png ] || oiiotool $m/earthSpherical.jpg $m/earthCylindric.jpg --flip --mosaic 1x2 -d uint8 -o photo.png
[ -f photo_rgba.png ] || oiiotool photo.png --dup --chsum:weight=0.3,0.6,0.1 --chnames A --chappend -d uint8 -o photo_rgba.png
[ -f normal.png ] || "$bin/bumpnormal" --procedural perlin:freq=16 --size 2048x2048 --scale 0.05 -o normal.png -q
[ -f sky.exr ] || oiiotool --pattern constant:color=60,55,40 32x32 3 \
  --pattern fill:top=0.15,0.3,0.9:bottom=0.8,0.85,0.9 2048x1024 3 --paste +1300+250 \
  --pattern noise:type=gaussian:mean=0:stddev=0.02:seed=2 2048x1024 3 --add -d half -o sky.exr
BENCH_TIMES="$out/times.txt"
: >"$BENCH_TIMES"
for r in $(seq "$rounds"); do
  measure nv_bc1 nvcompress -bc1 photo.png nv_bc1.dds
  measure tk_bc1 "$bin/mipgen" photo.png -o tk_bc1.dds --encode bc1
  measure nv_bc3 nvcompress -bc3 -alpha photo_rgba.png nv_bc3.dds
  measure tk_bc3 "$bin/mipgen" photo_rgba.png -o tk_bc3.dds --encode bc3
  measure nv_bc5 nvcompress -bc5 -normal normal.png nv_bc5.dds
  measure tk_bc5 "$bin/mipgen" normal.png -o tk_bc5.dds --normal-map --encode bc5
  measure tk_bc7 "$bin/mipgen" photo.png -o tk_bc7.dds --encode bc7
  measure astcenc astcenc -cs photo.png astcenc.astc 6x6 -medium
  measure tk_astc "$bin/mipgen" photo.png -o tk_astc.ktx2 --encode astc:6x6:medium
  measure tk_bc6h "$bin/spheremap" sky.exr --input-layout latlong -o tk_bc6h.ktx2 --layout cube --size 512 --mip --encode bc6h
done
# Quality: level 0 as each format's codes.
oiiotool nv_bc1.dds --ch R,G,B -o nv_bc1.png
oiiotool nv_bc3.dds -o nv_bc3.png
oiiotool nv_bc5.dds -o nv_bc5.png
for f in bc1 bc3 bc7; do "$decode" --codes "tk_$f.dds" "tk_$f.png"; done
"$decode" --codes tk_bc5.dds tk_bc5.png
"$decode" --codes tk_astc.ktx2 tk_astc.png
astcenc -ds astcenc.astc astcenc.png >/dev/null
oiiotool astcenc.png --ch R,G,B -o astcenc_rgb.png
"$bin/spheremap" sky.exr --input-layout latlong -o cube.exr --layout cube --size 512 --mip -q
"$decode" tk_bc6h.ktx2 tk_bc6h.exr
echo "machine: $(cpu_name), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg) at the end; $rounds rounds (medians)"
row() {  # row LABEL PEER-LABEL QUALITY-TEXKIT QUALITY-PEER UNIT
  printf '%-5s texkit %6.3f s %5d MiB | peer %6.3f s %5d MiB | ratio %.3f | texkit %s %s, peer %s %s\n' "$1" \
    "$(col "tk_$1" 2)" $(( $(col "tk_$1" 3) / 1024 )) "$(col "$2" 2)" $(( $(col "$2" 3) / 1024 )) \
    "$(awk -v a="$(col "tk_$1" 2)" -v b="$(col "$2" 2)" 'BEGIN {print a / b}')" "$3" "$5" "$4" "$5"
}
row bc1 nv_bc1 "$("$q" psnr photo.png tk_bc1.png 3)" "$("$q" psnr photo.png nv_bc1.png 3)" dB
row bc3 nv_bc3 "$("$q" psnr photo_rgba.png tk_bc3.png 4)" "$("$q" psnr photo_rgba.png nv_bc3.png 4)" dB
row bc5 nv_bc5 "$("$q" angle normal.png tk_bc5.png)" "$("$q" angle normal.png nv_bc5.png)" "degrees"
row bc7 nv_bc1 "$("$q" psnr photo.png tk_bc7.png 3)" "$("$q" psnr photo.png nv_bc1.png 3)" dB
row astc astcenc "$("$q" psnr photo.png tk_astc.png 3)" "$("$q" psnr photo.png astcenc_rgb.png 3)" dB
printf 'bc6h  texkit %6.3f s %5d MiB; tonemapped PSNR at exposure' "$(col tk_bc6h 2)" $(( $(col tk_bc6h 3) / 1024 ))
for e in -2 -1 0 1 2; do printf ' %s: %s dB' "$e" "$("$q" tonemapped cube.exr tk_bc6h.exr "$e")"; done
echo
