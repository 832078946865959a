# A constant environment gives a constant disc (black, alpha 0, outside); the
# centre shows +z; the lat-long and cube maps it writes read back in
# exrenvmap, and exrenvmap's maps read correctly here.
source "$TEXKIT_CLI_LIB"
oiiotool --pattern constant:color=2.5,1.5,0.5 64x32 3 -d float -o const.exr
spheremap const.exr -o disc.exr --size 32 -d float
oiiotool disc.exr --printstats | grep -q "Stats Max: 2.500000 1.500000 0.500000 1.000000" ||
  { oiiotool disc.exr --printstats; fail "the disc is not the constant (HDR kept)"; }
# The middle 8x8 texels are inside the disc: exactly the constant, alpha 1.
oiiotool disc.exr --cut 8x8+12+12 --printstats | grep -q "Constant Color: 2.500000 1.500000 0.500000 1.000000" ||
  fail "inside the disc is not constant"
# The corners are outside: black, alpha 0.
oiiotool disc.exr --cut 2x2+0+0 --printstats | grep -q "Constant Color: 0.000000 0.000000 0.000000 0.000000" ||
  fail "outside the disc is not black with alpha 0"
# A cube whose +Z face is white and the rest black: the sphere map's centre
# is white (it shows +z, the direction toward the viewer).
oiiotool --pattern constant:color=0,0,0 32x192 3 -d float -o black.exr
oiiotool --pattern constant:color=1,1,1 32x32 3 -d float -o white.exr
oiiotool white.exr black.exr --paste +0+128 -d float -o cube.exr  # white onto black
[ "$(iinfo cube.exr | grep -o '32 x  192')" ] || fail "cube.exr is $(iinfo cube.exr)"
spheremap cube.exr -o centre.exr --size 64 -d float
oiiotool centre.exr --cut 4x4+30+30 --printstats | grep -q "Constant Color: 1.000000 1.000000 1.000000 1.000000" ||
  { oiiotool centre.exr --cut 4x4+30+30 --printstats; fail "the centre does not show +Z"; }
# Interop with exrenvmap, both ways, on a smooth environment (no seam): a
# lat-long made by spheremap from the sky's cube.
make_sky sky.exr 256
spheremap sky.exr -o sky_cube.exr --layout cube --size 64 -d float
spheremap sky_cube.exr -o env_ll.exr --layout latlong --size 64 -d float  # 128x64
iinfo -v env_ll.exr | grep -q 'textureformat: "LatLong Environment"' || fail "no envmap attribute"
spheremap env_ll.exr -o ours_cube.exr --layout cube --size 32 -d float
exrenvmap -l -w 128 ours_cube.exr exr_ll.exr >/dev/null 2>&1
exrenvmap -c -w 32 env_ll.exr exr_cube.exr >/dev/null 2>&1
spheremap exr_cube.exr -o our_ll.exr --layout latlong --size 64 -d float
# Away from the poles (where lat-long rows are a point) they agree.
for f in env_ll exr_ll our_ll; do oiiotool $f.exr --cut 128x48+0+8 -o ${f}_mid.exr; done
idiff_ok exr_ll_mid.exr env_ll_mid.exr -fail 0.05
idiff_ok our_ll_mid.exr env_ll_mid.exr -fail 0.05
# Same bytes whatever --threads is.
spheremap env_ll.exr -o t1.exr --threads 1
spheremap env_ll.exr -o t2.exr --threads 2
same_bytes t1.exr t2.exr
# A sphere map made for another view reads back for that view (its
# texkit:view attribute): the sun on +x comes back on +x. (Read for the
# default view instead, it would come back on -x.)
spheremap sky.exr -o sky_look_z.exr --size 128 --view 0,0,1 -d float
iinfo -v sky_look_z.exr | grep -q 'texkit:view: "0,0,1:0,1,0"' || fail "no texkit:view"
spheremap sky_look_z.exr -o sky_back.exr --layout latlong --size 128 -d float
oiiotool sky_back.exr --ch R,G,B --cut 48x48+40+40 -o back_sun.exr
oiiotool sky.exr --cut 48x48+40+40 -o orig_sun.exr
idiff_ok back_sun.exr orig_sun.exr -fail 0.03
# An input's alpha is not carried along: a sphere map of ours (RGBA, alpha
# the disc coverage) made into a sphere map again is RGBA, not five
# channels; as a lat-long it is RGB. A grey+alpha input gives Y,A.
spheremap sky_look_z.exr -o again.exr --size 64
iinfo -v again.exr | grep -q "channel list: R, G, B, A$" || fail "again.exr: $(iinfo -v again.exr | grep 'channel list')"
spheremap sky_look_z.exr -o again_ll.exr --layout latlong --size 32
iinfo -v again_ll.exr | grep -q "channel list: R, G, B$" || fail "again_ll.exr: $(iinfo -v again_ll.exr | grep 'channel list')"
oiiotool --pattern constant:color=0.5,1 64x32 2 --chnames Y,A -d uint8 -o ya.png
spheremap ya.png -o ya_sphere.exr --size 32
iinfo -v ya_sphere.exr | grep -q "channel list: Y, A$" || fail "ya_sphere.exr: $(iinfo -v ya_sphere.exr | grep 'channel list')"
