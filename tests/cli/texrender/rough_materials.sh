# Rough materials lit by their environment (issue 23): a sphere at
# roughness 0.2, 0.5 and 0.8 under a sky, lit by the sky's GGX chain and
# irradiance map (spheremap --prefilter), against the truth of
# tests/reference/ibl_truth.cpp (the integral of GGX, Smith and Schlick plus
# Lambert over every texel of the 128 x 64 sky; no split sum): at least
# 30 dB over the disc at every roughness, with the map and with SH. At
# roughness 0 and F0 1 the reflection is today's mirror to the bit. The
# scene's errors name their JSON path.
source "$TEXKIT_CLI_LIB"
truth=$(dirname "$TEXKIT_GLREF")/texkit_ibl_truth  # built beside texkit_glref
make_sky sky.exr 128
spheremap sky.exr --input-layout latlong -o chain.exr --layout cube --size 64 --prefilter ggx -d float
spheremap sky.exr --input-layout latlong -o irr.exr --layout cube --size 16 --prefilter lambert -d float --sh sh.json
scene() {  # scene FILE ROUGHNESS IRRADIANCE
  cat >"$1" <<JSON
{"camera": {"position": [0, 0, 3], "look_at": [0, 0, 0], "fov": 40},
 "image": {"width": 160, "height": 160}, "ambient": [0, 0, 0],
 "objects": [{"type": "sphere", "segments": 256, "scale": [1.5, 1.5, 1.5],
   "material": {"diffuse": [0.5, 0.4, 0.3], "shading": "phong", "roughness": $2,
                "specular_color": [0.6, 0.6, 0.6], "environment": "chain.exr", "irradiance": "$3"}}]}
JSON
}
psnr_over() {  # psnr_over SCENE IMAGE MIN
  "$truth" "$1" sky.exr "truth_$2" "$2" >psnr.txt || fail "texkit_ibl_truth $1"
  cat psnr.txt
  awk -v m="$3" '{exit !($3 >= m)}' psnr.txt || fail "$2: $(cat psnr.txt), below $3 dB"
}
for r in 0.2 0.5 0.8; do
  scene "map_$r.json" $r irr.exr
  texrender "map_$r.json" -o "map_$r.exr" -d float
  psnr_over "map_$r.json" "map_$r.exr" 30
done
scene sh_0.5.json 0.5 sh.json
texrender sh_0.5.json -o sh_0.5.exr -d float
psnr_over sh_0.5.json sh_0.5.exr 30
# Rougher is not the same image: the chain's levels are used.
cmp -s map_0.2.exr map_0.8.exr && fail "roughness changes nothing"

# A chain as six face files (spheremap's % pattern) is the same chain.
spheremap sky.exr --input-layout latlong -o 'face_%.exr' --layout cube --size 64 --prefilter ggx -d float
sed 's/chain.exr/face_%.exr/' map_0.5.json >faces_0.5.json
texrender faces_0.5.json -o faces_0.5.exr -d float
idiff_ok map_0.5.exr faces_0.5.exr -fail 0
# ... and one face of another size is refused, naming the pattern.
spheremap sky.exr --input-layout latlong -o 'other_%.exr' --layout cube --size 128 --prefilter ggx -d float
cp other_-Y.exr face_-Y.exr
expect_exit 1 texrender faces_0.5.json -o bad.exr
grep -q "face_%.exr.*six faces are not square levels of one size" err.txt || { cat err.txt; fail "mismatched faces"; }

# Roughness 0, F0 1, no diffuse: exactly today's mirror of reflectivity 1.
cat >mirror.json <<'JSON'
{"camera": {"position": [0, 0, 3], "look_at": [0, 0, 0], "fov": 40},
 "image": {"width": 96, "height": 96}, "ambient": [0, 0, 0],
 "objects": [{"type": "sphere", "segments": 64, "scale": [1.5, 1.5, 1.5],
   "material": {"diffuse": [0, 0, 0], "shading": "phong", "environment": "chain.exr", "reflectivity": 1}}]}
JSON
sed 's/"reflectivity": 1/"roughness": 0, "specular_color": [1, 1, 1]/' mirror.json >mirror_rough0.json
texrender mirror.json -o mirror.exr -d float
texrender mirror_rough0.json -o mirror_rough0.exr -d float
idiff_ok mirror.exr mirror_rough0.exr -fail 0

# Errors name the JSON path and say what to do.
spheremap sky.exr --input-layout latlong -o plain.exr --layout cube --size 32
sed 's/chain.exr/plain.exr/' map_0.5.json >not_chain.json
expect_exit 1 texrender not_chain.json -o bad.exr
expect_one_line_error texrender not_chain.json
grep -q "objects\[0\].material.*not a GGX chain.*spheremap --prefilter ggx" err.txt || { cat err.txt; fail "no hint at spheremap --prefilter ggx"; }
sed 's/"roughness": 0.5/"roughness": 0.5, "reflectivity": 0.5/' map_0.5.json >both.json
expect_exit 1 texrender both.json -o bad.exr
grep -q "reflectivity" err.txt || { cat err.txt; fail "reflectivity with roughness is not refused"; }
sed 's/"roughness": 0.5/"roughness": 1.5/' map_0.5.json >over.json
expect_exit 1 texrender over.json -o bad.exr
grep -q "roughness" err.txt || { cat err.txt; fail "roughness 1.5 is not refused"; }
echo '{"channels": 3}' >bad_sh.json
sed 's/irr.exr/bad_sh.json/' map_0.5.json >bad_sh_scene.json
expect_exit 1 texrender bad_sh_scene.json -o bad.exr
grep -q "spherical-harmonics" err.txt || { cat err.txt; fail "a bad SH file is not named"; }
expect_no_file bad.exr
