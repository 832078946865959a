# texrender --cubemap-at renders the six 90-degree views from a point as
# OpenEXR's cube faces: each face's centre shows the object along its axis,
# and a marker along (2, 1, 0) lands where envmap.h's mapping puts that
# direction (+X face, column 16, row 8 of 33). The faces come as one cube
# file or six % files, and cubemap2sphere reads both the same.
source "$TEXKIT_CLI_LIB"
cat >six.json <<'JSON'
{
  "image": {"width": 64, "height": 64},
  "objects": [
    {"name": "px", "type": "cube", "translate": [5, 0, 0], "scale": [2, 2, 2], "material": {"diffuse": [1, 0, 0]}},
    {"name": "nx", "type": "cube", "translate": [-5, 0, 0], "scale": [2, 2, 2], "material": {"diffuse": [0, 1, 0]}},
    {"name": "py", "type": "cube", "translate": [0, 5, 0], "scale": [2, 2, 2], "material": {"diffuse": [0, 0, 1]}},
    {"name": "ny", "type": "cube", "translate": [0, -5, 0], "scale": [2, 2, 2], "material": {"diffuse": [1, 1, 0]}},
    {"name": "pz", "type": "cube", "translate": [0, 0, 5], "scale": [2, 2, 2], "material": {"diffuse": [0, 1, 1]}},
    {"name": "nz", "type": "cube", "translate": [0, 0, -5], "scale": [2, 2, 2], "material": {"diffuse": [1, 0, 1]}},
    {"name": "marker", "type": "cube", "translate": [10, 5, 0], "scale": [0.5, 0.5, 0.5], "material": {"diffuse": [1, 1, 1]}},
    {"name": "probe", "type": "sphere", "scale": [0.5, 0.5, 0.5]}
  ]
}
JSON
texrender six.json --cubemap-at 0,0,0 --size 33 --exclude probe -o cube.exr -d float
iinfo -v cube.exr | grep -q 'textureformat: "CubeFace Environment"' || fail "no envmap attribute"
expected=("1.000000 0.000000 0.000000" "0.000000 1.000000 0.000000" "0.000000 0.000000 1.000000"
          "1.000000 1.000000 0.000000" "0.000000 1.000000 1.000000" "1.000000 0.000000 1.000000")
for f in 0 1 2 3 4 5; do
  got=$(value cube.exr 16 $((f * 33 + 16)) 3)
  [ "$got" = "${expected[$f]}" ] || fail "face $f centre is $got, expected ${expected[$f]}"
done
oiiotool cube.exr --cut 1x1+16+8 --printstats | grep -q "Avg: 1.000000 1.000000 1.000000" ||
  fail "the marker is not at (16, 8) of +X"
# Without --exclude, the probe sphere around the point fills every view.
texrender six.json --cubemap-at 0,0,0 --size 33 -o inside.exr -d float
oiiotool inside.exr --printstats | grep -q "Stats Max: 0.800000 0.800000 0.800000" || fail "the probe was not drawn"
# Six files, read by cubemap2sphere as the one file is.
texrender six.json --cubemap-at 0,0,0 --size 33 --exclude probe -o 'face_%.exr' -d float
for f in +X -X +Y -Y +Z -Z; do [ -f "face_$f.exr" ] || fail "no face_$f.exr"; done
cubemap2sphere cube.exr -o s1.exr --size 64 -d float
cubemap2sphere 'face_%.exr' -o s2.exr --size 64 -d float
idiff_ok s1.exr s2.exr -fail 0
# Mistakes.
expect_exit 2 texrender six.json --cubemap-at 0,0,0 --exclude nosuch -o x.exr
grep -q "nosuch" err.txt || fail "the unknown name is not named"
expect_exit 2 texrender six.json --cubemap-at 0,0 -o x.exr
expect_exit 2 texrender six.json -o 'y_%.exr'
expect_no_file x.exr 'y_%.exr' y_+X.exr
# spheremap --scene: the sphere map a mirror at the point would see, for the
# scene camera's view (from +z here): the centre shows +z (cyan), the texel
# at s = 1/(2 sqrt 2) + 1/2 shows +x (red); the same pixels as cubemap2sphere
# of texrender's cube at the same face size.
spheremap --scene six.json --at 0,0,0 --exclude probe -o probe.exr --size 128 -d float
oiiotool probe.exr --cut 1x1+64+64 --printstats | grep -q "Avg: 0.000000 1.000000 1.000000 1.000000" ||
  fail "the probe's centre is not +z"
oiiotool probe.exr --cut 1x1+109+64 --printstats | grep -q "Avg: 1.000000 0.000000 0.000000 1.000000" ||
  fail "the probe's +x texel is not red"
texrender six.json --cubemap-at 0,0,0 --size 64 --exclude probe -o cube64.exr -d float
cubemap2sphere cube64.exr -o probe2.exr --size 128 -d float --view 0,0,-1
idiff_ok probe.exr probe2.exr -fail 0
grep -q "six.json" <(spheremap --scene six.json --at 0,0,0 --exclude probe -o p3.exr --size 32 --depfile p3.d; cat p3.d) ||
  fail "the depfile does not list the scene"
expect_exit 2 spheremap --scene six.json -o p4.exr
expect_exit 2 spheremap six.json --at 0,0,0 -o p4.exr
expect_no_file p4.exr
# Faces too large for --max-gib are refused before anything is allocated.
expect_exit 2 texrender six.json --cubemap-at 0,0,0 --size 30000 -o huge.exr
grep -q -- "--max-gib" err.txt || fail "no word of the limit: $(cat err.txt)"
expect_no_file huge.exr
