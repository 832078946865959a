# Every EXAMPLES command of texrender(1) runs, on small scenes made here,
# exits 0 and writes what it says.
source "$TEXKIT_CLI_LIB"
source "$TEXKIT_SRC/tests/cli/common/helpers.bash"
oiiotool --pattern checker:width=4:height=4 64x64 3 -d uint8 -o checker.png
mipgen checker.png -o checker.tx --wrap periodic -q
# The spot's camera for the shadow map, and the scene that uses the map.
cat >from_light.json <<'JSON'
{"camera": {"position": [0, 4, 1], "look_at": [0, 0, 0], "fov": 60, "near": 0.5, "far": 10},
 "image": {"width": 64, "height": 64},
 "objects": [{"name": "floor", "type": "plane", "scale": [4, 1, 4]},
             {"name": "ball", "type": "sphere", "translate": [0, 1, 0], "scale": [0.5, 0.5, 0.5], "segments": 16}]}
JSON
texrender from_light.json -o key_shadow.exr --aov depth -d float -q
cat >scene.json <<'JSON'
{"camera": {"position": [0, 1.5, 4], "look_at": [0, 1, 0]}, "image": {"width": 40, "height": 30},
 "lights": [{"name": "key", "type": "spot", "position": [0, 4, 1], "direction": [0, -4, -1], "cone": 40,
             "shadow": "key_shadow.exr"}],
 "ambient": 0.2,
 "objects": [{"name": "floor", "type": "plane", "scale": [4, 1, 4], "repeat": [4, 4],
              "material": {"texture": "checker.tx"}},
             {"name": "ball", "type": "sphere", "translate": [0, 1, 0], "scale": [0.5, 0.5, 0.5], "segments": 16}]}
JSON
sed 's/"segments": 16}/"segments": 16, "material": {"environment": "ball_cube.exr", "reflectivity": 0.8}}/' \
  scene.json >scene_mirror.json
grep -q ball_cube.exr scene_mirror.json || fail "no mirror ball in scene_mirror.json"
run_man_examples "$TEXKIT_SRC/man/texrender.1"
