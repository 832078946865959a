# Issue 21, item 9: a wrong name in a scene or of a scene's light or object
# gets the nearest name, as a mistyped option does: a key ("materail"), a
# word ("Phong"), --bake-object, --light, --exclude, shadow_light; and a
# --procedural key.
source "$TEXKIT_CLI_LIB"
# scene_with OBJECT_JSON_TAIL: a scene of a floor and a ball with a spot light "key".
scene_with() {
  cat >scene.json <<JSON
{"camera": {"position": [0, 3, 6], "look_at": [0, 0, 0]},
 "image": {"width": 16, "height": 16},
 "lights": [{"name": "key", "type": "spot", "position": [0, 4, 0], "direction": [0, -1, 0], "cone": 40}],
 "objects": [{"name": "floor", "type": "plane", "scale": [6, 1, 6]},
             {"name": "ball", "type": "sphere", "translate": [0, 1, 0]$1}]}
JSON
}
says() { grep -qF -- "$1" err.txt || { cat err.txt; fail "the error does not say: $1"; }; }

scene_with ', "materail": {"diffuse": 0.5}'
expect_exit 1 texrender scene.json -o out.png
expect_one_line_error texrender "objects[1].materail: unknown key (did you mean 'material'?)"
scene_with ', "material": {"shading": "Phong"}'
expect_exit 1 texrender scene.json -o out.png
expect_one_line_error texrender "objects[1].material.shading: 'Phong' is not one of flat, gouraud, phong (did you mean 'phong'?)"
# No key near: the keys the object takes are listed.
scene_with ', "zzzzzz": 1'
expect_exit 1 texrender scene.json -o out.png
expect_one_line_error texrender "objects[1].zzzzzz: unknown key (a typo? the keys here: "
says "material"
scene_with ', "material": {"shadow_texture": "s.exr", "shadow_light": "kye"}'
expect_exit 1 texrender scene.json -o out.exr --aov depth
expect_one_line_error texrender "'kye' is no light of the scene (a light's name or index) (did you mean 'key'?)"
# A typo of a key that must be there is the typo, not the key missing.
scene_with ', "material": {"shadow_texture": "s.exr", "shadowlight": "key"}'
touch s.exr
expect_exit 1 texrender scene.json -o out.png
expect_one_line_error texrender "objects[1].material.shadowlight: unknown key (did you mean 'shadow_light'?)"
scene_with ', "tpye": "sphere"'
sed -i 's/"type": "sphere", //' scene.json
expect_exit 1 texrender scene.json -o out.png
expect_one_line_error texrender "objects[1].tpye: unknown key (did you mean 'type'?)"

scene_with ''
expect_usage_error shadowbake scene.json --light key --bake-object flor -o out.exr
says "--bake-object: no object is named 'flor' in scene.json (did you mean 'floor'?)"
expect_usage_error shadowbake scene.json --light key --bake-object wardrobe -o out.exr
says "no object is named 'wardrobe' in scene.json (its objects: floor, ball)"
expect_usage_error shadowbake scene.json --light kye -o out.exr
says "--light: 'kye' is no light of scene.json (did you mean 'key'?)"
expect_usage_error texrender scene.json -o cube.exr --cubemap-at 0,1,0 --exclude bal
says "--exclude: no object is named 'bal' in scene.json (did you mean 'ball'?)"
expect_usage_error bumpnormal --procedural fbm:frq=4 --size 8x8 -o n.png
says "unknown key 'frq' for fbm (did you mean 'freq'?) (use freq,"
expect_no_file out.png out.exr cube.exr n.png
echo "suggestions: scene keys and words, lights, objects, --procedural keys"
