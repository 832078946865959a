# Every EXAMPLES command of texrender(5) runs, on small sources made here and
# the scene printed in the page itself, exits 0 and writes what it says.
source "$TEXKIT_CLI_LIB"
source "$TEXKIT_SRC/tests/cli/common/helpers.bash"
page=$TEXKIT_SRC/man/texrender.5
oiiotool --pattern checker:width=4:height=4 32x32 3 -d uint8 -o checker.png
oiiotool --pattern fill:top=1,0.8,0.2:bottom=0.2,0.4,1 32x32 4 -d uint8 -o label.png
oiiotool --pattern noise:type=uniform 32x32 1 --blur 7x7 -d uint8 -o rock_height.png
make_sky studio_latlong.exr 64
# The page's scene, as printed, at a smaller size.
man_example_blocks "$page" | awk '/^\{$/{p = 1} p; /^\}$/{p = 0}' >scene.json
grep -q '"teapot"' scene.json || fail "no scene found in the EXAMPLES of texrender(5)"
sed -i 's/"width": 800, "height": 600/"width": 80, "height": 60/' scene.json
grep -q '"width": 80' scene.json || fail "the scene's image size was not found"
# The teapot: a small OBJ (a tetrahedron) with its MTL, as the scene names it.
mkdir -p models
cat >models/teapot.obj <<'OBJ'
mtllib teapot.mtl
v 0 0 0
v 1 0 0
v 0 1 0
v 0 0 1
usemtl glaze
f 1 3 2
f 1 2 4
f 1 4 3
f 2 3 4
OBJ
printf 'newmtl glaze\nKd 0.8 0.3 0.2\n' >models/teapot.mtl
run_man_examples "$page"
