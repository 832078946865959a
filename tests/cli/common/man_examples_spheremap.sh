# Every EXAMPLES command of spheremap(1) runs, on small inputs made here,
# exits 0 and writes what it says.
source "$TEXKIT_CLI_LIB"
source "$TEXKIT_SRC/tests/cli/common/helpers.bash"
make_sky studio_latlong.exr 64
spheremap studio_latlong.exr -o 'studio_%.exr' --layout cube --size 16 -q
spheremap studio_latlong.exr -o cube.exr --layout cube --size 16 -q
make_cross cube.exr studio_cross.hdr
cat >room.json <<'JSON'
{"camera": {"position": [0, 1.5, 4], "look_at": [0, 1, 0]}, "image": {"width": 32, "height": 24},
 "lights": [{"type": "directional", "direction": [-1, -2, -1]}],
 "objects": [{"name": "floor", "type": "plane", "scale": [6, 1, 6]},
             {"name": "ball", "type": "sphere", "translate": [0, 1, 0], "scale": [0.5, 0.5, 0.5], "segments": 16},
             {"name": "box", "type": "cube", "translate": [1.5, 0.5, -1]}]}
JSON
run_man_examples "$TEXKIT_SRC/man/spheremap.1"
