# A material's alpha_test (issue 25): a fragment whose texture alpha is not
# above the cut-off is not drawn, neither its colour nor its depth, so the
# surface behind shows through a cut-out quad; an opaque texel is drawn as
# without the test.
source "$TEXKIT_CLI_LIB"
# Left half opaque white, right half alpha 0.2.
oiiotool --pattern constant:color=1,1,1,1 32x64 4 --pattern constant:color=0.2,0.2,0.2,0.2 32x64 4 --mosaic 2x1 \
  -d uint8 -o cut.png
mipgen cut.png -o cut.tx --wrap clamp --filter box
scene() {  # scene FILE ALPHA_TEST: the quad at z = 0 before a red wall at z = -2
  cat >"$1" <<JSON
{"camera": {"position": [0, 0, 3], "look_at": [0, 0, 0], "fov": 40},
 "image": {"width": 64, "height": 64, "background": [0, 0, 1], "samples": 1},
 "objects": [{"type": "plane", "rotate": [90, 0, 0], "translate": [0, 0, -2], "scale": [4, 1, 4],
              "material": {"diffuse": [1, 0, 0], "mode": "replace"}},
             {"type": "plane", "rotate": [90, 0, 0], "scale": [0.8, 1, 0.8],
              "material": {"texture": "cut.tx", "mode": "replace"$2}}]}
JSON
}
scene tested.json ', "alpha_test": 0.5'
scene plain.json ''
texrender tested.json -o tested.png
texrender plain.json -o plain.png
texrender tested.json -o tested_depth.exr --aov depth
texrender plain.json -o plain_depth.exr --aov depth
# Left of the quad: the texture either way.
[ "$(value tested.png 24 32 3)" = "$(value plain.png 24 32 3)" ] || fail "an opaque texel was not drawn as without the test"
# Right of the quad: the red wall behind, at the wall's depth.
awk -v v="$(value tested.png 40 32 3)" 'BEGIN {split(v, c, " "); exit !(c[1] > 0.9 && c[2] < 0.1 && c[3] < 0.1)}' ||
  fail "the cut-out half does not show the red wall: $(value tested.png 40 32 3)"
awk -v v="$(value plain.png 40 32 3)" 'BEGIN {split(v, c, " "); exit !(c[2] > 0.5)}' ||
  fail "without the test the quad's half does not cover the wall: the check cannot fail"
dt=$(value tested_depth.exr 40 32) dp=$(value plain_depth.exr 40 32)
awk -v a="$dt" -v b="$dp" 'BEGIN {exit !(a > b + 1.5)}' || fail "the cut-out half wrote its depth: $dt, quad $dp"
sed 's/"alpha_test": 0.5/"alpha_test": 1.5/' tested.json >bad.json
expect_exit 1 texrender bad.json -o bad.png
expect_one_line_error texrender alpha_test
