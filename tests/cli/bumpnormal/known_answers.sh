# Known answers: a flat height gives (0,0,1) = (128,128,255) everywhere; a
# ramp gives one normal tilted by atan(slope) away from the rise; the
# derivatives are per texture unit, the same at every resolution.
source "$TEXKIT_CLI_LIB"
oiiotool --pattern constant:color=0.4 64x32 1 -d uint8 -o flat.png
bumpnormal flat.png -o flat_n.png
oiiotool flat_n.png --printstats | grep -q "Constant Color: 128.00 128.00 255.00 (of 255)" ||
  { oiiotool flat_n.png --printstats; fail "flat height is not (128,128,255)"; }
for w in 32 512; do
  # h = s at texel centres: 0.5/w .. 1-0.5/w across the image.
  oiiotool --pattern fill:left=$(echo "0.5/$w" | bc -l):right=$(echo "1-0.5/$w" | bc -l) ${w}x8 1 -d float -o ramp$w.exr
  bumpnormal ramp$w.exr -o n$w.exr -d float --scale 0.5 --kind normal
  # Interior columns (the clamped edge columns are one-sided): N = (-0.5, 0, 1)/|.|
  # 0.5 + 0.5 * (-0.5 / sqrt(1.25)) = 0.276393; 0.5 + 0.5 / sqrt(1.25) = 0.947214.
  # (The float32 ramp itself is off by ~1e-7 a texel: 1e-5 after the derivative.)
  oiiotool n$w.exr --cut $((w-2))x8+1+0 -o inner$w.exr
  oiiotool --pattern constant:color=0.2763932,0.5,0.9472136 $((w-2))x8 3 -d float -o want$w.exr
  idiff_ok inner$w.exr want$w.exr -fail 0.00003
  bumpnormal ramp$w.exr -o sl$w.exr --kind slopes --scale 0.5
  # b1 = 0.5, b2 = 0, b3 = 0.25, b4 = b5 = 0.
  oiiotool sl$w.exr --cut $((w-2))x8+1+0 --ch 1,2,3,4,5 -o slopes_inner$w.exr
  oiiotool --pattern constant:color=0.5,0,0.25,0,0 $((w-2))x8 5 -d float -o slopes_want$w.exr
  idiff_ok slopes_inner$w.exr slopes_want$w.exr -fail 0.00003
done
# Exercise 12.3's height b(s,t) = sin(5s)/5: slope cos(5s), from 1 down to -1 at s = pi/5.
bumpnormal --procedural sine --size 256x4 -o sine.exr --kind slopes
oiiotool sine.exr --printstats | grep -q "Stats Max: 0.2[0-9]* 0.99" || { oiiotool sine.exr --printstats; fail "sine slopes"; }
oiiotool sine.exr --printstats | grep -q "Stats Min: -0.19[0-9]* -0.99" || { oiiotool sine.exr --printstats; fail "sine slopes min"; }
# --invert flips the tilt; --directx flips green.
oiiotool --pattern fill:top=1:bottom=0 8x64 1 -d float -o up.exr
bumpnormal up.exr -o up_gl.exr -d float
bumpnormal up.exr -o up_dx.exr -d float --directx
bumpnormal up.exr -o up_inv.exr -d float --invert
oiiotool up_gl.exr --cut 8x60+0+2 --printstats | grep -q "Stats Max: 0.500000 0.[0-4]" || fail "a rise in t tilts -y"
oiiotool up_dx.exr --cut 8x60+0+2 --printstats | grep -q "Stats Max: 0.500000 0.[5-9]" || fail "--directx"
oiiotool up_inv.exr --cut 8x60+0+2 --printstats | grep -q "Stats Max: 0.500000 0.[5-9]" || fail "--invert"
