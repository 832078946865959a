# Every EXAMPLES command of mipgen(1) runs, on small inputs made here, exits
# 0 and writes what it says.
source "$TEXKIT_CLI_LIB"
source "$TEXKIT_SRC/tests/cli/common/helpers.bash"
oiiotool --pattern checker:width=8:height=8 64x64 3 -d uint8 -o brick.png
oiiotool --pattern noise:type=uniform 64x32 3 --mulc 4 -d float -o studio.hdr
bumpnormal --procedural fbm:freq=4:periodic=1 --size 32x32 -o brick_normal.png --wrap periodic -q
oiiotool --pattern noise:type=uniform 48x48 1 -d float -o terrain_height.tif
oiiotool --pattern checker:width=10:height=10 100x60 3 -d uint8 -o photo.jpg
oiiotool --pattern fill:top=0,0,0:bottom=1,1,1 40x24 3 -d uint16 -o scan.tif
for t in 1001 1002 1011; do oiiotool --pattern checker:width=8:height=8 64x64 3 -d uint8 -o "wood.$t.png"; done
oiiotool --pattern checker:width=8:height=8 64x64 4 -d uint8 -o leaves.png
run_man_examples "$TEXKIT_SRC/man/mipgen.1"
