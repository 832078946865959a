# Cube maps in every form give the same sphere map: six files from
# exrenvmap, its one-file cube, and horizontal and vertical crosses made
# with oiiotool. Cube-to-sphere agrees with lat-long-to-sphere of the same
# environment. The same bytes whatever --threads is.
source "$TEXKIT_CLI_LIB"
# A smooth lat-long environment (a sky gradient with a sun on +x, no seam),
# and exrenvmap's cube of it, one file and six.
make_sky ll.exr 256
exrenvmap -li -c -w 64 ll.exr cube.exr >/dev/null 2>&1 || fail "exrenvmap cube"
exrenvmap -li -c -w 64 ll.exr 'face_%.exr' >/dev/null 2>&1 || fail "exrenvmap faces"
for f in +X -X +Y -Y +Z -Z; do [ -f "face_$f.exr" ] || fail "exrenvmap wrote no face_$f.exr"; done
cubemap2sphere cube.exr -o from_cube.exr --size 96 -d float
cubemap2sphere 'face_%.exr' -o from_faces.exr --size 96 -d float
idiff_ok from_faces.exr from_cube.exr -fail 0 -warn 0
# Crosses: the faces as envmap.h draws them (-Z in the middle; +Z turned in
# the vertical cross), pasted by oiiotool.
n=64
# (oiiotool's --paste puts the first of two images onto the second.)
oiiotool face_+Y.exr --pattern constant:color=0,0,0 $((4 * n))x$((3 * n)) 3 --paste +$n+0 \
  face_-X.exr --swap --paste +0+$n face_-Z.exr --swap --paste +$n+$n \
  face_+X.exr --swap --paste +$((2 * n))+$n face_+Z.exr --swap --paste +$((3 * n))+$n \
  face_-Y.exr --swap --paste +$n+$((2 * n)) -d float -o hcross.exr
oiiotool face_+Y.exr --pattern constant:color=0,0,0 $((3 * n))x$((4 * n)) 3 --paste +$n+0 \
  face_-X.exr --swap --paste +0+$n face_-Z.exr --swap --paste +$n+$n \
  face_+X.exr --swap --paste +$((2 * n))+$n face_-Y.exr --swap --paste +$n+$((2 * n)) \
  face_+Z.exr --rotate180 --swap --paste +$n+$((3 * n)) -d float -o vcross.exr
[ "$(iinfo hcross.exr | grep -o '256 x  192')" ] || fail "hcross.exr is $(iinfo hcross.exr)"
cubemap2sphere hcross.exr -o from_h.exr --size 96 -d float
cubemap2sphere vcross.exr -o from_v.exr --size 96 -d float
idiff_ok from_h.exr from_cube.exr -fail 0 -warn 0
idiff_ok from_v.exr from_cube.exr -fail 0 -warn 0
# The same forms through spheremap, and --input-layout naming a cross.
spheremap hcross.exr -o sm_h.exr --size 96 -d float --input-layout hcross
idiff_ok sm_h.exr from_cube.exr -fail 0 -warn 0
# Cube-to-sphere agrees with lat-long-to-sphere, within 0.01, in the square
# inscribed in the disc of radius 0.9 (reflections up to 128 degrees from
# the viewer). Toward the rim a texel spans ever more of the environment and
# the two sources' coarse levels differ; the rim itself is the singular
# direction behind, where this environment also has its lat-long seam.
spheremap ll.exr -o from_ll.exr --size 96 -d float
oiiotool from_cube.exr --cut 60x60+18+18 -o cube_mid.exr
oiiotool from_ll.exr --cut 60x60+18+18 -o ll_mid.exr
idiff_ok cube_mid.exr ll_mid.exr -fail 0.01
# A lat-long map out of the cube matches the original away from the poles.
cubemap2sphere cube.exr -o back_ll.exr --layout latlong --size 128 -d float
oiiotool back_ll.exr --cut 256x96+0+16 -o back_mid.exr
oiiotool ll.exr --cut 256x96+0+16 -o orig_mid.exr
idiff_ok back_mid.exr orig_mid.exr -fail 0.01
# Provenance names the tool; -u skips; same bytes whatever --threads is.
iinfo -v from_faces.exr | grep -q 'texkit:tool: "cubemap2sphere"' || fail "no texkit:tool"
cubemap2sphere 'face_%.exr' -o t1.exr --threads 1
cubemap2sphere 'face_%.exr' -o t2.exr --threads 2
same_bytes t1.exr t2.exr
cubemap2sphere 'face_%.exr' -o t2.exr -u -v 2>log.txt
grep -q "up to date" log.txt || fail "-u did not skip"
cubemap2sphere 'face_%.exr' -o t3.exr --depfile t3.d
grep -q 'face_-Z.exr' t3.d || fail "the depfile lists no faces"
# A cube to a % pattern writes six face files, as exrenvmap does, and
# exrenvmap reads them back: its lat-long of our faces matches ours.
cubemap2sphere cube.exr -o 'out_%.exr' --layout cube --size 32 -d float --depfile six.d
for f in +X -X +Y -Y +Z -Z; do
  iinfo "out_$f.exr" | grep -q "32 x   32" || fail "out_$f.exr: $(iinfo "out_$f.exr" 2>&1)"
done
grep -q 'out_-Z.exr' six.d || fail "the depfile lists no faces"
exrenvmap -l -w 64 'out_%.exr' exr_from_faces.exr >/dev/null 2>&1 || fail "exrenvmap cannot read our faces"
cubemap2sphere cube.exr -o our_ll32.exr --layout latlong --size 32 -d float
oiiotool exr_from_faces.exr --cut 64x24+0+4 -o a_mid.exr
oiiotool our_ll32.exr --cut 64x24+0+4 -o b_mid.exr
idiff_ok a_mid.exr b_mid.exr -fail 0.03
# A pattern with another layout is a usage error.
expect_exit 2 cubemap2sphere cube.exr -o 'x_%.exr'
expect_no_file 'x_%.exr' 'x_+X.exr'
