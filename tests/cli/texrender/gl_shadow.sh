# texrender's shadow maps against OpenGL's (Mesa's llvmpipe through OSMesa:
# tests/reference/glref.cpp uploads the same shadow-map files as ARB_shadow
# depth textures, GL_LINEAR compare being 2x2 percentage-closer filtering,
# and adds each shadowed light in a pass of its own). A floor, a cube and a
# floating sphere casting shadows from
#   - a directional light with an orthographic map (128 x 128),
#   - a spot light with a perspective map (256 x 256, 104 degrees),
#   - both at once.
# The maps are coarse on purpose: a texel is 2 to 3 pixels on the floor, so
# the stair-steps of the shadows' edges and their one-texel PCF ramps are
# seen. Measured: 50.9, 54.7 and 50.5 dB (llvmpipe, Mesa 22.3); 45 dB is
# asked because a map shifted by half a texel on one side falls to 36-41 dB,
# nearest instead of PCF to 37-41 dB, and a bias without its slope-scaled
# part to 21-28 dB, all of which 30 dB would let through.
# The spot's cone (50 degrees) holds the whole floor, so that no cone edge
# is seen (GL cuts the cone at vertices, texrender at pixels), and every
# receiver is inside its map (outside, texrender lights and GL clamps to the
# map's edge).
source "$TEXKIT_CLI_LIB"
glref=${TEXKIT_GLREF:?}
objects='[{"name": "floor", "type": "plane", "scale": [6, 1, 6], "material": {"diffuse": 0.8}},
  {"name": "cube", "type": "cube", "translate": [-0.9, 0.5, 0.4], "rotate": [0, 30, 0],
   "material": {"diffuse": [0.8, 0.55, 0.3], "shading": "flat"}},
  {"name": "ball", "type": "sphere", "translate": [1.0, 0.9, -0.3], "scale": [1.2, 1.2, 1.2],
   "segments": 48, "material": {"diffuse": [0.35, 0.55, 0.85]}}]'
# The maps, from the lights (the sun's along its direction, (0.8, -2, -0.6)).
cat >sun_map.json <<JSON
{"camera": {"position": [-4.8, 12, 3.6], "look_at": [0, 0, 0], "projection": "orthographic",
            "height": 10, "near": 1, "far": 30},
 "image": {"width": 128, "height": 128}, "objects": $objects}
JSON
cat >spot_map.json <<JSON
{"camera": {"position": [-2.5, 5, 2], "look_at": [0.3, 0, -0.3], "fov": 104, "near": 1, "far": 20},
 "image": {"width": 256, "height": 256}, "objects": $objects}
JSON
texrender sun_map.json -o sun_map.exr --aov depth -d float
texrender spot_map.json -o spot_map.exr --aov depth -d float
sun='{"type": "directional", "direction": [0.8, -2, -0.6], "intensity": 0.6, "shadow": "sun_map.exr"}'
spot='{"type": "spot", "position": [-2.5, 5, 2], "direction": [2.8, -5, -2.3], "cone": 50, "falloff": 2,
       "color": [1, 0.9, 0.7], "intensity": 0.6, "shadow": "spot_map.exr"}'
for s in sun spot both; do
  case $s in
    sun) lights="[$sun]" ;;
    spot) lights="[$spot]" ;;
    both) lights="[$sun, $spot]" ;;
  esac
  cat >"$s.json" <<JSON
{"camera": {"position": [0, 3.2, 4.6], "look_at": [0, 0.4, 0], "fov": 45},
 "image": {"width": 320, "height": 240, "background": [0.2, 0.25, 0.3]},
 "ambient": 0.12, "lights": $lights, "objects": $objects}
JSON
  "$glref" "$s.json" "gl_$s.exr" || fail "glref $s"
  texrender "$s.json" -o "tr_$s.exr" -d float
  psnr_at_least "gl_$s.exr" "tr_$s.exr" 45
done
# The comparison could not pass without shadows: the floor at (220, 126), in
# the shadows of both lights, is ambient only (0.12 x 0.8) on both sides ...
for f in gl_both.exr tr_both.exr; do
  v=$(value "$f" 220 126)
  awk -v v="$v" 'BEGIN {exit !(v > 0.088 && v < 0.104)}' || fail "$f: the floor in both shadows is $v, not 0.096"
done
# ... and texrender without the maps is far from GL with them.
sed 's/, "shadow": "[a-z_]*\.exr"//g' both.json >open.json
texrender open.json -o tr_open.exr -d float
diff=$(oiiotool gl_both.exr tr_open.exr --diff 2>&1 || true)
psnr=$(awk '/Peak SNR/ {print $4}' <<<"$diff")
awk -v p="$psnr" 'BEGIN {exit !(p != "" && p < 30)}' || fail "without shadow maps texrender is still '$psnr' dB from GL's shadows"
exit 0
