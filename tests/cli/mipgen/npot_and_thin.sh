# Non-power-of-two, odd, 1xN and Nx1 images give ROUND_DOWN level sizes, and
# every level stays aligned to the same texture space.
source "$TEXKIT_CLI_LIB"
oiiotool --pattern fill:left=0,0,0:right=1,1,1 37x19 3 -d half -o odd.exr
mipgen odd.exr -o odd.exr.tx --filter triangle --wrap clamp
iinfo -v odd.exr.tx | grep -q "MIP-map levels: 37x19 18x9 9x4 4x2 2x1 1x1" ||
  { iinfo -v odd.exr.tx; fail "odd level sizes"; }
oiiotool --pattern fill:top=0,0,0:bottom=1,1,1 1x40 3 -d uint8 -o tall.png
mipgen tall.png -o tall.tx
iinfo -v tall.tx | grep -q "MIP-map levels: 1x40 1x20 1x10 1x5 1x2 1x1" || { iinfo -v tall.tx; fail "1xN"; }
oiiotool --pattern fill:left=0,0,0:right=1,1,1 9x1 3 -d uint8 -o wide.png
mipgen wide.png -o wide.exr
iinfo -v wide.exr | grep -q "MIP-map levels: 9x1 4x1 2x1 1x1" || { iinfo -v wide.exr; fail "Nx1"; }
# Alignment: a horizontal ramp of s keeps holding s at the centre texels of
# level 1 (a half-texel shift would be off by 0.5/37 = 0.0135).
oiiotool --pattern fill:left=0.0135135:right=0.986486 37x19 1 -d float -o ramp.exr
mipgen ramp.exr -o ramp.tx --filter box --wrap clamp --levels-out 'ramp_%d.exr'
oiiotool --pattern fill:left=0.0277778:right=0.972222 18x9 1 -d float -o ramp_expect.exr
# The clamped border texels differ by the clamp; the interior must agree.
oiiotool ramp_1.exr --cut 16x9+1+0 -o got.exr
oiiotool ramp_expect.exr --cut 16x9+1+0 -o want.exr
idiff_ok got.exr want.exr -fail 0.001
