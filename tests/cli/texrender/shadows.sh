# Shadow maps on lights: a depth render from the light (texrender --aov
# depth writes depth along the view axis with worldtocamera and
# worldtoscreen, textureformat "Shadow", which is DESIGN.md's shadow map) is
# read back as the light's shadow. Light along (1, -1, 0) over a unit cube
# resting at y = 0.5 .. 1.5: its shadow on the floor covers x in [0, 2].
# Seen from straight above, the floor at x = 1.25 is in shadow (ambient
# only: 0.1 x 0.8 = 0.08) and at x = -1.25 it is lit (0.08 + 0.8 cos 45).
source "$TEXKIT_CLI_LIB"
objects='[{"type": "plane", "scale": [10, 1, 10]}, {"type": "cube", "translate": [0, 1, 0]}]'
cat >light.json <<JSON
{"camera": {"position": [-8, 8, 0], "look_at": [0, 0, 0], "projection": "orthographic",
            "height": 8, "near": 1, "far": 30},
 "image": {"width": 256, "height": 256}, "objects": $objects}
JSON
texrender light.json -o shadow.exr --aov depth -d float
iinfo -v shadow.exr | grep -q 'textureformat: "Shadow"' || fail "no textureformat Shadow"
cat >top.json <<JSON
{"camera": {"position": [0, 8, 0], "look_at": [0, 0, 0], "up": [0, 0, -1],
            "projection": "orthographic", "height": 6},
 "image": {"width": 120, "height": 120}, "ambient": 0.1,
 "lights": [{"type": "directional", "direction": [1, -1, 0], "shadow": "shadow.exr"}],
 "objects": $objects}
JSON
texrender top.json -o top.exr -d float
shadowed=$(value top.exr 85 60)
lit=$(value top.exr 35 60)
awk -v v="$shadowed" 'BEGIN {exit !(v > 0.079 && v < 0.081)}' || fail "x = 1.25 is $shadowed, not in shadow (0.08)"
awk -v v="$lit" 'BEGIN {exit !(v > 0.64 && v < 0.65)}' || fail "x = -1.25 is $lit, not lit (0.646)"
# Without the shadow map both are lit.
sed 's/, "shadow": "shadow.exr"//' top.json >noshadow.json
texrender noshadow.json -o open.exr -d float
v=$(value open.exr 85 60)
awk -v v="$v" 'BEGIN {exit !(v > 0.64 && v < 0.65)}' || fail "without a shadow map x = 1.25 is $v"
# A file that is not a shadow map: one line naming the JSON path.
oiiotool --pattern constant:color=1 8x8 1 -d float -o plain.exr
sed 's/shadow.exr/plain.exr/' top.json >plain.json
expect_exit 1 texrender plain.json -o out.exr
expect_one_line_error texrender "lights[0].shadow"
expect_no_file out.exr
