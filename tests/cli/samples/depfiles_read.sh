# Depfiles list only what a run really reads, so that make remakes only what
# an edit changes: a depth, normal or uv render and a shadow map read the
# geometry (the scene, its OBJ), not the materials, textures or maps; a
# miplevel render reads the colour textures too; a cube map rendered with
# --exclude does not read the excluded mirror's map (which it makes: that
# map need not exist yet). -u agrees: editing a texture leaves a depth
# render up to date. What a render does read must still exist.
source "$TEXKIT_CLI_LIB"
make_checker tex.png 32
mipgen tex.png -o tex.tx -q
bumpnormal --procedural fbm:periodic=1 --size 32x32 -o bump.png --wrap periodic
mipgen bump.png -o bump.tx --normal-map -q
printf 'mtllib tri.mtl\nv -1 0 -1\nv 1 0 -1\nv 0 1 -1\nvt 0 0\nvt 1 0\nvt 0 1\nusemtl red\nf 1/1 2/2 3/3\n' >tri.obj
printf 'newmtl red\nKd 1 0 0\n' >tri.mtl
cat >scene.json <<'JSON'
{
  "image": {"width": 32, "height": 24},
  "lights": [{"name": "sun", "type": "directional", "direction": [0, -1, -0.5], "shadow": "sun.exr"}],
  "objects": [
    {"type": "plane", "scale": [8, 1, 8], "material": {"texture": "tex.tx", "normal_map": "bump.tx"}},
    {"type": "obj", "file": "tri.obj"},
    {"name": "ball", "type": "sphere", "translate": [0, 1, 0], "material": {"environment": "probe.exr"}}
  ]
}
JSON
# deps FILE: the prerequisites of the depfile's first rule, one a line.
deps() { sed -n '1s/^[^:]*: *//p' "$1" | tr ' ' '\n' | sort; }
want() { printf '%s\n' "$@" | sort; }

# The shadow map and the mirror's cube map come first: they are what the
# scene names but does not have yet.
shadowbake scene.json --light sun -o sun.exr --size 32 --depfile sun.d
[ "$(deps sun.d)" = "$(want scene.json tri.obj)" ] || { cat sun.d; fail "shadowbake's depfile"; }
texrender scene.json --cubemap-at 0,1,0 --exclude ball --size 8 -o probe.exr --depfile probe.d
[ "$(deps probe.d)" = "$(want scene.json tri.obj tri.mtl tex.tx bump.tx sun.exr)" ] ||
  { cat probe.d; fail "the cube map's depfile (without the excluded ball's probe.exr)"; }
spheremap --scene scene.json --at 0,1,0 --exclude ball -o probe_sphere.exr --size 16 --depfile ps.d -q
[ "$(deps ps.d)" = "$(want scene.json tri.obj tri.mtl tex.tx bump.tx sun.exr)" ] ||
  { cat ps.d; fail "spheremap --scene's depfile"; }
# Now every asset exists: each AOV against what it reads.
for aov in depth normal uv; do
  texrender scene.json -o $aov.exr --aov $aov --depfile $aov.d
  [ "$(deps $aov.d)" = "$(want scene.json tri.obj)" ] || { cat $aov.d; fail "--aov $aov's depfile"; }
done
texrender scene.json -o level.exr --aov miplevel --depfile level.d
[ "$(deps level.d)" = "$(want scene.json tri.obj tri.mtl tex.tx)" ] || { cat level.d; fail "--aov miplevel's depfile"; }
texrender scene.json -o beauty.exr --depfile beauty.d
[ "$(deps beauty.d)" = "$(want scene.json tri.obj tri.mtl tex.tx bump.tx probe.exr sun.exr)" ] ||
  { cat beauty.d; fail "the beauty render's depfile"; }

# -u: a new texture (other bytes, a newer file) leaves the depth render and
# the shadow map up to date; the beauty render and the level AOV are not.
sleep 1.1
oiiotool --pattern constant:color=0.3,0.6,0.9 32x32 3 -d uint8 -o tex.png
mipgen tex.png -o tex.tx -q
for run in "texrender scene.json -o depth.exr --aov depth" "shadowbake scene.json --light sun -o sun.exr --size 32"; do
  expect_exit 0 $run -u -v
  grep -q "up to date" err.txt || { cat err.txt; fail "$run -u: not up to date after a texture changed"; }
done
for run in "texrender scene.json -o level.exr --aov miplevel" "texrender scene.json -o beauty.exr"; do
  expect_exit 0 $run -u -v
  grep -q "up to date" err.txt && fail "$run -u: up to date although its texture changed"
done
# Likewise the MTL's colours do not change a depth render.
sleep 1.1
printf 'newmtl red\nKd 0 1 0\n' >tri.mtl
expect_exit 0 texrender scene.json -o depth.exr --aov depth -u -v
grep -q "up to date" err.txt || { cat err.txt; fail "a depth render -u: not up to date after the MTL changed"; }

# What a render does not read need not exist; what it reads must.
rm bump.tx probe.exr sun.exr
texrender scene.json -o depth2.exr --aov depth
texrender scene.json -o level2.exr --aov miplevel
shadowbake scene.json --light sun -o sun2.exr --size 32
expect_exit 1 texrender scene.json -o beauty2.exr
expect_one_line_error texrender "no such file"
rm tex.tx
expect_exit 1 texrender scene.json -o level3.exr --aov miplevel
expect_one_line_error texrender "objects[0].material.texture: no such file 'tex.tx'"
expect_exit 1 texrender scene.json --cubemap-at 0,1,0 --exclude ball -o cube3.exr
expect_one_line_error texrender "lights[0].shadow: no such file 'sun.exr'"
expect_no_file beauty2.exr level3.exr cube3.exr
expect_exit 2 texrender scene.json --cubemap-at 0,1,0 --exclude nosuch -o cube4.exr
expect_one_line_error texrender "no object is named 'nosuch'"
rm tri.obj
expect_exit 1 texrender scene.json -o depth3.exr --aov depth
expect_one_line_error texrender "tri.obj"
