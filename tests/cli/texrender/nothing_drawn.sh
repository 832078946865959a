# A new user's first render of a model of another scale than the camera's
# near and far (assimp's models run from 0.008 to 1,500 units across) was
# a blank image with exit 0, said only by -v's "0 triangles". Now a render
# that draws nothing of a scene that has objects warns, with where they are
# from the camera; a render that draws something does not.
source "$TEXKIT_CLI_LIB"
scene_at() {  # scene_at Z SCALE: a cube of side SCALE centred at (0, 0, Z), the camera at z = 5
  cat >scene.json <<JSON
{"camera": {"position": [0, 0, 5], "look_at": [0, 0, 0], "fov": 40}, "image": {"width": 16, "height": 16},
 "objects": [{"type": "cube", "translate": [0, 0, $1], "scale": [$2, $2, $2]}]}
JSON
}
scene_at -3000 900
expect_exit 0 texrender scene.json -o far.png
[ "$(wc -l <err.txt)" -eq 1 ] || { cat err.txt; fail "not one line of warning"; }
grep -qF "texrender: warning: nothing drawn: the camera sees none of the scene's objects, which lie 2.56e+03 to 3.51e+03 from it" err.txt ||
  { cat err.txt; fail "the warning does not say where the objects are"; }
grep -qF "camera.far 1e+03" err.txt || { cat err.txt; fail "the warning does not give camera.far"; }
[ -s far.png ] || fail "the render was not written"
# Behind the camera, and a model far smaller than near's distance: the same.
scene_at 50 10
expect_exit 0 texrender scene.json -o behind.png
grep -qF "nothing drawn" err.txt || { cat err.txt; fail "a cube behind the camera is not said"; }
# -q silences it; a cube in view draws and says nothing.
expect_exit 0 texrender scene.json -o behind.png -q
[ ! -s err.txt ] || { cat err.txt; fail "-q does not silence the warning"; }
scene_at 0 1
expect_exit 0 texrender scene.json -o seen.png
[ ! -s err.txt ] || { cat err.txt; fail "a render that draws warns: $(cat err.txt)"; }
echo "nothing_drawn: a blank render of a scene with objects says where they are"
