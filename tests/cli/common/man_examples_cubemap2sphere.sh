# Every EXAMPLES command of cubemap2sphere(1) runs, on small inputs made
# here, exits 0 and writes what it says.
source "$TEXKIT_CLI_LIB"
source "$TEXKIT_SRC/tests/cli/common/helpers.bash"
make_sky sky.exr 64
make_cube_forms sky.exr room
make_room_scene scene.json
run_man_examples "$TEXKIT_SRC/man/cubemap2sphere.1"
