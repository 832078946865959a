# texrender's contract: usage, help, version; bad options exit 2 and leave
# nothing; a bad scene exits 1 with one line naming the file and the JSON
# path; no output may overwrite the scene or an asset it reads; -u and
# --depfile as the other tools; an interrupted render leaves nothing.
source "$TEXKIT_CLI_LIB"
expect_usage_help_version texrender --cubemap-at
oiiotool --pattern checker:width=4:height=4 16x16 3 -d uint8 -o tex.png
mipgen tex.png -o tex.tx
cat >scene.json <<'JSON'
{"camera": {"position": [0, 0, 3]}, "image": {"width": 32, "height": 32},
 "objects": [{"type": "plane", "rotate": [90, 0, 0], "material": {"texture": "tex.tx"}}]}
JSON
UNWANTED_OUTPUTS="out.png out.exr out.d"
bad() { expect_usage_error texrender "$@"; }
bad scene.json -o out.png --aov colour
bad scene.json -o out.png --sampling cubic
bad scene.json -o out.exr -d uint8
bad scene.json -o out.png -d half
bad scene.json -o out.jpg
bad scene.json -o out.png --exclude x
bad scene.json -o out.png --size 8
bad scene.json -o out.png --cubemap-at 1,2
bad scene.json -o scene.json
bad scene.json -o tex.tx
cp tex.tx tex.keep
cp scene.json scene.keep
bad scene.json -o out.png --depfile tex.tx
same_bytes tex.tx tex.keep
same_bytes scene.json scene.keep
# Bad scenes: one line, the file and the JSON path.
printf '{"objects": [{"type": "plane", "materail": {}}]}' >typo.json
expect_exit 1 texrender typo.json -o out.png
expect_one_line_error texrender "typo.json: objects[0].materail: unknown key"
printf '{"objects": [' >broken.json
expect_exit 1 texrender broken.json -o out.png
expect_one_line_error texrender "broken.json: not JSON"
expect_exit 1 texrender nosuch.json -o out.png
expect_one_line_error texrender "nosuch.json"
expect_no_file out.png
expect_no_temporaries
# -u skips an up-to-date render and --depfile lists the scene and assets.
texrender scene.json -o out.png --depfile out.d
grep -q "scene.json" out.d && grep -q "tex.tx" out.d || fail "the depfile: $(cat out.d)"
texrender scene.json -o out.png -u -v 2>log.txt
grep -q "up to date" log.txt || fail "-u did not skip"
# An asset with new bytes but an older time (another node's slow clock):
# content, not times, decides.
mv tex.tx tex.old
mipgen tex.png -o tex.tx --filter box
touch -d '2001-01-01' tex.tx
texrender scene.json -o out.png -u -v 2>log.txt
if grep -q "up to date" log.txt; then fail "-u skipped although an asset changed"; fi
# The same bytes with a time in the future: up to date.
touch -d '+1 day' tex.tx
texrender scene.json -o out.png -u -v 2>log.txt
grep -q "up to date" log.txt || fail "-u redid a render whose asset was only touched"
mv tex.old tex.tx
# Interrupted while it writes (a temporary exists): status 128 + N, nothing
# left behind. (texrender opens its output only after rendering: the render
# is small, the file is large and slow to write.)
sed 's/"width": 32, "height": 32/"width": 2500, "height": 2500/' scene.json >big.json
rm -f out.png out.exr out.d  # what the -u part made; the checks below want none
for sig in INT TERM; do
  interrupt_while_writing $sig texrender big.json -o big.tif -d float
  expect_no_file big.tif
done
# The same bytes run after run (EXR and TIFF carry a DateTime: the scene's).
texrender scene.json -o r1.exr
sleep 1
texrender scene.json -o r2.exr
same_bytes r1.exr r2.exr
# Data AOVs are refused for 8-bit files (they would clip); a folder as a
# texture, and an out-of-range number, are one-line errors.
expect_usage_error texrender scene.json -o d.png --aov depth
mkdir -p sub
sed 's/tex.tx/sub/' scene.json >folder.json
expect_exit 1 texrender folder.json -o out.png
expect_one_line_error texrender "objects[0].material.texture: 'sub' is a folder"
printf '{"camera": {"fov": 1e999}, "objects": []}' >huge.json
expect_exit 1 texrender huge.json -o out.png
expect_one_line_error texrender "huge.json: not JSON"
# --max-gib bounds the image before any work.
expect_usage_error texrender big.json -o out.png --max-gib 0.01
# --max-side bounds the image and every asset the scene reads (an asset's
# error names its JSON path).
expect_usage_error texrender scene.json -o out.png --max-side 16
oiiotool --pattern checker:width=4:height=4 64x64 3 -d uint8 -o tex64.png
mipgen tex64.png -o tex64.tx
sed 's/tex.tx/tex64.tx/' scene.json >scene64.json
expect_exit 1 texrender scene64.json -o out.png --max-side 40
expect_one_line_error texrender "objects[0].material"
expect_no_file out.png
# -u notices another colour config: the run is not up to date with it.
ocioconvert_config=alt.ocio
cat >"$ocioconvert_config" <<'OCIO'
ocio_profile_version: 2
roles: {default: linear, scene_linear: linear, data: raw}
displays:
  sRGB:
    - !<View> {name: Standard, colorspace: sRGB}
active_displays: [sRGB]
active_views: [Standard]
colorspaces:
  - !<ColorSpace> {name: linear, isdata: false}
  - !<ColorSpace> {name: raw, isdata: true}
  - !<ColorSpace>
    name: sRGB
    from_scene_reference: !<ExponentTransform> {value: 2.4, direction: inverse}
OCIO
texrender scene.json -o cfg.png
texrender scene.json -o cfg.png -u -v --colorconfig alt.ocio 2>log.txt
if grep -q "up to date" log.txt; then fail "-u skipped although the colour config changed"; fi
texrender scene.json -o cfg.png -u -v --colorconfig alt.ocio --depfile cfg.d 2>log.txt
grep -q "up to date" log.txt || fail "-u did not skip the second run with the same config: $(cat log.txt)"
grep -q "alt.ocio" cfg.d || fail "the depfile does not list the config"
exit 0
