# Every EXAMPLES command of bumpnormal(1) runs, on small inputs made here,
# exits 0 and writes what it says.
source "$TEXKIT_CLI_LIB"
source "$TEXKIT_SRC/tests/cli/common/helpers.bash"
oiiotool --pattern noise:type=uniform 64x64 1 --blur 7x7 -d uint8 -o rock_height.png
oiiotool --pattern checker:width=8:height=8 32x32 3 --pattern noise:type=uniform 32x32 1 --blur 7x7 --chappend \
  --chnames R,G,B,A -d uint8 -o brick_albedo_height.tif
oiiotool --pattern noise:type=uniform 32x32 1 --blur 7x7 -d float -o terrain.exr
run_man_examples "$TEXKIT_SRC/man/bumpnormal.1"
