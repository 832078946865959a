# A new user's `bumpnormal photo.jpg -o n.png` gave rainbow noise with no
# word: at --scale 1 a photo's heights, changing by much of their range
# between neighbours, are slopes of hundreds. A normal map whose median
# normal leans past 75 degrees warns with the scale that makes it 45; a
# gentle one says nothing.
source "$TEXKIT_CLI_LIB"
expect_exit 0 bumpnormal --procedural fbm:freq=8:periodic=1 --size 128x128 -o steep.png --wrap periodic
[ "$(wc -l <err.txt)" -eq 1 ] || { cat err.txt; fail "not one warning line"; }
grep -qE "^bumpnormal: warning: steep.png: half the normals lean more than 75 degrees \(a median slope of [0-9.]+ at --scale 1\): the map is mostly edges; --scale 0?\.[0-9]+ gives a median of 45 degrees$" err.txt ||
  { cat err.txt; fail "the warning does not say the median slope and the scale to use"; }
[ -s steep.png ] || fail "the map was not written"
# The scale it gives makes the median 45 degrees: no warning then.
scale=$(sed -E 's/.*; --scale ([0-9.e+-]+) gives.*/\1/' err.txt)
expect_exit 0 bumpnormal --procedural fbm:freq=8:periodic=1 --size 128x128 -o gentle.png --wrap periodic --scale "$scale"
[ ! -s err.txt ] || { cat err.txt; fail "--scale $scale still warns"; }
expect_exit 0 bumpnormal --procedural fbm:freq=8:periodic=1 --size 128x128 -o steep.png --wrap periodic -q
[ ! -s err.txt ] || { cat err.txt; fail "-q does not silence it"; }
# Slopes and heights are not normals: no warning.
expect_exit 0 bumpnormal --procedural fbm:freq=8:periodic=1 --size 128x128 -o s.exr --wrap periodic --kind slopes
[ ! -s err.txt ] || { cat err.txt; fail "slopes warn"; }
echo "steep_warning: a normal map of mostly edges says the scale to use"
