# An MTL as a Windows exporter writes it (issue 21, item 3): maps named
# ".\SpiderTex.jpg" and "textures\Wood.png". Every reader of the scene finds
# them as the beauty render does, with one lookup: texrender's every AOV,
# --exclude, shadowbake and spheremap --scene. A Windows path is where it
# says: no warning. The scene's "maps" (item 12c) puts a mipgen asset in a
# map's place, so the render says nothing of missing MIP levels.
source "$TEXKIT_CLI_LIB"
mkdir -p models/textures baked
cat >models/spider.obj <<'OBJ'
mtllib spider.mtl
v -1 -1 0
v 0 -1 0
v 0 1 0
v -1 1 0
v 1 -1 0
v 1 1 0
vt 0 0
vt 1 0
vt 1 1
vt 0 1
vt 0.5 0
vt 0.5 1
usemtl skin
f 1/1 2/5 3/6 4/4
usemtl wood
f 2/5 5/2 6/3 3/6
OBJ
printf 'newmtl skin\r\nKd 1 1 1\r\nmap_Kd .\\SpiderTex.jpg\r\nnewmtl wood\r\nKd 1 1 1\r\nmap_Kd textures\\Wood.png\r\n' \
  >models/spider.mtl
oiiotool --pattern constant:color=1,0,0 16x16 3 -d uint8 -o models/SpiderTex.jpg
oiiotool --pattern constant:color=0,0,1 16x16 3 -d uint8 -o models/textures/Wood.png
cat >scene.json <<'JSON'
{"camera": {"position": [0, 0, 3], "look_at": [0, 0, 0], "projection": "orthographic", "height": 2.2},
 "image": {"width": 32, "height": 32},
 "lights": [{"type": "directional", "direction": [0, 0, -1], "name": "sun"}],
 "objects": [{"type": "obj", "file": "models/spider.obj", "name": "spider"},
             {"type": "plane", "name": "mirror", "translate": [0, 0, -2]}]}
JSON
# No warning but the maps' missing MIP levels, whatever is read.
only_mip_warnings() {
  grep -v 'has no MIP levels' err.txt | grep . && fail "$1: more than the MIP-level notes: $(cat err.txt)"
  return 0
}
for aov in beauty depth normal uv miplevel; do
  expect_exit 0 texrender scene.json -o "$aov.exr" -d float --aov "$aov"
  only_mip_warnings "--aov $aov"
done
expect_exit 0 texrender scene.json --cubemap-at 0,0,-1 --exclude mirror -o 'probe_%.exr' --size 8
only_mip_warnings "--cubemap-at --exclude"
# The maps were read: the beauty's halves are red and blue, and the
# miplevel AOV's pixels on them are level 0 (a map without levels), not
# the -1 of a surface without a texture.
# colour_is FILE X Y R,G,B: pixel (X, Y) within 0.05 of R,G,B (a JPEG's red).
colour_is() {
  oiiotool --dumpdata "$1" | awk -v at="($2, $3):" -v want="$4" '$1 == "Pixel" && $2 " " $3 == at {
    split(want, w, ","); found = 1
    for (i = 1; i <= 3; i++) if ($(3 + i) - w[i] > 0.05 || w[i] - $(3 + i) > 0.05) exit 1
  } END {exit !found}' || fail "$1: pixel ($2, $3) is not $4: $(oiiotool --dumpdata "$1" | grep "($2, $3)")"
}
colour_is beauty.exr 8 16 1,0,0
colour_is beauty.exr 24 16 0,0,1
oiiotool --dumpdata miplevel.exr >levels.txt
for xy in "8, 16" "24, 16"; do
  awk -v at="($xy):" '$1 == "Pixel" && $2 " " $3 == at {found = 1; if ($4 < 0) exit 1} END {exit !found}' levels.txt ||
    fail "miplevel at ($xy) is not a level: $(grep "($xy)" levels.txt)"
done
# shadowbake and spheremap --scene read the same scene.
expect_exit 0 shadowbake scene.json --light sun -o shadow.exr --size 64
only_mip_warnings shadowbake
expect_exit 0 shadowbake scene.json --light sun --bake-object spider -o spider_shadow.exr --size 16 --map-size 64
only_mip_warnings "shadowbake --bake-object"
expect_exit 0 spheremap --scene scene.json --at 0,0,-1 --exclude mirror -o env.exr --size 16
only_mip_warnings "spheremap --scene"
# "maps": the MTL's names (as written, or their base names, any case) to
# baked assets; a render that uses them says nothing.
mipgen models/SpiderTex.jpg -o baked/spider.tx
mipgen models/textures/Wood.png -o baked/wood.tx
sed 's|"name": "spider"}|"name": "spider", "maps": {"spidertex.jpg": "baked/spider.tx", "textures\\\\Wood.png": "baked/wood.tx"}}|' \
  scene.json >mapped.json
grep -q '"maps"' mapped.json || fail "no maps in mapped.json"
for aov in beauty miplevel; do
  expect_exit 0 texrender mapped.json -o "mapped_$aov.exr" -d float --aov "$aov"
  [ ! -s err.txt ] || fail "mapped --aov $aov: $(cat err.txt)"
done
colour_is mapped_beauty.exr 8 16 1,0,0
texrender mapped.json -o mapped.png --depfile mapped.d
grep -q "baked/spider.tx" mapped.d || fail "the depfile does not list the mapped asset: $(cat mapped.d)"
# A key that names no map is a warning (a typo?); a file that is not
# there an error on its JSON path.
sed 's|"spidertex.jpg"|"spidertex.jpeg"|' mapped.json >typo.json
expect_exit 0 texrender typo.json -o typo.png
grep -q "warning: .*maps 'spidertex.jpeg' of the scene name no map of its MTL materials" err.txt ||
  fail "no warning of the unused key: $(cat err.txt)"
sed 's|baked/wood.tx|baked/nosuch.tx|' mapped.json >gone.json
expect_exit 1 texrender gone.json -o gone.png
expect_one_line_error texrender 'objects[0].maps.textures\Wood.png'
expect_no_file gone.png
