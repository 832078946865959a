# shadowbake's contract (STYLE.md, item 8): usage, help and version; every
# bad value or combination exits 2 (1 for a bad file) with one line naming
# what is wrong, and leaves no output; -u, --depfile; the same bytes
# whatever --threads is; the scene is never overwritten.
source "$TEXKIT_CLI_LIB"
cat >scene.json <<'JSON'
{"lights": [{"name": "sun", "type": "directional", "direction": [0.3, -1, 0.2]},
            {"name": "key", "type": "spot", "position": [0, 4, 0], "direction": [0, -1, 0], "cone": 40},
            {"name": "bulb", "type": "point", "position": [0, 1.5, 0]}],
 "objects": [{"name": "floor", "type": "plane", "scale": [6, 1, 6]},
             {"name": "ball", "type": "sphere", "translate": [0, 1, 0]},
             {"name": "tri", "type": "triangles", "positions": [[0, 2, 0], [1, 2, 0], [0, 2, 1]]}]}
JSON

expect_exit 2 shadowbake
grep -q "Usage" err.txt out.txt || fail "no usage without arguments"
expect_exit 0 shadowbake --help
grep -q -- "--bake-object" out.txt || fail "--help lists no --bake-object"
expect_exit 0 shadowbake --version
grep -qE '[0-9]+\.[0-9]+' out.txt || fail "--version prints no version"

UNWANTED_OUTPUTS="out.exr out.d"
expect_usage_error shadowbake scene.json -o out.exr                                  # no --light
expect_usage_error shadowbake scene.json --light moon -o out.exr
grep -q "its lights: sun, key, bulb" err.txt || fail "an unknown light does not list the lights"
expect_usage_error shadowbake scene.json --light 7 -o out.exr
expect_usage_error shadowbake scene.json --light sun -o out.exr --size 1
expect_usage_error shadowbake scene.json --light sun -o out.exr --kind vsm
expect_usage_error shadowbake scene.json --light sun -o out.exr --box 0,0,0,1,1
expect_usage_error shadowbake scene.json --light sun -o out.exr --box 0,0,0,1,0,1
grep -q "no volume" err.txt || fail "a flat box is not named"
expect_usage_error shadowbake scene.json --light key -o out.exr --box -1,-1,-1,1,1,1
expect_usage_error shadowbake scene.json --light sun -o out.exr --light-radius 1
expect_usage_error shadowbake scene.json --light sun -o out.exr --softness 3
expect_usage_error shadowbake scene.json --light sun -o out.exr --bias 0.1
expect_usage_error shadowbake scene.json --light sun -o out.exr --map-size 512
expect_usage_error shadowbake scene.json --light sun --bake-object floor -o out.exr --light-samples 4
expect_usage_error shadowbake scene.json --light bulb -o out.tif
grep -q "six files named by a %" err.txt || fail "a point light's .tif is not explained"
sed 's/"cone": 40/"cone": 85/' scene.json >wide.json
expect_usage_error shadowbake wide.json --light key -o out.exr
grep -q "point light" err.txt || fail "a too-wide spot does not point to a point light"
expect_usage_error shadowbake scene.json --light sun -o out.exr --bake-object floor --kind moments
expect_usage_error shadowbake scene.json --light sun -o out.exr --bake-object wall
grep -q "no object is named 'wall'" err.txt || fail "an unknown object is not named"
expect_usage_error shadowbake scene.json --light key -o 'out_%.exr'
expect_usage_error shadowbake scene.json --light sun -o out.png
expect_usage_error shadowbake scene.json --light sun -o out.jpg
expect_usage_error shadowbake scene.json --light sun -o out.exr -d uint8
expect_usage_error shadowbake scene.json --light sun -o out.exr --size 4096 --max-gib 0.1
expect_usage_error shadowbake scene.json --light sun -o scene.json
expect_usage_error shadowbake scene.json --light sun -o out.exr --depfile scene.json
# Bad files: exit 1, one line naming the file.
expect_exit 1 shadowbake missing.json --light sun -o out.exr
expect_one_line_error shadowbake missing.json
printf '{"objects": [' >broken.json
expect_exit 1 shadowbake broken.json --light 0 -o out.exr
expect_one_line_error shadowbake broken.json
expect_exit 1 shadowbake scene.json --light sun --bake-object tri -o out.exr
expect_one_line_error shadowbake "no texture coordinates"
sed 's/"type": "plane"/"type": "plane", "casts_shadows": false/; s/"type": "sphere"/"type": "sphere", "casts_shadows": false/; s/"type": "triangles"/"type": "triangles", "casts_shadows": false/' scene.json >nocast.json
expect_exit 1 shadowbake nocast.json --light sun -o out.exr
expect_one_line_error shadowbake "casts shadows"
sed 's/"casts_shadows": false/"casts_shadows": "no"/' nocast.json >badcast.json
expect_exit 1 shadowbake badcast.json --light sun -o out.exr
expect_one_line_error shadowbake "objects[0].casts_shadows: must be true or false"
sed 's/"name": "key"/"name": "sun"/' scene.json >twice.json
expect_exit 1 shadowbake twice.json --light sun -o out.exr
expect_one_line_error shadowbake "lights[1].name: 'sun' names another light too"
expect_no_file out.exr
expect_no_temporaries

# -u and --depfile: the scene is the dependency; a second run skips; a
# changed option does the work again.
shadowbake scene.json --light sun -o sun.exr --size 64 -u --depfile sun.d
grep -q "^sun.exr: scene.json" sun.d || { cat sun.d; fail "depfile"; }
before=$(stat -c %Y.%N sun.exr 2>/dev/null || stat -c %Y sun.exr)
cp sun.exr sun_first.exr
sleep 1
shadowbake scene.json --light sun -o sun.exr --size 64 -u --depfile sun.d -v 2>err.txt
grep -q "up to date" err.txt || { cat err.txt; fail "-u did not skip"; }
same_bytes sun.exr sun_first.exr
shadowbake scene.json --light sun -o sun.exr --size 32 -u
[ "$(iinfo sun.exr | grep -o '32 x  *32')" ] || { iinfo sun.exr; fail "-u skipped a changed --size"; }

# The same bytes whatever --threads is, for a map, six faces and a texture.
for t in 1 2; do
  shadowbake scene.json --light sun -o sun_$t.exr --size 96 --threads $t
  shadowbake scene.json --light bulb -o bulb_$t.exr --size 32 --threads $t
  shadowbake scene.json --light key --bake-object floor -o floor_$t.exr --size 64 --map-size 128 --threads $t
done
same_bytes sun_1.exr sun_2.exr
same_bytes bulb_1.exr bulb_2.exr
same_bytes floor_1.exr floor_2.exr
# Run after run too (DateTime is the scene's).
shadowbake scene.json --light sun -o sun_again.exr --size 96 --threads 2
same_bytes sun_1.exr sun_again.exr

# SIGINT mid-run leaves no output and no temporary (timeout: a background
# job of a script would ignore SIGINT). timeout exits 124 only when its time
# ran out and it sent the signal: any other status (0: the bake finished in
# 1 s; 1 or 2: it was refused, by --max-gib say) tested no interruption.
rc=0
timeout -s INT 1 shadowbake scene.json --light key --bake-object floor -o big.exr --size 4096 --map-size 4096 \
  2>int_err.txt || rc=$?
[ "$rc" -eq 124 ] || { cat int_err.txt; fail "the big bake exited $rc, not 124 (interrupted by timeout's SIGINT): the interruption was not tested"; }
expect_no_file big.exr
expect_no_temporaries
