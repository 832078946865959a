# cubemap2sphere's contract: usage, help, version; bad values exit 2 and leave
# nothing; a missing or mismatched face, or an input that is not a cube map,
# exits 1 with one line naming the file.
source "$TEXKIT_CLI_LIB"
expect_usage_help_version cubemap2sphere % "says nothing of % patterns"
for f in +X -X +Y -Y +Z -Z; do
  oiiotool --pattern constant:color=0.5,0.5,0.5 16x16 3 -d half -o "face_$f.exr"
done
UNWANTED_OUTPUTS="out.exr out.d"
bad() { expect_usage_error cubemap2sphere "$@"; }
bad 'face_%.exr' -o out.exr --input-layout latlong
bad 'face_%.exr' -o out.exr --input-layout hcross
bad 'face_%.exr' -o out.exr --size 0
bad 'face_%.exr' -o 'face_+Y.exr'
bad 'face_%.exr' -o out.exr --depfile 'face_-Z.exr'
# A missing face: named.
mv face_-Y.exr away.exr
expect_exit 1 cubemap2sphere 'face_%.exr' -o out.exr --depfile out.d
expect_one_line_error cubemap2sphere 'face_-Y.exr'
expect_no_file out.exr out.d
expect_no_temporaries
# A face of another size: named, with the size it should have.
oiiotool --pattern constant:color=0.5,0.5,0.5 8x8 3 -d half -o face_-Y.exr
expect_exit 1 cubemap2sphere 'face_%.exr' -o out.exr
expect_one_line_error cubemap2sphere 'face_-Y.exr'
grep -q "the other faces are 16x16" err.txt || fail "the error does not say the size expected: $(cat err.txt)"
expect_no_file out.exr
# A face that is not square.
oiiotool --pattern constant:color=0.5,0.5,0.5 16x8 3 -d half -o face_-Y.exr
expect_exit 1 cubemap2sphere 'face_%.exr' -o out.exr
grep -q "square" err.txt || fail "no word of square faces"
# An Inf in a face: the face and the pixel are named.
oiiotool --pattern constant:color=0,0,0 1x1 3 --powc -1 -d float -o inf.exr  # 0^-1
oiiotool inf.exr --pattern constant:color=0.5,0.5,0.5 16x16 3 --paste +3+5 -d float -o face_-Y.exr
expect_exit 1 cubemap2sphere 'face_%.exr' -o out.exr
expect_one_line_error cubemap2sphere 'face_-Y.exr'
grep -q "(3, 5)" err.txt || fail "the Inf's pixel is not named: $(cat err.txt)"
# A lat-long map is not a cube map: spheremap takes it.
oiiotool --pattern constant:color=0.5 64x32 3 -d half -o ll.exr
expect_exit 1 cubemap2sphere ll.exr -o out.exr
expect_one_line_error cubemap2sphere ll.exr
grep -q "spheremap" err.txt || fail "no hint at spheremap"
expect_no_file out.exr
# One face of six named alone: the error says how to name all six.
expect_exit 1 cubemap2sphere 'face_+X.exr' -o out.exr
grep -q "face_%.exr" err.txt || fail "no hint at the % pattern: $(cat err.txt)"
# A huge --size is refused before any work.
expect_exit 2 cubemap2sphere 'face_%.exr' -o out.exr --size 16384 --layout cube
grep -q -- "--max-gib" err.txt || fail "no word of --max-gib: $(cat err.txt)"
