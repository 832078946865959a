# What mipgen says of inputs that are not what it is asked to make of them
# (issue 21, items 7 and 12a):
#  - a depth shadow map is refused, in one line that says what it is and
#    names shadowbake --kind moments (not --fixnan, which would set its
#    empty texels to depth 0 and shadow everything); a moment map is taken;
#  - --normal-map on a colour photo warns; on a normal map it does not.
source "$TEXKIT_CLI_LIB"
cat >open.json <<JSON
{"lights": [{"name": "key", "type": "directional", "direction": [-1, -2, -1]}],
 "objects": [{"type": "cube", "scale": [0.5, 0.5, 0.5]}]}
JSON
expect_exit 0 shadowbake open.json --light key -o key.exr --size 64 -q
UNWANTED_OUTPUTS=key.tx expect_exit 1 mipgen key.exr -o key.tx
expect_one_line_error mipgen "key.exr: is a depth shadow map"
grep -q "shadowbake --kind moments" err.txt || { cat err.txt; fail "no pointer to shadowbake --kind moments"; }
grep -q "repair them with --fixnan" err.txt && fail "the advice is still --fixnan"
expect_no_file key.tx
expect_exit 0 shadowbake open.json --light key --kind moments -o key_m.exr --size 64 -q
expect_exit 0 mipgen key_m.exr -o key_m.tx --data --filter box
[ ! -s err.txt ] || { cat err.txt; fail "a moment map got a message"; }

oiiotool --pattern fill:topleft=0.9,0.2,0.1:topright=0.1,0.8,0.2:bottomleft=0.2,0.1,0.9:bottomright=0.9,0.9,0.1 64x64 3 \
  -d uint8 -o photo.png
expect_exit 0 mipgen photo.png -o photo.tx --normal-map
[ "$(wc -l <err.txt)" -eq 1 ] || { cat err.txt; fail "not one warning"; }
grep -q "^mipgen: warning: photo.png: does not look like a normal map" err.txt || { cat err.txt; fail "no warning for a photo"; }
expect_exit 0 mipgen photo.png -o photo.tx --normal-map -q
[ ! -s err.txt ] || fail "-q did not silence the warning"
expect_exit 0 bumpnormal --procedural fbm:freq=4:periodic=1 --size 64x64 -o rock_n.png --wrap periodic -q
expect_exit 0 mipgen rock_n.png -o rock_n.tx --normal-map --wrap periodic
[ ! -s err.txt ] || { cat err.txt; fail "a normal map got a warning"; }
exit 0
