# Every EXAMPLES command of cubemap2sphere(1) runs, on small inputs made
# here, exits 0 and writes what it says.
source "$TEXKIT_CLI_LIB"
source "$TEXKIT_SRC/tests/cli/common/helpers.bash"
make_sky sky.exr 64
spheremap sky.exr -o 'room_%.exr' --layout cube --size 16 -q
spheremap sky.exr -o room_cube.exr --layout cube --size 16 -q
make_cross room_cube.exr room_cross.exr
oiiotool room_cross.exr -o room_cross.hdr
cat >scene.json <<'JSON'
{"camera": {"position": [0, 1.5, 4], "look_at": [0, 1, 0]}, "image": {"width": 32, "height": 24},
 "lights": [{"type": "directional", "direction": [-1, -2, -1]}],
 "objects": [{"name": "floor", "type": "plane", "scale": [6, 1, 6]},
             {"name": "ball", "type": "sphere", "translate": [0, 1, 0], "scale": [0.5, 0.5, 0.5], "segments": 16}]}
JSON
run_man_examples "$TEXKIT_SRC/man/cubemap2sphere.1"
