# What maketx and nvtt users reach for (issue 25): maketx's detections, each
# on the case it must catch and the near miss it must not, said with -v and
# recorded for -u; alpha that keeps its coverage (--alpha-coverage, nvtt's
# after Castano 2010); and the artist's own levels (--mipimage).
source "$TEXKIT_CLI_LIB"
detected() { iinfo -v "$1" | grep -o 'texkit:detected=[a-z,]*' || true; }

# --constant-color-detect: one colour becomes a texture of the tile's size.
oiiotool --pattern constant:color=0.3,0.5,0.7 256x256 3 -d uint8 -o const.png
oiiotool const.png --fill:color=0.3,0.5,0.705 1x1+10+10 -d uint8 -o near_const.png
mipgen const.png -o c.tx --constant-color-detect -v 2>err.txt
grep -q "one colour everywhere" err.txt || { cat err.txt; fail "-v did not say the colour is constant"; }
[ "$(iinfo c.tx | grep -c '64 x   64')" -eq 1 ] || { iinfo c.tx; fail "a constant texture is not 64x64"; }
[ "$(detected c.tx)" = "texkit:detected=constant" ] || fail "c.tx records '$(detected c.tx)'"
oiiotool c.tx --cut 1x1+0+0 -o c_texel.png
oiiotool const.png --cut 1x1+0+0 -o const_texel.png
idiff_ok const_texel.png c_texel.png -fail 0
mipgen near_const.png -o nc.tx --constant-color-detect
[ "$(iinfo nc.tx | grep -c '256 x  256')" -eq 1 ] || fail "one texel off the colour was taken for constant"
[ -z "$(detected nc.tx)" ] || fail "nc.tx records a detection"

# --monochrome-detect: R = G = B becomes one channel; G off by one code does not.
oiiotool --pattern noise:type=uniform:min=0:max=1:mono=1:seed=2 128x128 3 -d uint8 -o mono.png
oiiotool mono.png --fill:color=0.2,0.2039,0.2 1x1+5+7 -d uint8 -o near_mono.png
[ "$(value near_mono.png 5 7 3)" != "$(value mono.png 5 7 3)" ] || fail "the near miss is not one"
mipgen mono.png -o m.tx --monochrome-detect -v 2>err.txt
grep -q "monochrome" err.txt || { cat err.txt; fail "-v did not say monochrome"; }
[ "$(iinfo -v m.tx | grep -c 'channel list: Y$')" -eq 1 ] || fail "a monochrome texture is not one channel"
oiiotool mono.png --ch R -o mono_r.tif
oiiotool m.tx --chnames R -o m0.tif
idiff_ok mono_r.tif m0.tif -fail 0
mipgen near_mono.png -o nm.tx --monochrome-detect
[ "$(iinfo -v nm.tx | grep -c 'channel list: R, G, B$')" -eq 1 ] || fail "G off by one code was taken for monochrome"
# --opaque-detect: alpha 1 everywhere is dropped; one texel at 254 keeps it.
oiiotool mono.png --ch R,G,B,A=1.0 -d uint8 -o opaque.png
oiiotool opaque.png --fill:color=0.2,0.2,0.2,0.99608 1x1+3+3 -d uint8 -o near_opaque.png
mipgen opaque.png -o o.tx --opaque-detect -v 2>err.txt
grep -q "opaque" err.txt || { cat err.txt; fail "-v did not say opaque"; }
[ "$(iinfo -v o.tx | grep -c 'channel list: R, G, B$')" -eq 1 ] || fail "an opaque texture kept its alpha"
mipgen near_opaque.png -o no.tx --opaque-detect
[ "$(iinfo -v no.tx | grep -c 'channel list: R, G, B, A$')" -eq 1 ] || fail "alpha 254 was taken for opaque"
# Off by default, as in maketx; and -u sees the flags: an asset made
# without them is out of date with them.
mipgen opaque.png -o d.tx
[ "$(iinfo -v d.tx | grep -c 'channel list: R, G, B, A$')" -eq 1 ] || fail "a detection ran unasked"
mipgen opaque.png -o d.tx --opaque-detect -u -v 2>err.txt
grep -q "up to date" err.txt && fail "-u kept an asset made without --opaque-detect"
mipgen opaque.png -o d.tx --opaque-detect -u -v 2>err.txt
grep -q "up to date" err.txt || { cat err.txt; fail "-u remade an asset made with the same detection"; }

# --alpha-coverage: a leaf mask's coverage at 0.5 stays level 0's, within
# 1%, at every level of 64 texels or more; without it, it drifts (at 0.5
# the leaves thin out, at 0.3 they thicken).
oiiotool --pattern noise:type=uniform:min=0:max=1:mono=1:seed=7 256x256 1 --blur 7x7 --subc 0.5 --mulc 12 \
  --addc 0.35 --clamp:min=0:max=1 -o mask.exr
oiiotool --pattern constant:color=0.2,0.5,0.1 256x256 3 mask.exr --chappend --chnames R,G,B,A -d uint8 -o leaf.png
coverage() {  # coverage FILE LEVEL CUTOFF: the share of texels with alpha above CUTOFF
  oiiotool "$1" --selectmip "$2" --ch A --subc "$3" --clamp:min=0 --mulc 1e9 --clamp:max=1 --printstats |
    awk '/Stats Avg/ {print $3}'
}
for cut in 0.5 0.3; do
  mipgen leaf.png -o cov.tx --alpha-coverage "$cut"
  mipgen leaf.png -o plain.tx
  c0=$(coverage cov.tx 0 "$cut")
  for k in 1 2 3 4 5; do
    ck=$(coverage cov.tx $k "$cut")
    awk -v a="$c0" -v b="$ck" 'BEGIN {exit !(b - a < 0.01 && a - b < 0.01)}' ||
      fail "--alpha-coverage $cut: level $k covers $ck, level 0 $c0"
  done
  echo "cut-off $cut: level 0 covers $c0; without the option level 4 covers $(coverage plain.tx 4 "$cut"), with it $(coverage cov.tx 4 "$cut")"
done
p4=$(coverage plain.tx 4 0.3)
awk -v a="$c0" -v b="$p4" 'BEGIN {exit !(a - b > 0.1 || b - a > 0.1)}' ||
  fail "without --alpha-coverage level 4 keeps its coverage: the check cannot fail"
# The colour under the scaled alpha stays the same (premultiplied follows alpha).
# (Float OpenEXR, whose colour is premultiplied by convention.)
mipgen leaf.png -o cov.exr --alpha-coverage 0.5 -d float
mipgen leaf.png -o plain.exr -d float
oiiotool cov.exr --selectmip 3 --unpremult --ch R,G,B -o cov_rgb.exr
oiiotool plain.exr --selectmip 3 --unpremult --ch R,G,B -o plain_rgb.exr
idiff_ok plain_rgb.exr cov_rgb.exr -fail 1e-5
# Without alpha it changes nothing: said, and not recorded as done.
mipgen mono.png -o noalpha.tx --alpha-coverage 0.5 2>err.txt
grep -q "has no alpha channel" err.txt || { cat err.txt; fail "--alpha-coverage without alpha was not said"; }
iinfo -v noalpha.tx | grep -q "texkit:alphacoverage" && fail "noalpha.tx records an alpha coverage"
expect_exit 2 mipgen leaf.png -o bad.tx --alpha-coverage 1.5
expect_one_line_error mipgen --alpha-coverage

# --mipimage: the artist's level 1 replaces the filtered one, and level 2 on
# are made from it.
oiiotool --pattern constant:color=1,0,0 128x128 3 -d uint8 -o red.png
oiiotool --pattern constant:color=0,0,1 64x64 3 -d uint8 -o blue64.png
mipgen red.png -o mi.tx --mipimage blue64.png --depfile mi.d
[ "$(value mi.tx 0 0 3)" = "$(value red.png 0 0 3)" ] || fail "level 0 is not the source"
oiiotool mi.tx --selectmip 1 -o l1.tif
idiff_ok blue64.png l1.tif -fail 0
oiiotool mi.tx --selectmip 3 --cut 1x1+0+0 -o l3.tif
oiiotool blue64.png --cut 1x1+0+0 -o blue_texel.tif
idiff_ok blue_texel.tif l3.tif -fail 0
grep -q blue64.png mi.d || { cat mi.d; fail "the depfile misses the --mipimage"; }
# It is an input: -u sees its pixels, and it is never overwritten.
mipgen red.png -o mi.tx --mipimage blue64.png -u -v 2>err.txt
grep -q "up to date" err.txt || { cat err.txt; fail "-u remade an up-to-date texture"; }
oiiotool --pattern constant:color=0,1,0 64x64 3 -d uint8 -o blue64.png
mipgen red.png -o mi.tx --mipimage blue64.png -u -v 2>err.txt
grep -q "up to date" err.txt && fail "-u kept a texture whose --mipimage changed"
oiiotool --pattern constant:color=0,0,1 32x32 3 -d uint8 -o small.png
expect_exit 1 mipgen red.png -o wrong.tx --mipimage small.png
expect_one_line_error mipgen small.png
expect_no_file wrong.tx
expect_no_temporaries
cp blue64.png blue64.tx
expect_exit 2 mipgen red.png -o blue64.tx --mipimage blue64.tx
expect_one_line_error mipgen blue64.tx
