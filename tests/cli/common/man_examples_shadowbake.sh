# Every EXAMPLES command of shadowbake(1) runs, on a small scene made here,
# exits 0 and writes what it says.
source "$TEXKIT_CLI_LIB"
source "$TEXKIT_SRC/tests/cli/common/helpers.bash"
cat >scene.json <<'JSON'
{"lights": [{"name": "key", "type": "spot", "position": [0, 4, 1], "direction": [0, -1, -0.25], "cone": 40,
             "shadow": "key.exr"},
            {"name": "bulb", "type": "point", "position": [0, 1.5, 1]}],
 "objects": [{"name": "floor", "type": "plane", "scale": [4, 1, 4], "casts_shadows": false},
             {"name": "ball", "type": "sphere", "translate": [0, 1, 0], "scale": [0.5, 0.5, 0.5], "segments": 16}]}
JSON
run_man_examples "$TEXKIT_SRC/man/shadowbake.1"
