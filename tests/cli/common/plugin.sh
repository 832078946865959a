# OpenImageIO as a plugin (issue 20): no tool links libOpenImageIO or its
# Util library; texkit-oiio.so is loaded only for a file texkit's own
# codecs do not read, from one place beside the executable; without it, a
# PNG, a .tx or an OpenEXR still bakes (a damaged OpenEXR is a one-line
# error) and a TGA is a one-line error that names the file and where the
# plugin was looked for, and leaves nothing behind.
source "$TEXKIT_CLI_LIB"
tools="mipgen bumpnormal spheremap cubemap2sphere shadowbake texrender"
plugin=$(readlink -f "$TEXKIT_BIN/../lib/texkit/texkit-oiio.so")
[ -f "$plugin" ] || fail "no plugin at $TEXKIT_BIN/../lib/texkit/texkit-oiio.so"

for tool in $tools; do
  if ldd "$TEXKIT_BIN/$tool" | grep -E 'libOpenImageIO(_Util)?\.so'; then
    fail "$tool links OpenImageIO"
  fi
  expect_exit 0 "$tool" --version -v
  grep -qF "plugin: $TEXKIT_BIN/../lib/texkit/texkit-oiio.so (OpenImageIO " out.txt ||
    { cat out.txt; fail "$tool --version -v does not name the plugin it found"; }
done

oiiotool --pattern checker:width=8:height=8 64x64 4 -d uint8 -o in.png
oiiotool in.png -o in.tga
oiiotool in.png -d half --compression piz -o in.exr
oiiotool in.png -d half --compression dwaa --tile 32 32 -o dwaa.exr
head -c 300 in.exr >cut_header.exr
head -c "$(($(stat -c %s in.exr) - 1))" in.exr >cut_pixels.exr

# A PNG in and a .tx out never load the plugin.
LD_DEBUG=files mipgen in.png -o png.tx 2>ld.txt || { cat ld.txt; fail "mipgen in.png failed"; }
if grep -q 'texkit-oiio' ld.txt; then fail "mipgen in.png -o png.tx loaded the plugin"; fi
# Nor does a TIFF texkit's reader takes (tiffread.h): a .tx baked again,
# and rendered.
LD_DEBUG=files mipgen png.tx -o tx.tx 2>ld.txt || { cat ld.txt; fail "mipgen png.tx failed"; }
if grep -q 'texkit-oiio' ld.txt; then fail "mipgen png.tx -o tx.tx loaded the plugin"; fi
cat >scene.json <<'JSON'
{"camera": {"position": [0, 0, 3]}, "image": {"width": 32, "height": 32},
 "objects": [{"type": "plane", "rotate": [90, 0, 0], "material": {"texture": "png.tx"}}]}
JSON
LD_DEBUG=files texrender scene.json -o scene.png 2>ld.txt || { cat ld.txt; fail "texrender of a .tx failed"; }
if grep -q 'texkit-oiio' ld.txt; then fail "texrender of a .tx-only scene loaded the plugin"; fi
# A variant it declines (separate planes) goes to the plugin, with the same pixels.
oiiotool in.png --planarconfig separate -o sep.tif
LD_DEBUG=files mipgen sep.tif -o sep.tx 2>ld.txt || { cat ld.txt; fail "mipgen sep.tif failed"; }
grep -q 'texkit-oiio' ld.txt || fail "mipgen sep.tif did not load the plugin"
idiff -q png.tx sep.tx || fail "the separate-planes TIFF's pyramid differs from the PNG's"
# Nor does an OpenEXR in (texkit's own reader, exrread.h), whatever its compression.
for f in in.exr dwaa.exr; do
  LD_DEBUG=files mipgen "$f" -o "$f.tx" 2>ld.txt || { cat ld.txt; fail "mipgen $f failed"; }
  if grep -q 'texkit-oiio' ld.txt; then fail "mipgen $f -o $f.tx loaded the plugin"; fi
done
# A TGA does, and reads as OpenImageIO reads it.
LD_DEBUG=files mipgen in.tga -o tga.tx 2>ld.txt || { cat ld.txt; fail "mipgen in.tga failed"; }
grep -q 'texkit-oiio' ld.txt || fail "mipgen in.tga did not load the plugin"
idiff -q png.tx tga.tx || fail "the TGA's pyramid differs from the PNG's"

# A tool whose plugin is missing: copied where no lib/texkit/ is beside it.
mkdir -p alone/bin
cp "$TEXKIT_BIN/mipgen" alone/bin/
# Neither the current folder nor the library path may stand in for it.
mkdir -p lib/texkit && cp "$plugin" lib/texkit/ && cp "$plugin" .
expect_exit 0 env LD_LIBRARY_PATH="$(dirname "$plugin")" alone/bin/mipgen --version -v
grep -q "^plugin: missing (not found at .*alone/bin/../lib/texkit/texkit-oiio.so)" out.txt ||
  { cat out.txt; fail "--version -v without the plugin"; }
expect_exit 0 alone/bin/mipgen in.png -o alone.tx
cmp alone.tx png.tx || fail "without the plugin, a PNG bakes to other bytes"
expect_exit 0 alone/bin/mipgen png.tx -o alone_tx.tx
cmp alone_tx.tx tx.tx || fail "without the plugin, a .tx bakes to other bytes"
expect_exit 1 alone/bin/mipgen in.tga -o nothing.tx
expect_one_line_error mipgen in.tga
grep -qF "alone/bin/../lib/texkit/texkit-oiio.so" err.txt || { cat err.txt; fail "the error does not say where the plugin was looked for"; }
expect_no_file nothing.tx
# OpenEXR needs no plugin: the same bytes; a damaged file is one line naming it.
for f in in.exr dwaa.exr; do
  expect_exit 0 alone/bin/mipgen "$f" -o "alone_$f.tx"
  cmp "alone_$f.tx" "$f.tx" || fail "without the plugin, $f bakes to other bytes"
done
for f in cut_header.exr cut_pixels.exr; do
  expect_exit 1 alone/bin/mipgen "$f" -o nothing.tx
  expect_one_line_error mipgen "$f"
  expect_no_file nothing.tx
done
echo "plugin: ok"
