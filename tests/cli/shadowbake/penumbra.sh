# shadowbake --light-radius: an area light's shadow texture has a penumbra
# as wide as the geometry says, centred on the point light's edge; without
# it the edge is sharp. Measured on the row of the floor's shadow texture
# through the occluder's centre (256 texels over the 4-unit floor: 64 a
# unit), from 10% to 90% of the light; a disc light half hidden by a
# straight edge goes from 10% to 90% over 0.687 of its diameter's penumbra
# either side of the middle: 68.7% of the full penumbra width.
#  - A spot light 5 above the floor, radius 0.5, over a 1.5 cube standing
#    on it: the top edge (x = 0.75, height 1.5) casts the edge at x = 0.75
#    x 5 / 3.5 = 1.0714, and a full penumbra of 2 x 0.5 x 1.5 / 3.5 =
#    0.4286 units (27.4 texels; 10-90%: 18.8).
#  - A directional light straight down, radius 5 degrees, over a thin card
#    1.5 above the floor: the edge at x = 0.75, a full penumbra of
#    2 x 1.5 x tan 5 = 0.2625 units (16.8 texels; 10-90%: 11.5).
# Each 10-90% width must be within a quarter of that (16 points of the
# light and the filters make it stepped and a little wider), the edge's 50%
# point within 1.5 texels of the geometric edge with and without the radius,
# and the point light's 10-90% width at most 3 texels.
source "$TEXKIT_CLI_LIB"
cat >scene.json <<'JSON'
{"lights": [{"name": "key", "type": "spot", "position": [0, 5, 0], "direction": [0, -1, 0], "cone": 30, "shadow_bias": 0.005}],
 "objects": [{"name": "floor", "type": "plane", "scale": [4, 1, 4]},
             {"name": "box", "type": "cube", "scale": [1.5, 1.5, 1.5], "translate": [0, 0.75, 0]}]}
JSON
cat >card.json <<'JSON'
{"lights": [{"name": "sun", "type": "directional", "direction": [0, -1, 0], "shadow_bias": 0.005}],
 "objects": [{"name": "floor", "type": "plane", "scale": [4, 1, 4]},
             {"name": "card", "type": "cube", "scale": [1.5, 0.1, 1.5], "translate": [0, 1.5, 0]}]}
JSON
# edge FILE: "X10 X50 X90" where the middle row's light first rises through
# 10%, 50% and 90% right of the centre (texel-centre coordinates, linear
# between texels).
edge() {
  oiiotool "$1" --cut 256x1+0+128 -o "$1.row.exr"
  oiiotool --dumpdata "$1.row.exr" | awk -F'[(), :]+' '
    /Pixel/ { v[$3] = $5 }
    END {
      split("0.1 0.5 0.9", lv, " ")
      for (k = 1; k <= 3; k++) {
        x = -1
        for (i = 129; i < 256 && x < 0; i++)
          if (v[i - 1] < lv[k] && v[i] >= lv[k]) x = i - 1 + (lv[k] - v[i - 1]) / (v[i] - v[i - 1])
        printf "%s%.3f", (k > 1 ? " " : ""), x
      }
      print ""
    }'
}
# check NAME SCENE LIGHT RADIUS EDGE WIDTH: the point light's and the area
# light's edges, EDGE the geometric edge (texel coordinates), WIDTH the
# expected 10-90% width in texels.
check() {
  local name=$1 scene=$2 light=$3 radius=$4 want_edge=$5 want_width=$6
  shadowbake "$scene" --light "$light" --bake-object floor -o "${name}_0.exr" --size 256
  shadowbake "$scene" --light "$light" --bake-object floor -o "${name}_r.exr" --size 256 --light-radius "$radius"
  local a10 a50 a90 b10 b50 b90
  read -r a10 a50 a90 < <(edge "${name}_0.exr")
  read -r b10 b50 b90 < <(edge "${name}_r.exr")
  echo "$name: radius 0: 10% $a10, 50% $a50, 90% $a90; radius $radius: 10% $b10, 50% $b50, 90% $b90 (edge $want_edge, 10-90% width $want_width)"
  for x in "$a10" "$a50" "$a90" "$b10" "$b50" "$b90"; do
    awk -v x="$x" 'BEGIN {exit !(x > 128)}' || fail "$name: no rise of the light right of the centre"
  done
  awk -v a="$a10" -v b="$a90" 'BEGIN {exit !(b - a <= 3)}' ||
    fail "$name: the point light's edge is $(awk -v a="$a10" -v b="$a90" 'BEGIN {print b - a}') texels wide, not at most 3"
  awk -v a="$b10" -v b="$b90" -v w="$want_width" 'BEGIN {exit !(b - a >= 0.75 * w && b - a <= 1.25 * w)}' ||
    fail "$name: --light-radius $radius's penumbra is $(awk -v a="$b10" -v b="$b90" 'BEGIN {print b - a}') texels wide (10-90%), not $want_width within a quarter"
  for x in "$a50" "$b50"; do
    awk -v x="$x" -v e="$want_edge" 'BEGIN {exit !(x - e <= 1.5 && e - x <= 1.5)}' ||
      fail "$name: the edge's middle is at $x, not at the geometric edge $want_edge within 1.5 texels"
  done
}
# Texel coordinate of x: (x + 2) / 4 x 256 - 0.5.
check spot scene.json key 0.5 196.071 18.8
check sun card.json sun 5 175.5 11.5
