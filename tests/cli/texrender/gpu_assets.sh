# texrender reads KTX2 and DDS assets (issue 24): decoded at load to the
# same linear floats as the asset decoded and written as an OpenEXR pyramid
# (texkit_gpu_decode), and sampled as it samples .tx: at least 45 dB
# between the two renders, for colour textures of each block family and a
# BC5 normal map whose z the reader rebuilds.
source "$TEXKIT_CLI_LIB"
decode=$(dirname "$TEXKIT_GLREF")/texkit_gpu_decode  # built beside texkit_glref
oiiotool --pattern checker:width=16:height=16:color1=0.9,0.85,0.8:color2=0.1,0.15,0.35 128x128 3 \
  --pattern noise:type=gaussian:mean=0:stddev=0.04:seed=3 128x128 3 --add -d uint8 -o tex.png
plane() {  # plane TEXTURE FILE: the receding checker plane, trilinear
  cat >"$2" <<JSON
{"camera": {"position": [0, 1, 0], "look_at": [0, 0.7, -10], "fov": 50},
 "image": {"width": 240, "height": 135, "background": [0.55, 0.7, 0.9], "samples": 1},
 "objects": [{"type": "plane", "scale": [40, 1, 40], "repeat": [10, 10],
              "material": {"texture": "$1", "mode": "replace"}}]}
JSON
}
for enc in bc1 bc7 astc:6x6; do
  for ext in ktx2 dds; do
    [ "$ext" = dds ] && [[ $enc == astc* ]] && continue
    asset="a_${enc//:/_}.$ext"
    mipgen tex.png -o "$asset" --encode "$enc" --wrap periodic
    "$decode" "$asset" decoded.exr
    plane "$asset" gpu.json
    plane decoded.exr exr.json
    texrender gpu.json -o gpu.png
    texrender exr.json -o exr.png
    psnr_at_least exr.png gpu.png 45
  done
done
# A BC5 normal map under a light: z rebuilt at load.
bumpnormal --procedural perlin:freq=6 --size 128x128 --scale 0.15 -o n.ktx2 --mip --encode bc5
"$decode" n.ktx2 n.exr
bump() {
  cat >"$2" <<JSON
{"camera": {"position": [0, 2.2, 2.2], "look_at": [0, 0, 0], "fov": 40},
 "image": {"width": 200, "height": 150, "background": [0.1, 0.1, 0.1], "samples": 1},
 "lights": [{"type": "directional", "direction": [-1, -0.5, -0.4], "intensity": 1.4}],
 "objects": [{"type": "plane", "scale": [1.5, 1, 1.5],
              "material": {"diffuse": [0.7, 0.7, 0.7], "specular": 0.3, "shininess": 30, "shading": "phong",
                           "normal_map": "$1"}}]}
JSON
}
bump n.ktx2 gpu.json
bump n.exr exr.json
texrender gpu.json -o gpu.png
texrender exr.json -o exr.png
psnr_at_least exr.png gpu.png 45
# The same normal map in a DDS (its reserved words say it is one, so z is
# rebuilt; a DDS has no wrap modes, so the material's default applies to
# both renders).
bumpnormal --procedural perlin:freq=6 --size 128x128 --scale 0.15 -o n.dds --mip --encode bc5
"$decode" n.dds n_dds.exr
[ "$(iinfo -v n_dds.exr | grep -c 'channel list: R, G, B$')" -eq 1 ] || fail "a DDS BC5 normal map does not read as three channels"
bump n.dds gpu.json
bump n_dds.exr exr.json
texrender gpu.json -o gpu.png
texrender exr.json -o exr.png
psnr_at_least exr.png gpu.png 45
