# texrender reads every map shadowbake makes.
#  - A point light's six-face map shadows every direction: a light at the
#    centre of a room of six walls, six small blocks around it on the axes;
#    each wall, seen from outside (the walls are planes facing the light),
#    has the block's shadow at its centre and is lit towards its corners
#    (directions near the faces' edges and corners).
#  - No acne, no detached shadows: a floor under a low sun is exactly as lit
#    as without the map wherever the caster's shadow is not, and the shadow
#    of a box standing on the floor starts at the box.
#  - Moment maps (EVSM), pyramided by mipgen, shadow like the depth map.
source "$TEXKIT_CLI_LIB"
walls='{"type": "plane", "scale": [4, 1, 4], "translate": [0, -2, 0]},
 {"type": "plane", "scale": [4, 1, 4], "rotate": [180, 0, 0], "translate": [0, 2, 0]},
 {"type": "plane", "scale": [4, 1, 4], "rotate": [0, 0, -90], "translate": [-2, 0, 0]},
 {"type": "plane", "scale": [4, 1, 4], "rotate": [0, 0, 90], "translate": [2, 0, 0]},
 {"type": "plane", "scale": [4, 1, 4], "rotate": [90, 0, 0], "translate": [0, 0, -2]},
 {"type": "plane", "scale": [4, 1, 4], "rotate": [-90, 0, 0], "translate": [0, 0, 2]}'
blocks='{"type": "cube", "scale": [0.3, 0.3, 0.3], "translate": [0.6, 0, 0]},
 {"type": "cube", "scale": [0.3, 0.3, 0.3], "translate": [-0.6, 0, 0]},
 {"type": "cube", "scale": [0.3, 0.3, 0.3], "translate": [0, 0.6, 0]},
 {"type": "cube", "scale": [0.3, 0.3, 0.3], "translate": [0, -0.6, 0]},
 {"type": "cube", "scale": [0.3, 0.3, 0.3], "translate": [0, 0, 0.6]},
 {"type": "cube", "scale": [0.3, 0.3, 0.3], "translate": [0, 0, -0.6]}'
cat >room.json <<JSON
{"lights": [{"name": "bulb", "type": "point", "position": [0, 0, 0]}], "objects": [$walls, $blocks]}
JSON
shadowbake room.json --light bulb -o bulb.exr --size 256
for axis in "+x 1,0,0 0,1,0" "-x -1,0,0 0,1,0" "+y 0,1,0 0,0,1" "-y 0,-1,0 0,0,1" "+z 0,0,1 0,1,0" "-z 0,0,-1 0,1,0"; do
  read -r name dir up <<<"$axis"
  pos=$(awk -v d="$dir" 'BEGIN {split(d, a, ","); printf "%g, %g, %g", 6 * a[1], 6 * a[2], 6 * a[3]}')
  # The wall on this side, seen from outside; the blocks are behind it.
  cat >"view$name.json" <<JSON
{"camera": {"position": [$pos], "look_at": [0, 0, 0], "up": [$up], "projection": "orthographic",
            "height": 4, "near": 0.5, "far": 7.99},
 "image": {"width": 64, "height": 64}, "ambient": 0.1,
 "lights": [{"name": "bulb", "type": "point", "position": [0, 0, 0], "shadow": "bulb.exr"}],
 "objects": [$walls, $blocks]}
JSON
  texrender "view$name.json" -o "wall$name.exr" -d float
  centre=$(value "wall$name.exr" 32 32)
  corner=$(value "wall$name.exr" 4 4)
  # ambient 0.1 x 0.8 = 0.08 in the shadow; lit, 0.08 + 0.8 cos(angle to the light).
  awk -v v="$centre" 'BEGIN {exit !(v > 0.079 && v < 0.081)}' || fail "the $name wall's centre is $centre, not in the block's shadow (0.08)"
  awk -v v="$corner" 'BEGIN {exit !(v > 0.3)}' || fail "the $name wall's corner is $corner, not lit"
done
echo "six walls: shadowed at their centres, lit at their corners"
# The same six faces as six % files shadow the same.
shadowbake room.json --light bulb -o 'bulb_%.exr' --size 256
sed 's/"shadow": "bulb.exr"/"shadow": "bulb_%.exr"/' "view+x.json" >pattern.json
texrender pattern.json -o wall_pattern.exr -d float
idiff -fail 0 "wall+x.exr" wall_pattern.exr >/dev/null || fail "six % files shadow differently from six subimages"
# A depth map is a light's shadow, not a material's shadow texture.
sed 's/"objects": \[{"type": "plane", "scale": \[4, 1, 4\], "translate": \[0, -2, 0\]}/"objects": [{"type": "plane", "scale": [4, 1, 4], "translate": [0, -2, 0], "material": {"shadow_texture": "bulb.exr", "shadow_light": "bulb"}}/' "view+x.json" >wrong.json
grep -q shadow_texture wrong.json || fail "sed did not add the shadow texture"
expect_exit 1 texrender wrong.json -o wrong.exr
expect_one_line_error texrender "not a shadow texture"
expect_no_file wrong.exr

# No acne: the floor under a sun 70 degrees from the vertical is lit as it
# is without the map, wherever the box's shadow is not; and the box's
# shadow reaches its foot.
cat >sun.json <<'JSON'
{"camera": {"position": [0, 10, 0], "look_at": [0, 0, 0], "up": [0, 0, -1], "projection": "orthographic",
            "height": 8},
 "image": {"width": 160, "height": 160}, "ambient": 0.1,
 "lights": [{"name": "sun", "type": "directional", "direction": [0.9396926, -0.3420201, 0], "shadow": "sun.exr"}],
 "objects": [{"type": "plane", "scale": [8, 1, 8]},
             {"type": "cube", "translate": [-1.5, 0.5, 0]}]}
JSON
sed 's/, "shadow": "sun.exr"//' sun.json >open.json
shadowbake open.json --light sun -o sun.exr --size 1024
texrender sun.json -o lit.exr -d float
texrender open.json -o open.exr -d float
# x < -2.1 (columns 0..37) is before the box: not in any shadow.
oiiotool lit.exr --cut 36x160+0+0 -o lit_part.exr
oiiotool open.exr --cut 36x160+0+0 -o open_part.exr
idiff -fail 0 lit_part.exr open_part.exr >idiff.txt 2>&1 || { cat idiff.txt; fail "shadow acne on the lit floor"; }
# The box (x in [-2, -1], pixels 40 to 59: a pixel is 0.05) casts a
# shadow 1 / tan(20) = 2.75 long: from x = -1 to 1.75. The floor half a
# pixel past the box's foot (pixel 60, x = -0.975) is in it. (Pixel 101,
# x = 1.075, was tested as "one pixel past the foot": a shadow detached by
# 0.95 passed.) A shadow detached by a bias of 2 (0.95 along the floor)
# fails the check.
attached() { # attached IMAGE: the floor at pixel 60 of row 80 is in the shadow
  local v
  v=$(value "$1" 60 80)
  awk -v v="$v" 'BEGIN {exit !(v > 0.079 && v < 0.081)}'
}
attached lit.exr || fail "the floor just past the box is $(value lit.exr 60 80): the shadow has detached"
sed 's/"shadow": "sun.exr"}/"shadow": "sun.exr", "shadow_bias": 2.0}/' sun.json >detached.json
grep -q '"shadow_bias": 2.0' detached.json || fail "sed did not add the bias"
texrender detached.json -o detached.exr -d float
! attached detached.exr || fail "a shadow detached by 0.95 passes the check"
v=$(value lit.exr 113 80)
awk -v v="$v" 'BEGIN {exit !(v > 0.079 && v < 0.081)}' || fail "the floor at x = 1.7 is $v, not in the shadow"
v=$(value lit.exr 116 80)
awk -v v="$v" 'BEGIN {exit !(v > 0.3)}' || fail "the floor at x = 1.85 is $v, not lit past the shadow's end"
# Those two pixels let the shadow's end lie anywhere between x = 1.675 and
# 1.825 (1.5 pixels either way). Where it is: the row profile of the same
# scene at 8 x 8 samples a pixel, over x = 1 .. 2.55 (pixels 100 to 130),
# on the rows through the box's middle (76 to 84): the end is at x = 1 +
# 0.05 x (the pixels' shadowed fractions summed), (lit - v) / (lit - 0.08)
# each, lit = 0.08 + 0.8 cos 70 = 0.353616. The box's top edge (x = -1,
# height 1) ends it at -1 + 1 / tan 20 = 1.74748; measured 1.7400 (the
# bias and the map's texels: 0.15 pixel short). Each row's end must be
# within 0.02 (0.4 pixel) of it, and the edge sharp: pixel 113 in shadow,
# 115 lit (the end is in pixel 114).
sed 's/"height": 160}/"height": 160, "samples": 8}/' sun.json >sun_ss.json
grep -q '"samples": 8' sun_ss.json || fail "sed did not add the samples"
texrender sun_ss.json -o lit_ss.exr -d float
oiiotool lit_ss.exr --cut 31x9+100+76 -o end_rows.exr
oiiotool --dumpdata end_rows.exr | awk -F'[(), :]+' -v lit=0.353616 -v want=1.74748 '
  /Pixel/ { x = $3 + 100; r = $4 + 76  # (the cut starts at 0, 0)
            s[r] += (lit - $5) / (lit - 0.08); n[r]++
            if (x == 113 && ($5 < 0.079 || $5 > 0.081)) bad = bad " pixel 113 of row " r " is " $5 " (not in shadow);"
            if (x == 115 && ($5 < lit - 0.001 || $5 > lit + 0.001)) bad = bad " pixel 115 of row " r " is " $5 " (not lit);" }
  END {
    for (r = 76; r <= 84; r++) {
      if (n[r] != 31) { print "row " r " has " n[r] " pixels, not 31"; exit 1 }
      x = 1 + 0.05 * s[r]
      printf "row %d: the shadow ends at x = %.4f (%.4f)\n", r, x, want
      if (x - want > 0.02 || want - x > 0.02) bad = bad sprintf(" row %d ends at %.4f;", r, x)
    }
    if (bad != "") { print "the shadow'"'"'s end is not at x = " want " within 0.02:" bad; exit 1 }
  }' >end.txt || { cat end.txt; fail "the shadow's end is misplaced or not sharp"; }
cat end.txt

# Moments: the same shadow from an EVSM map pyramided by mipgen.
shadowbake open.json --light sun --kind moments -o sun_m.exr --size 1024
iinfo -v sun_m.exr | grep -q 'texkit:shadow: "evsm near=' || fail "no texkit:shadow on the moment map"
mipgen sun_m.exr -o sun_m.tx --data --wrap clamp --filter box
iinfo -v sun_m.tx | grep -q 'texkit:shadow=evsm near=' || fail "mipgen dropped texkit:shadow (TIFF: in ImageDescription)"
iinfo -v sun_m.tx | grep -qi 'worldtoscreen' || fail "mipgen dropped worldtoscreen"
sed 's/"shadow": "sun.exr"/"shadow": "sun_m.tx"/' sun.json >moments.json
texrender moments.json -o moments.exr -d float
psnr_at_least lit.exr moments.exr 30
v=$(value moments.exr 108 80)
awk -v v="$v" 'BEGIN {exit !(v > 0.079 && v < 0.082)}' || fail "the moment map's shadow at x = 1.45 is $v"
