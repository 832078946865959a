# Readable by everyone: iinfo lists the levels, OpenImageIO's TextureSystem
# (testtex) samples a mipgen file with trilinear filtering as it samples
# maketx's file of the same source, and a maketx file is a valid input.
source "$TEXKIT_CLI_LIB"
oiiotool --pattern fill:topleft=1,0,0:topright=0,1,0:bottomleft=0,0,1:bottomright=1,1,1 256x256 3 \
  --pattern checker:width=8:height=8:color1=0.2,0.2,0.2:color2=0.8,0.8,0.8 256x256 3 --mul -d float -o src.exr
mipgen src.exr -o ours.tx --filter box -d float
maketx src.exr -o theirs.tx --filter box -d float --tile 64 64 >/dev/null
iinfo -v ours.tx | grep -q "MIP-map levels: 256x256 128x128 64x64 32x32 16x16 8x8 4x4 2x2 1x1" ||
  { iinfo -v ours.tx; fail "iinfo does not list the levels"; }
# The levels agree with maketx's box levels (both in linear float here).
idiff_ok ours.tx theirs.tx -a -fail 0.0001 -warn 0.00001
# testtex: trilinear MIP mode 3, bilinear interpolation 1, warped plane.
testtex ours.tx --mipmode 3 --interpmode 1 --nountiled --nounmipped --res 128 128 -o tt_ours.exr >tt.txt 2>&1 ||
  { cat tt.txt; fail "testtex could not sample ours.tx"; }
testtex theirs.tx --mipmode 3 --interpmode 1 --res 128 128 -o tt_theirs.exr >/dev/null 2>&1
idiff_ok tt_ours.exr tt_theirs.exr -fail 0.001
# A maketx file as input (tiled, MIP-mapped): level 0 is used.
maketx src.exr -o made_by_maketx.tx >/dev/null
mipgen made_by_maketx.tx -o again.exr -d float --filter box
idiff_ok again.exr ours.tx -a -fail 0.002
