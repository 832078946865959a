# Files of the wrong kind are not taken silently (issue 11): a form guessed
# from the shape is named in one warning, louder when the parts the form
# leaves empty hold a picture; a form an attribute gives, or --input-layout,
# gives no warning; a recorded kind that is not an environment is named.
source "$TEXKIT_CLI_LIB"
# A 4:3 photograph and a square fabric tile.
oiiotool --pattern fill:topleft=1,0,0:topright=0,1,0:bottomleft=0,0,1:bottomright=1,1,1 640x480 3 -d uint8 -o photo.png
oiiotool --pattern checker:width=16:height=16 256x256 3 -d uint8 -o fabric.png
one_warning() {  # one_warning FILE TEXT...: stderr is one warning naming FILE, with each TEXT
  local file=$1; shift
  [ "$(wc -l <err.txt)" -eq 1 ] || { cat err.txt; fail "not one line of warning"; }
  grep -q "^spheremap: warning: $file: " err.txt || { cat err.txt; fail "no warning naming $file"; }
  for t in "$@"; do grep -qF -- "$t" err.txt || { cat err.txt; fail "the warning does not say '$t'"; }; done
}
expect_exit 0 spheremap photo.png -o photo_sphere.exr --size 32
one_warning photo.png "a horizontal cross" "4:3" "not empty" "--input-layout"
expect_exit 0 spheremap fabric.png -o fabric_sphere.exr --size 32
one_warning fabric.png "a sphere map" "1:1" "outside the disc are not empty"
# A cross that is one: faces on black, unused cells empty. Guessed, but
# without the louder part.
oiiotool --pattern constant:color=0,0,0 64x48 3 \
  --fill:color=1,0,0 16x16+0+16 --fill:color=0,1,0 16x16+16+16 --fill:color=0,0,1 16x16+32+16 \
  --fill:color=1,1,0 16x16+48+16 --fill:color=0,1,1 16x16+16+0 --fill:color=1,0,1 16x16+16+32 \
  -d half -o cross.exr
expect_exit 0 spheremap cross.exr -o cross_sphere.exr --size 32
one_warning cross.exr "a horizontal cross" "4:3"
! grep -q "not empty" err.txt || fail "a true cross is said to hold a picture"
# Named with --input-layout: no warning. Made by spheremap (texkit:envmap): none.
expect_exit 0 spheremap photo.png -o photo_ll.exr --size 32 --input-layout latlong
[ ! -s err.txt ] || { cat err.txt; fail "a warning although --input-layout names the form"; }
make_sky sky.exr 128
expect_exit 0 spheremap sky.exr -o sky_sphere.exr --size 32 --input-layout latlong
expect_exit 0 spheremap sky_sphere.exr -o sky_again.exr --layout latlong --size 32
[ ! -s err.txt ] || { cat err.txt; fail "a warning on spheremap's own sphere map"; }
# An attribute that contradicts --input-layout, and a recorded kind that is
# not an environment (a bumpnormal normal map).
expect_exit 0 spheremap sky_sphere.exr -o x.exr --input-layout latlong --size 32
one_warning sky_sphere.exr "texkit:envmap=sphere" "a lat-long map"
expect_exit 0 bumpnormal --procedural fbm:freq=4 --size 64x64 -o rock_n.png -q
expect_exit 0 spheremap rock_n.png -o rock_sphere.exr --size 32
one_warning rock_n.png "a normal map" "texkit:kind=normal" "an environment map"
# -q silences them.
expect_exit 0 spheremap photo.png -o photo_q.exr --size 32 -q
[ ! -s err.txt ] || fail "-q printed a warning"
# cubemap2sphere: a square tile is not a cube map, and the error says why.
expect_exit 1 cubemap2sphere fabric.png -o out.exr --size 32
expect_one_line_error cubemap2sphere fabric.png
grep -qF "1:1" err.txt || fail "the error does not say what the shape suggested"
