# texrender warns, once a file, where an asset is not the kind its use
# needs (issue 11): a colour texture as a normal map (its texels are not
# normals) and as an environment (a form guessed from its shape, with its
# corners not empty), a recorded kind that is another (a normal map as a
# colour texture), and a sphere map made for another view than the
# camera's. Right assets give no warning.
source "$TEXKIT_CLI_LIB"
oiiotool --pattern checker:width=16:height=16 256x256 3 -d uint8 -o fabric.png
expect_exit 0 mipgen fabric.png -o fabric.tx -q
expect_exit 0 bumpnormal --procedural fbm:freq=4:periodic=1 --size 64x64 -o rock_n.png --wrap periodic -q
expect_exit 0 mipgen rock_n.png -o rock_n.tx --normal-map --wrap periodic -q
make_sky sky.exr 128
expect_exit 0 spheremap sky.exr -o sky_front.png --size 64 --input-layout latlong -q
scene() {  # scene FILE CAMERA-POSITION MATERIAL-JSON
  cat >"$1" <<JSON
{"camera": {"position": $2, "look_at": [0, 0, 0]},
 "image": {"width": 32, "height": 24},
 "lights": [{"type": "directional", "direction": [-1, -1, -1]}],
 "objects": [{"type": "sphere", "material": $3}]}
JSON
}
expect_warnings() {  # expect_warnings N TEXT...: N warning lines, each TEXT in them
  local n=$1; shift
  [ "$(grep -c '^texrender: warning: ' err.txt)" -eq "$n" ] || { cat err.txt; fail "not $n warnings"; }
  [ "$(wc -l <err.txt)" -eq "$n" ] || { cat err.txt; fail "stderr holds more than the warnings"; }
  for t in "$@"; do grep -qF -- "$t" err.txt || { cat err.txt; fail "no warning says '$t'"; }; done
}
scene good.json "[0, 0, 3]" '{"texture": "fabric.tx", "normal_map": "rock_n.tx", "environment": "sky_front.png", "reflectivity": 0.3}'
expect_exit 0 texrender good.json -o good.png
expect_warnings 0
scene colour_as_normal.json "[0, 0, 3]" '{"normal_map": "fabric.tx"}'
expect_exit 0 texrender colour_as_normal.json -o a.png
expect_warnings 1 "fabric.tx: does not look like a normal map" "bumpnormal"
scene colour_as_env.json "[0, 0, 3]" '{"environment": "fabric.tx", "reflectivity": 1}'
expect_exit 0 texrender colour_as_env.json -o b.png
expect_warnings 1 "fabric.tx: taken as a sphere map" "outside the disc are not empty" "spheremap"
scene normal_as_colour.json "[0, 0, 3]" '{"texture": "rock_n.tx"}'
expect_exit 0 texrender normal_as_colour.json -o c.png
expect_warnings 1 "rock_n.tx: is a normal map (texkit:normalmap=1), used as a colour texture"
scene side_view.json "[3, 0, 0]" '{"environment": "sky_front.png", "reflectivity": 1}'
expect_exit 0 texrender side_view.json -o d.png
expect_warnings 1 "sky_front.png: a sphere map made for the view" "spheremap --view -1,0,0:0,1,0"
expect_exit 0 texrender side_view.json -o d.png -q
expect_warnings 0
