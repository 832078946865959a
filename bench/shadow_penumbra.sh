#!/bin/bash
# shadowbake's area-light penumbra (issue 21, item 6): the quality of the
# default bake (16 light samples) against a 256-sample bake, as PSNR over
# the penumbra (the texels the reference holds strictly between 0.02 and
# 0.98), and the time of a 2048^2 shadow texture from 64 samples.
#   bench/shadow_penumbra.sh [ROUNDS]     (TEXKIT_BIN: the tools, default build/tools)
# The scene: an 8 x 8 floor, a 1.5 cube standing on it at the origin, a spot
# light 5 above it (cone 40) of radius 0.5; the floor's shadow texture.
set -euo pipefail
bin=${TEXKIT_BIN:-$(pwd)/build/tools}
rounds=${1:-1}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir"
cat >scene.json <<'JSON'
{"lights": [{"name": "key", "type": "spot", "position": [0.3, 5, 0.2], "direction": [-0.06, -1, -0.04], "cone": 40,
             "shadow_bias": 0.01}],
 "objects": [{"name": "floor", "type": "plane", "scale": [8, 1, 8]},
             {"name": "box", "type": "cube", "translate": [0, 0.75, 0], "scale": [1.5, 1.5, 1.5]}]}
JSON
bake() { "$bin/shadowbake" scene.json --light key --bake-object floor --light-radius 0.5 "$@"; }
psnr() {  # REF TEST: PSNR (dB) over the texels where 0.02 < REF < 0.98, and their count
  paste <(oiiotool --dumpdata "$1" | awk -F'[(), :]+' '/Pixel/ {print $5}') \
        <(oiiotool --dumpdata "$2" | awk -F'[(), :]+' '/Pixel/ {print $5}') |
    awk '$1 > 0.02 && $1 < 0.98 {d = $1 - $2; s += d * d; n++} END {printf "%.2f dB over %d texels\n", 10 * log(n / s) / log(10), n}'
}
bake -o ref.exr --size 512 --light-samples 256 --map-size 2048  # (the truth: maps of 2048, whatever the default)
for n in 16 64; do
  bake -o s$n.exr --size 512 --light-samples $n
  echo "512^2, $n samples against 256: $(psnr ref.exr s$n.exr)"
done
bake -o s64_2048.exr --size 512 --light-samples 64 --map-size 2048
echo "512^2, 64 samples on maps of 2048 (the default before) against 256: $(psnr ref.exr s64_2048.exr)"
for r in $(seq "$rounds"); do
  for maps in default 2048; do
    /usr/bin/time -f "2048^2 texture, 64 samples, maps $maps: %e s wall, %M KiB peak" \
      "$bin/shadowbake" scene.json --light key --bake-object floor --light-radius 0.5 --light-samples 64 \
      --size 2048 -o big.exr -v $([ $maps = default ] || echo --map-size $maps) 2>&1 | grep -E "wall|maps|texels" || true
  done
done
