# No build dates in the bytes: every output's DateTime is SOURCE_DATE_EPOCH's
# when it is set, else the date the source image records, else none (a PNG
# without tIME, OpenEXR and TIFF with the epoch, as OpenImageIO would write
# the clock's there); never the clock, never a file's time. So runs at other
# times, from inputs with other times, give the same bytes; a malformed
# SOURCE_DATE_EPOCH is a one-line usage error that leaves nothing.
source "$TEXKIT_CLI_LIB"
unset SOURCE_DATE_EPOCH
oiiotool --pattern checker:width=4:height=4 32x32 3 -d uint8 --attrib DateTime "2001:02:03 04:05:06" -o dated.png
oiiotool --pattern checker:width=4:height=4 32x32 3 -d uint8 --eraseattrib DateTime -o undated.png
make_sky sky.exr 64
oiiotool sky.exr -d uint16 --eraseattrib DateTime -o undated_sky.png  # (PNG: OpenImageIO adds no clock)
spheremap undated_sky.png --input-layout latlong -o cube.exr --layout cube --size 8
cat >scene.json <<'JSON'
{"image": {"width": 16, "height": 16},
 "lights": [{"name": "sun", "type": "directional", "direction": [0, -1, -0.5]}],
 "objects": [{"type": "plane", "scale": [4, 1, 4]}, {"type": "sphere", "translate": [0, 0.5, 0]}]}
JSON
# run TAG: every tool, each output named after TAG (PNG, TIFF and OpenEXR).
run() {
  mipgen dated.png -o $1_dated.tx --contact-sheet $1_sheet.png
  bumpnormal undated.png -o $1_n.png
  spheremap undated_sky.png --input-layout latlong -o $1_s.exr --size 16
  cubemap2sphere cube.exr -o $1_c.png --size 16  # (cube.exr records the epoch: no date)
  texrender scene.json -o $1_r.exr
  shadowbake scene.json --light sun -o $1_sun.tif --size 16
}
outputs="dated.tx sheet.png n.png s.exr c.png r.exr sun.tif"
# dates TAG: "file=DateTime" for each output of run TAG (one iinfo for all).
dates() {
  iinfo -v $(for f in $outputs; do echo $1_$f; done) |
    awk '/^[^ ]+ *: / {f = $1} /^ *DateTime: / {sub(/^ *DateTime: /, ""); gsub(/"/, ""); print f "=" $0}'
}
want() { for f in $outputs; do echo "$1_$f=$2"; done; }
run a
want_a=$(printf '%s\n' "a_dated.tx=2001:02:03 04:05:06" "a_sheet.png=2001:02:03 04:05:06" \
  "a_s.exr=1970:01:01 00:00:00" "a_r.exr=1970:01:01 00:00:00" \
  "a_sun.tif=1970:01:01 00:00:00")
[ "$(dates a)" = "$want_a" ] ||
  fail "DateTime: not the source's (mipgen of dated.png), else none (PNG) or the epoch: $(dates a)"
if command -v pngcheck >/dev/null; then
  pngcheck -q a_n.png a_sheet.png a_c.png >pngcheck.txt 2>&1 || { cat pngcheck.txt; fail "pngcheck refuses a PNG's date"; }
fi
# Later, and from inputs with other file times: the same bytes.
sleep 1.1
touch dated.png undated.png undated_sky.png cube.exr scene.json
run b
for f in $outputs; do same_bytes a_$f b_$f; done
# SOURCE_DATE_EPOCH wins, in every tool and every format.
export SOURCE_DATE_EPOCH=1700000000
run c
[ "$(dates c)" = "$(want c "2023:11:14 22:13:20")" ] || fail "DateTime with SOURCE_DATE_EPOCH=1700000000: $(dates c)"
# Malformed: refused, nothing written. (Empty is unset.)
for bad in " 17" 1.5 -3 abc 253402300800; do
  export SOURCE_DATE_EPOCH="$bad"
  expect_exit 2 mipgen undated.png -o bad.tx
  expect_one_line_error mipgen "SOURCE_DATE_EPOCH: '$bad' is not a number of seconds"
done
expect_exit 2 texrender scene.json -o bad.png
expect_one_line_error texrender "SOURCE_DATE_EPOCH"
expect_no_file bad.tx bad.png
expect_no_temporaries
export SOURCE_DATE_EPOCH=
mipgen undated.png -o empty.tx
export SOURCE_DATE_EPOCH=253402300799
mipgen undated.png -o last.tx
[ "$(iinfo -v empty.tx last.tx | grep DateTime | tr -d ' "')" = "$(printf 'DateTime:1970:01:0100:00:00\nDateTime:9999:12:3123:59:59')" ] ||
  fail "an empty SOURCE_DATE_EPOCH is not unset, or the last date is wrong: $(iinfo -v empty.tx last.tx | grep DateTime)"
