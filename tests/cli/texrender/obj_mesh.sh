# OBJ meshes through tinyobjloader, with their MTL materials: a quad of two
# triangles, one red (Kd), one with map_Kd (a checker, modulated by Kd 1).
# Face-on under an orthographic camera the red half is exactly red and the
# textured half is the checker; a scene material overrides the MTL's.
source "$TEXKIT_CLI_LIB"
cat >quad.obj <<'OBJ'
mtllib quad.mtl
v -0.5 -0.5 0
v 0.5 -0.5 0
v 0.5 0.5 0
v -0.5 0.5 0
vt 0 0
vt 1 0
vt 1 1
vt 0 1
vn 0 0 1
usemtl red
f 1/1/1 2/2/1 3/3/1
usemtl tex
f 1/1/1 3/3/1 4/4/1
OBJ
cat >quad.mtl <<'MTL'
newmtl red
Kd 1 0 0
newmtl tex
Kd 1 1 1
map_Kd checker.tx
MTL
oiiotool --pattern checker:width=8:height=8 64x64 3 -d uint8 -o checker.png
mipgen checker.png -o checker.tx
cat >scene.json <<'JSON'
{"camera": {"position": [0, 0, 3], "look_at": [0, 0, 0], "projection": "orthographic", "height": 1},
 "image": {"width": 64, "height": 64},
 "objects": [{"type": "obj", "file": "quad.obj"}]}
JSON
texrender scene.json -o quad.png --depfile quad.d
grep -q "quad.mtl" quad.d || fail "the depfile does not list the MTL library: $(cat quad.d)"
# Bottom-right corner: the red triangle; top-left: the checker.
oiiotool quad.png --cut 8x8+52+52 --printstats | grep -q "Constant Color: 1.000000 0.000000 0.000000 1.000000" ||
  fail "the red half is not red"
oiiotool checker.png --cut 16x16+2+2 -o want.png
oiiotool quad.png --cut 16x16+2+2 --ch R,G,B -o got.png
idiff_ok got.png want.png -fail 0
# A scene material overrides the MTL's.
sed 's/"file": "quad.obj"}/"file": "quad.obj", "material": {"diffuse": [0, 0, 1]}}/' scene.json >blue.json
texrender blue.json -o blue.png
oiiotool blue.png --cut 8x8+52+52 --printstats | grep -q "Constant Color: 0.000000 0.000000 1.000000 1.000000" ||
  fail "the scene's material did not override the MTL's"
# A missing OBJ and an unreadable one: one line, the JSON path.
sed 's/quad.obj/nosuch.obj/' scene.json >missing.json
expect_exit 1 texrender missing.json -o out.png
expect_one_line_error texrender "objects[0].file"
echo "f 1 2 3" >broken.obj
sed 's/quad.obj/broken.obj/' scene.json >broken.json
expect_exit 1 texrender broken.json -o out.png
grep -q "objects\[0\].file" err.txt || fail "no JSON path: $(cat err.txt)"
expect_no_file out.png
# A missing map_Kd is no error (issue 11): one warning naming it, and the
# material without it (Kd 1: white), as viewers show it; -q silences it.
rm checker.tx
expect_exit 0 texrender scene.json -o nomap.png
[ "$(wc -l <err.txt)" -eq 1 ] && grep -q "^texrender: warning: quad.mtl: map_Kd 'checker.tx' of material 'tex' not found" err.txt ||
  { cat err.txt; fail "no one-line warning naming the missing map_Kd"; }
oiiotool nomap.png --cut 16x16+2+2 --printstats | grep -q "Constant Color: 1.000000 1.000000 1.000000" ||
  fail "the material without its map is not its Kd"
expect_exit 0 texrender scene.json -o nomap.png -q
[ ! -s err.txt ] || { cat err.txt; fail "-q did not silence the warning"; }
