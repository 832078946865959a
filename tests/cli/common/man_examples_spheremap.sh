# Every EXAMPLES command of spheremap(1) runs, on small inputs made here,
# exits 0 and writes what it says.
source "$TEXKIT_CLI_LIB"
source "$TEXKIT_SRC/tests/cli/common/helpers.bash"
make_sky studio_latlong.exr 64
make_cube_forms studio_latlong.exr studio
make_room_scene room.json
run_man_examples "$TEXKIT_SRC/man/spheremap.1"
