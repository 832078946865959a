# The OpenEXR maps are compressed on several threads (exrwrite.h): the same
# bytes at --threads 1, 2 and 3, for the one-file cube and the six faces; the
# same pixels as the same map written as a float TIFF (through OpenImageIO)
# and as an OpenImageIO rewrite of the EXR; and exrenvmap reads our cube as it
# reads OpenImageIO's copy of it.
source "$TEXKIT_CLI_LIB"
oiiotool --pattern fill:top=0.15,0.3,0.9:bottom=0.8,0.85,0.9 256x128 3 \
  --pattern noise:type=gaussian:mean=0:stddev=0.05:seed=3 256x128 3 --add -d half -o sky.exr
export SOURCE_DATE_EPOCH=1700000000
for t in 1 2 3; do
  spheremap sky.exr -o cube$t.exr --layout cube --size 72 --threads $t  # 72: a short last band
  spheremap sky.exr -o "face$t.%.exr" --layout cube --size 40 --threads $t
  spheremap sky.exr -o sphere$t.exr --size 90 --threads $t
done
for t in 2 3; do
  cmp cube1.exr cube$t.exr || fail "the cube at --threads $t is not the bytes of --threads 1"
  cmp sphere1.exr sphere$t.exr || fail "the sphere map at --threads $t differs from --threads 1"
  for f in +X -X +Y -Y +Z -Z; do
    cmp "face1.$f.exr" "face$t.$f.exr" || fail "face $f at --threads $t differs from --threads 1"
  done
done
# Pixels: float EXR (ours) against float TIFF (OpenImageIO's writer).
spheremap sky.exr -o cubef.exr --layout cube --size 72 -d float
spheremap sky.exr -o cubef.tif --layout cube --size 72 -d float
idiff -fail 0 cubef.exr cubef.tif >idiff.txt || { cat idiff.txt; fail "our EXR's pixels differ from the TIFF's"; }
# OpenImageIO's rewrite of our cube keeps the pixels and the header.
# (oiiotool drops the envmap attribute; OpenEXR's exrstdattr sets it again.)
oiiotool cube1.exr -o oiio_nomap.exr
exrstdattr -envmap CUBE oiio_nomap.exr oiio_cube.exr
exrheader oiio_cube.exr | grep -q "envmap (type envmap): cube" || fail "the rewrite is no cube map"
idiff -fail 0 cube1.exr oiio_cube.exr >idiff.txt || { cat idiff.txt; fail "OpenImageIO reads other pixels"; }
exrheader cube1.exr | grep -q 'envmap (type envmap): cube-face map' || { exrheader cube1.exr; fail "no envmap attribute"; }
exrheader cube1.exr | grep -q 'wrapmodes (type string): "clamp,clamp"' || fail "no wrapmodes"
exrheader cube1.exr | grep -q 'texkit:tool (type string): "spheremap"' || fail "no texkit:tool"
# exrenvmap reads ours as it reads OpenImageIO's file.
exrenvmap -l -w 64 cube1.exr ll_ours.exr >/dev/null
exrenvmap -l -w 64 oiio_cube.exr ll_oiio.exr >/dev/null
idiff -fail 0 ll_ours.exr ll_oiio.exr >idiff.txt || { cat idiff.txt; fail "exrenvmap reads our cube differently"; }
# A full disk (here a file-size limit, with SIGXFSZ ignored so that write()
# fails with EFBIG) during the parallel write: one line naming the output,
# exit 1, nothing at the output path and no temporary left.
(trap '' XFSZ; ulimit -f 20; exec spheremap sky.exr -o full.exr --layout cube --size 128 --input-layout latlong) \
  >out.txt 2>err.txt && fail "a write past the size limit succeeded"
expect_one_line_error spheremap full.exr
expect_no_file full.exr
expect_no_temporaries
# SIGKILL in the middle of the write: nothing at the output path.
oiiotool --pattern noise:type=gaussian:mean=0.5:stddev=0.2:seed=4 2048x1024 3 -d half -o big.exr
spheremap big.exr -o killed.exr --layout cube --size 1024 --samples 4 &
pid=$!
sleep 1
kill -9 $pid 2>/dev/null || true
wait $pid 2>/dev/null || true
expect_no_file killed.exr
