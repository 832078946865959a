# A light's live shadow map and its baked shadow texture give the same
# lit image (at least 35 dB): exercise 12.2's scene (a unit cube at
# (2, 2, 1), a sphere of radius 1 at (4, 0, 1), a spot light at (0, 4, 1)
# aimed at the cube), its floor shadowed once by the map and once by the
# floor's shadow texture, pyramided by mipgen. And a texel on a seam of
# texture space shows no line: a ball shadowed by a cube above it, its
# seam (s = 0 = 1) facing the camera, baked vs live (both with a PCF
# radius of 1.5 map texels).
source "$TEXKIT_CLI_LIB"
cat >ex.json <<'JSON'
{"camera": {"position": [8, -6, 7], "look_at": [2, 1.5, 0.5], "up": [0, 0, 1], "fov": 45},
 "image": {"width": 320, "height": 240, "background": [0.4, 0.5, 0.7]},
 "ambient": 0.15,
 "lights": [{"name": "spot", "type": "spot", "position": [0, 4, 1], "direction": [2, -2, 0], "cone": 60,
             "shadow": "spot.exr"}],
 "objects": [
   {"name": "floor", "type": "plane", "rotate": [90, 0, 0], "scale": [12, 1, 12], "translate": [2, 2, 0],
    "material": {"diffuse": 0.8, "shading": "phong"}},
   {"name": "cube", "type": "cube", "translate": [2, 2, 1], "material": {"diffuse": [0.8, 0.3, 0.2]}},
   {"name": "sphere", "type": "sphere", "scale": [2, 2, 2], "translate": [4, 0, 1], "segments": 64,
    "material": {"diffuse": [0.2, 0.4, 0.9]}}]}
JSON
sed 's/"shadow": "spot.exr"//; s/, *}\]/}]/' ex.json >bake.json
sed 's/"cone": 60,/"cone": 60/' bake.json >bake2.json && mv bake2.json bake.json
shadowbake bake.json --light spot -o spot.exr --size 2048
shadowbake bake.json --light spot --bake-object floor -o floor_sh.exr --size 1024 --map-size 2048 --softness 0
mipgen floor_sh.exr -o floor_sh.tx --data --wrap clamp --filter box
sed 's/"material": {"diffuse": 0.8, "shading": "phong"}/"material": {"diffuse": 0.8, "shading": "phong", "shadow_texture": "floor_sh.tx", "shadow_light": "spot"}/' ex.json >baked.json
grep -q shadow_texture baked.json || fail "sed did not add the shadow texture"
texrender ex.json -o live.exr -d float
texrender baked.json -o baked.exr -d float
psnr_at_least live.exr baked.exr 35
# The floor is shadowed in both: without any shadow the images differ.
# (The scene without the light's map is bake.json; a sed of ex.json across
# its lines matched nothing, and compared the scene with itself.)
cp bake.json open.json
! grep -q '"shadow"' open.json || fail "open.json still has the light's shadow map"
texrender open.json -o open.exr -d float
# (oiiotool --diff exits 1 on images that differ: its report, whatever.)
diff=$({ oiiotool live.exr open.exr --diff 2>&1 || true; } | awk '/Peak SNR/ {print $4}')
[[ $diff =~ ^[0-9.]+$ ]] || fail "no PSNR of the shadowed against the unshadowed image ('$diff')"
echo "unshadowed against shadowed: $diff dB"
# A bake without the shadow would fail the 35 dB above.
awk -v p="$diff" 'BEGIN {exit !(p < 35)}' || fail "the shadow is too faint to test (unshadowed is $diff dB from shadowed)"

cat >seam.json <<'JSON'
{"camera": {"position": [0, 0.4, 4], "look_at": [0, 0, 0], "fov": 30},
 "image": {"width": 200, "height": 200},
 "ambient": 0.1,
 "lights": [{"name": "sun", "type": "directional", "direction": [0.25, -1, -0.1], "shadow": "sun.exr",
             "shadow_bias": 0.01, "shadow_softness": 1.5}],
 "objects": [
   {"name": "ball", "type": "sphere", "scale": [2, 2, 2], "segments": 96,
    "material": {"diffuse": 0.9, "shading": "phong"}},
   {"name": "lid", "type": "cube", "translate": [-0.5, 1.6, 0.3], "scale": [0.6, 0.1, 1.2], "rotate": [0, 30, 0]}]}
JSON
sed 's/"shadow": "sun.exr",//' seam.json >seam_bake.json
shadowbake seam_bake.json --light sun -o sun.exr --size 2048
shadowbake seam_bake.json --light sun --bake-object ball -o ball_sh.exr --size 1024 --map-size 2048 --softness 1.5
mipgen ball_sh.exr -o ball_sh.tx --data --filter box --swrap periodic --twrap clamp
sed 's/"material": {"diffuse": 0.9, "shading": "phong"}/"material": {"diffuse": 0.9, "shading": "phong", "shadow_texture": "ball_sh.tx", "shadow_light": "sun"}/' seam.json >seam_baked.json
texrender seam.json -o seam_live.exr -d float
texrender seam_baked.json -o seam_baked.exr -d float
psnr_at_least seam_live.exr seam_baked.exr 35
# The seam runs down the middle column (x = 100) of the ball, and the lid's
# shadow edge crosses it (the lid is moved left so that it does: rows 20 to
# 180 of that column held no shadow before, and a bake pyramided with
# --swrap clamp passed). Baked and live differ along any shadow edge (their
# filters differ); along the seam no more than along the edge elsewhere.
# Measured: the seam 0.229, the edge at x = 60, 75, 120 up to 0.258; with
# --swrap clamp the seam is 0.320.
max_error() {  # max_error X: the largest difference in the 6 columns from x = X, rows 20 to 180
  oiiotool seam_live.exr --cut 6x160+"$1"+20 -o live_col.exr
  oiiotool seam_baked.exr --cut 6x160+"$1"+20 -o baked_col.exr
  { idiff live_col.exr baked_col.exr 2>&1 || true; } | awk '/Max error/ {print $4; found = 1} END {if (!found) print 0}'
}
seam=$(max_error 97)
awk -v s="$seam" 'BEGIN {exit !(s > 0.05)}' || fail "no shadow edge crosses the seam column (its largest difference is $seam)"
edge=0
for x in 60 75 120; do
  e=$(max_error "$x")
  edge=$(awk -v a="$edge" -v b="$e" 'BEGIN {print (b > a ? b : a)}')
done
echo "the seam column: $seam; the shadow edge elsewhere: up to $edge"
awk -v s="$seam" -v e="$edge" 'BEGIN {exit !(s <= e)}' ||
  fail "the seam column of the baked ball differs from the live one by $seam, more than the shadow edge elsewhere ($edge)"
