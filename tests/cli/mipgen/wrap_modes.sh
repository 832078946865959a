# Wrap modes are honoured while filtering and recorded in "wrapmodes"; a
# periodic texture stays tileable at every level.
source "$TEXKIT_CLI_LIB"
oiiotool --pattern noise:type=uniform:seed=3 64x64 3 -d float -o noise.exr
for w in black clamp periodic mirror; do
  mipgen noise.exr -o $w.exr --wrap $w
  iinfo -v $w.exr | grep -q "wrapmodes: \"$w,$w\"" || fail "wrapmodes for $w"
done
mipgen noise.exr -o mixed.exr --swrap periodic --twrap clamp
iinfo -v mixed.exr | grep -q 'wrapmodes: "periodic,clamp"' || fail "per-axis wrap"
# Tileable: shifting the source by 16 texels (with wrap-around) shifts level 2
# by exactly 4 texels. oiiotool --cshift does the circular shift.
oiiotool noise.exr --cshift +16+16 -o shifted.exr
mipgen shifted.exr -o shifted.tx --wrap periodic --filter lanczos3 -d float --levels-out 'sh_%d.exr'
mipgen noise.exr -o plain.tx --wrap periodic --filter lanczos3 -d float --levels-out 'pl_%d.exr'
oiiotool pl_2.exr --cshift +4+4 -o pl_2_shifted.exr
idiff_ok sh_2.exr pl_2_shifted.exr -fail 0.00001
# Black and periodic borders really differ.
oiiotool black.exr --selectmip 1 -o b1.exr
oiiotool periodic.exr --selectmip 1 -o p1.exr
if idiff -fail 0.01 b1.exr p1.exr >/dev/null 2>&1; then fail "black and periodic level 1 are the same"; fi
