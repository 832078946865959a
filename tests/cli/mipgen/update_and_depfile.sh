# -u skips the work when the output is up to date; --depfile writes Make deps.
source "$TEXKIT_CLI_LIB"
make_checker "my tex.png" 32
mipgen "my tex.png" -o out.tx -u --depfile out.d
printf 'out.tx: my\\ tex.png\nmy\\ tex.png:\n' >want.d
same_bytes out.d want.d
before=$(stat -c %Y.%N out.tx 2>/dev/null || stat -c %Y out.tx)
ino=$(stat -c %i out.tx)
sleep 1.1
expect_exit 0 mipgen "my tex.png" -o out.tx -u -v
grep -q "up to date" err.txt || { cat err.txt; fail "-u did not report up to date"; }
[ "$(stat -c %i out.tx)" = "$ino" ] || fail "-u rewrote an up-to-date output"
# Other options: rebuilt.
expect_exit 0 mipgen "my tex.png" -o out.tx -u -v --filter box
grep -q "up to date" err.txt && fail "-u skipped although the options changed"
ino=$(stat -c %i out.tx)
# Other pixels (same name): rebuilt.
sleep 1.1
oiiotool --pattern constant:color=0.2,0.4,0.6 32x32 3 -d uint8 -o "my tex.png"
expect_exit 0 mipgen "my tex.png" -o out.tx -u -v --filter box
grep -q "up to date" err.txt && fail "-u skipped although the pixels changed"
[ "$(stat -c %i out.tx)" != "$ino" ] || fail "not rewritten"
# Without -u it always rebuilds.
ino=$(stat -c %i out.tx)
mipgen "my tex.png" -o out.tx --filter box
[ "$(stat -c %i out.tx)" != "$ino" ] || fail "not rewritten without -u"
# Provenance is in the file, in TIFF and in OpenEXR.
mipgen "my tex.png" -o out.exr --filter box
for f in out.tx out.exr; do
  iinfo -v $f >info.txt
  grep -q "texkit:tool" info.txt || grep -q 'texkit:tool=mipgen' info.txt || fail "$f: no texkit:tool"
  grep -q "texkit:sourcehash" info.txt || fail "$f: no source hash"
  grep -q "filter=box" info.txt || fail "$f: options not recorded"
  grep -q 'textureformat: "Plain Texture"' info.txt || fail "$f: textureformat"
done
# A newly requested side output makes the texture out of date.
mipgen "my tex.png" -o side.tx -u
expect_exit 0 mipgen "my tex.png" -o side.tx -u -v --contact-sheet side.png
grep -q "up to date" err.txt && fail "-u skipped although the contact sheet is missing"
[ -f side.png ] || fail "no contact sheet"
expect_exit 0 mipgen "my tex.png" -o side.tx -u -v --contact-sheet side.png
grep -q "up to date" err.txt || fail "-u did not skip once everything exists"
