# Slopes with MIP levels (a tiled MIPMAP_LEVELS OpenEXR, compressed on several
# threads by exrwrite.h) are the same bytes at --threads 1, 2 and 3, read back
# in OpenImageIO with every level, ROUND_DOWN sizes, and the same pixels as
# OpenImageIO's own rewrite of the file.
source "$TEXKIT_CLI_LIB"
export SOURCE_DATE_EPOCH=1700000000
for t in 1 2 3; do
  bumpnormal --procedural fbm:freq=4:octaves=4:seed=2 --size 203x150 --kind slopes --mip \
    -o slopes$t.exr --threads $t
done
cmp slopes1.exr slopes2.exr || fail "--threads 2 is not the bytes of --threads 1"
cmp slopes1.exr slopes3.exr || fail "--threads 3 is not the bytes of --threads 1"
exrheader slopes1.exr | grep -q 'tiles (type tiledesc):' || fail "not tiled"
exrheader slopes1.exr | grep -A3 'tiles (type tiledesc)' | tr '\n' ' ' | grep -q 'mip-map .*rounded down' || { exrheader slopes1.exr; fail "not MIPMAP_LEVELS, ROUND_DOWN"; }
iinfo -v slopes1.exr | grep -q 'MIP-map levels: 203x150 101x75 50x37 25x18 12x9 6x4 3x2 1x1' ||
  { iinfo -v slopes1.exr; fail "the levels are not ROUND_DOWN halves"; }
oiiotool slopes1.exr -o oiio.exr  # level 0, rewritten by OpenImageIO
idiff -fail 0 slopes1.exr oiio.exr >idiff.txt || { cat idiff.txt; fail "OpenImageIO reads other pixels"; }
