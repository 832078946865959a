# An environment keeps its layout through mipgen (issue 21, item 4): a
# lat-long map spheremap made is tagged as maketx --envlatl tags one
# ("LatLong Environment", wraps periodic,clamp, OpenEXR's envmap), and
# texrender reads the pyramid without guessing its layout from its shape;
# --envlatl tags an untagged 2:1 image so; a cube map stays a cube, each
# face filtered on its own; spheremap --mip writes the same pyramid in one
# step.
source "$TEXKIT_CLI_LIB"
make_sky sky.exr 128
expect_exit 0 spheremap sky.exr --input-layout latlong --layout latlong -o ll.exr --size 32 -d float -q
for out in ll.tx ll.tx.exr; do
  expect_exit 0 mipgen ll.exr -o "$out"
  iinfo -v "$out" >info.txt
  grep -q 'textureformat: "LatLong Environment"' info.txt || { cat info.txt; fail "$out: not a LatLong Environment"; }
  grep -q 'wrapmodes: "periodic,clamp"' info.txt || fail "$out: wraps are not periodic,clamp"
  grep -Eq 'texkit:envmap(: "|=)latlong' info.txt || fail "$out: lost texkit:envmap"
  grep -q 'MIP-map levels: 64x32 32x16' info.txt || fail "$out: no MIP levels"
done
exrheader ll.tx.exr | grep -q 'envmap (type envmap): latitude-longitude map' || fail "no OpenEXR envmap attribute"
# What maketx --envlatl writes, the same tags.
expect_exit 0 maketx --envlatl ll.exr -o ll_maketx.tx
for a in textureformat wrapmodes; do
  [ "$(iinfo -v ll.tx | grep " $a:")" = "$(iinfo -v ll_maketx.tx | grep " $a:")" ] ||
    fail "$a differs from maketx --envlatl's"
done
# texrender takes it as the lat-long map it is: no guess from its shape.
cat >env.json <<JSON
{"camera": {"position": [0, 0, 3], "look_at": [0, 0, 0]},
 "image": {"width": 32, "height": 24},
 "lights": [{"type": "directional", "direction": [-1, -1, -1]}],
 "objects": [{"type": "sphere", "material": {"environment": "ll.tx", "reflectivity": 1}}]}
JSON
expect_exit 0 texrender env.json -o env.png
[ ! -s err.txt ] || { cat err.txt; fail "texrender warned about the mipgen'd lat-long map"; }

# --envlatl: an untagged 2:1 image becomes a lat-long environment, with
# its wraps (unless --wrap says other).
oiiotool --pattern fill:top=1,0.5,0.2:bottom=0.1,0.2,0.9 64x32 3 -d half -o plain.exr
expect_exit 0 mipgen plain.exr -o plain.tx
iinfo -v plain.tx | grep -q 'textureformat: "Plain Texture"' || fail "an untagged image is not a Plain Texture"
expect_exit 0 mipgen plain.exr -o plain_ll.tx --envlatl
iinfo -v plain_ll.tx | grep -q 'textureformat: "LatLong Environment"' || fail "--envlatl did not tag it"
iinfo -v plain_ll.tx | grep -q 'wrapmodes: "periodic,clamp"' || fail "--envlatl: wraps"
expect_exit 0 mipgen plain.exr -o plain_ll2.tx --envlatl --wrap clamp
iinfo -v plain_ll2.tx | grep -q 'wrapmodes: "clamp,clamp"' || fail "--wrap did not win over the layout's wraps"
expect_usage_error mipgen plain.exr -o x.tx --envlatl --envcube
# An 8-bit lat-long through the cascade (band by band): the same tags.
oiiotool plain.exr -d uint8 -o plain8.png
expect_exit 0 mipgen plain8.png -o plain8.exr --envlatl -v
grep -q "band by band" err.txt || fail "the 8-bit source did not take the cascade"
exrheader plain8.exr | grep -q 'envmap (type envmap): latitude-longitude map' || fail "cascade: no envmap attribute"
iinfo -v plain8.exr | grep -q 'wrapmodes: "periodic,clamp"' || fail "cascade: wraps"

# A cube of six flat faces: every level's face stays its own colour (a
# filter across the strip would bleed one face into the next), and the
# tags say cube.
oiiotool --pattern constant:color=1,0,0 32x32 3 --pattern constant:color=0,1,0 32x32 3 \
  --pattern constant:color=0,0,1 32x32 3 --pattern constant:color=1,1,0 32x32 3 \
  --pattern constant:color=0,1,1 32x32 3 --pattern constant:color=1,0,1 32x32 3 \
  --mosaic 1x6 -d float -o faces.exr
expect_exit 0 mipgen faces.exr -o cube.tx --envcube --filter lanczos3
iinfo -v cube.tx | grep -q 'textureformat: "CubeFace Environment"' || fail "--envcube: not a CubeFace Environment"
iinfo -v cube.tx | grep -q 'wrapmodes: "clamp,clamp"' || fail "--envcube: wraps"
for k in 1 2 3; do
  oiiotool cube.tx --selectmip $k --printstats >stats.txt
  # each face constant: the min and max of every channel are 0 or 1
  awk '/Stats (Min|Max):/ {for (i = 3; i <= 5; ++i) if ($i != 0 && $i != 1) bad = 1} END {exit bad}' stats.txt ||
    { cat stats.txt; fail "level $k: faces bled into each other"; }
done
# spheremap's cube, read back as one.
expect_exit 0 spheremap sky.exr --input-layout latlong --layout cube -o cube_sm.exr --size 16 -q
expect_exit 0 mipgen cube_sm.exr -o cube_sm.tx
iinfo -v cube_sm.tx | grep -q 'textureformat: "CubeFace Environment"' || fail "spheremap's cube lost its tag"
oiiotool --pattern constant:color=1,1,1 64x48 3 -o cross.exr
expect_exit 1 mipgen cross.exr -o cross.tx --envcube
expect_one_line_error mipgen "cross.exr"

# spheremap --mip: the pyramid in one step, the same as mipgen makes it.
expect_exit 0 spheremap sky.exr --input-layout latlong --layout latlong -o ll_mip.exr --size 32 -d float --mip -q
iinfo -v ll_mip.exr | grep -q 'textureformat: "LatLong Environment"' || fail "--mip: tag"
iinfo -v ll_mip.exr | grep -q 'MIP-map levels: 64x32 32x16' || fail "--mip: no levels"
expect_exit 0 mipgen ll.exr -o ll_mipgen.exr
idiff_ok ll_mip.exr ll_mipgen.exr -a -fail 0
expect_exit 0 spheremap sky.exr --input-layout latlong --layout cube -o cube_mip.tx --size 16 -d float --mip -q
iinfo -v cube_mip.tx | grep -q 'textureformat: "CubeFace Environment"' || fail "--mip cube: tag"
# A sphere map too, clamped at its rim; and mipgen keeps a sphere map's
# wraps (a new user's was "black,black").
expect_exit 0 spheremap sky.exr --input-layout latlong -o s_mip.exr --size 32 -d float --mip -q
iinfo -v s_mip.exr | grep -q 'wrapmodes: "clamp,clamp"' || fail "--mip sphere: wraps"
iinfo -v s_mip.exr | grep -q 'texkit:envmap: "sphere"' || fail "--mip sphere: tag"
expect_exit 0 spheremap sky.exr --input-layout latlong -o s.exr --size 32 -d float -q
expect_exit 0 mipgen s.exr -o s_mipgen.exr
iinfo -v s_mipgen.exr | grep -q 'wrapmodes: "clamp,clamp"' || fail "mipgen of a sphere map: wraps"
iinfo -v s_mipgen.exr | grep -q 'texkit:envmap: "sphere"' || fail "mipgen of a sphere map: tag"
idiff_ok s_mip.exr s_mipgen.exr -a -fail 0
expect_usage_error spheremap sky.exr --input-layout latlong --layout latlong -o s.png --mip
exit 0
