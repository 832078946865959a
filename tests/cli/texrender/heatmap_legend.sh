# The miplevel heat map (issue 11): a legend along the bottom left (each
# level's colour, 0 to 7+, and the grey of surfaces without a colour
# texture), and such surfaces shown grey, not as level 0: -2 in the float
# AOV, -1 where nothing is drawn.
source "$TEXKIT_CLI_LIB"
make_checker checker.png 256
expect_exit 0 mipgen checker.png -o checker.tx --wrap periodic -q
cat >scene.json <<'JSON'
{"camera": {"position": [0, 1, 3], "look_at": [0, 0, -5], "fov": 50},
 "image": {"width": 320, "height": 240},
 "objects": [{"type": "plane", "scale": [40, 1, 40], "repeat": [20, 20],
              "material": {"texture": "checker.tx", "mode": "replace"}},
             {"type": "sphere", "translate": [1.2, 0.6, 0], "scale": [0.5, 0.5, 0.5]}]}
JSON
expect_exit 0 texrender scene.json -o levels.png --aov miplevel
expect_exit 0 texrender scene.json -o levels.exr --aov miplevel -d float
px() { oiiotool "$1" --cut "1x1+$2+$3" -d uint8 -o px.png && oiiotool --dumpdata px.png | awk '/Pixel/ {printf "%s %s %s", $4, $5, $6}'; }
pxf() { oiiotool "$1" --cut "1x1+$2+$3" -o pxf.exr && oiiotool --dumpdata pxf.exr | awk '/Pixel/ {print $4}'; }
# The legend: 240 rows, so glyph pixels of 2, swatches of 14 every 16
# pixels from x = 2, on a band of 18 rows at the bottom; each swatch's
# corner is its colour (sRGB codes of the linear colours; 0.5 -> 188, 0.3 -> 149).
want=("0 0 255" "0 255 255" "0 255 0" "255 255 0" "255 188 0" "255 0 0" "255 0 255" "255 255 255" "149 149 149")
for k in 0 1 2 3 4 5 6 7 8; do
  got=$(px levels.png $((2 + 16 * k + 1)) $((240 - 18 + 3)))
  [ "$got" = "${want[$k]}" ] || fail "legend swatch $k is '$got', not '${want[$k]}'"
done
# A digit is drawn in each swatch (its middle row of glyph pixels differs
# from the swatch colour somewhere).
k0=$(oiiotool levels.png --cut 14x14+2+224 --printstats | awk '/Stats StdDev:/ {print $3 + $4 + $5}')
awk -v s="$k0" 'BEGIN {exit !(s > 0)}' || fail "swatch 0 holds no number"
# The untextured sphere: -2 in the float AOV, grey in the picture; the sky: -1, black.
sx=263 sy=121
v=$(pxf levels.exr $sx $sy); [ "$v" = "-2.000000000" ] || fail "the untextured sphere's level is $v, not -2"
[ "$(px levels.png $sx $sy)" = "149 149 149" ] || fail "the untextured sphere is not grey: $(px levels.png $sx $sy)"
v=$(pxf levels.exr 160 5); [ "$v" = "-1.000000000" ] || fail "the sky's level is $v, not -1"
[ "$(px levels.png 160 5)" = "0 0 0" ] || fail "the sky is not black"
# The plane near the camera is level 0-ish, not grey.
[ "$(px levels.png 160 200)" != "149 149 149" ] || fail "the textured plane is grey"
