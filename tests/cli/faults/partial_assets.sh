# texrender refuses an asset that a killed writer or a broken copy left
# partial, instead of rendering its missing tiles black: a tiled TIFF (.tx)
# and a tiled OpenEXR pyramid cut short (by one byte, too), and an OpenEXR
# whose offset table is all zeros and whose data is cut (what a writer killed
# mid-file leaves). Exit 1, one line naming the asset (as a path of its
# own, not inside the scene's name), no output, no temporary. (The checks
# that find the damage are imageio's; see tests/cli/corrupt/ for every image
# tool.)
source "$TEXKIT_CLI_LIB"
oiiotool --pattern noise:seed=4 256x256 3 -d uint8 -o src.png
mipgen src.png -o tex.tx
mipgen src.png -o tex.exr -d half --compression none
scene() {  # scene ASSET: a plane textured with ASSET, filling the view
  cat >"scene_$1.json" <<JSON
{"camera": {"position": [0, 0, 2.5]}, "image": {"width": 64, "height": 64},
 "objects": [{"type": "plane", "rotate": [90, 0, 0], "material": {"texture": "$1"}}]}
JSON
}
for good in tex.tx tex.exr; do
  scene $good
  expect_exit 0 texrender "scene_$good.json" -o "ok_$good.png"
done
size_tx=$(stat -c %s tex.tx)
size_exr=$(stat -c %s tex.exr)
head -c $((size_tx * 6 / 10)) tex.tx >cut.tx
head -c $((size_tx - 1)) tex.tx >short.tx
head -c $((size_exr * 6 / 10)) tex.exr >cut.exr
head -c $((size_exr - 1)) tex.exr >short.exr
# The offset table follows the header (attributes "name\0type\0size data",
# ended by a 0 byte); zero the whole table of every part (a single-part
# file: the rest up to the first chunk).
python3 - tex.exr zeros.exr <<'PY'
import struct, sys
data = bytearray(open(sys.argv[1], "rb").read())
p = 8                                   # magic and version
while data[p] != 0:
    p = data.index(0, p) + 1            # name
    p = data.index(0, p) + 1            # type
    (n,) = struct.unpack_from("<i", data, p)
    p += 4 + n
p += 1
first = struct.unpack_from("<Q", data, p)[0]
assert p < first <= len(data), (p, first)
data[p:first] = bytes(first - p)
open(sys.argv[2], "wb").write(data)
PY
cmp -s zeros.exr tex.exr && fail "zeros.exr is tex.exr"
# What a writer killed mid-file leaves: the table of zeros and the data cut.
head -c $(($(stat -c %s zeros.exr) * 2 / 3)) zeros.exr >zeros_cut.exr
for bad in cut.tx short.tx cut.exr short.exr zeros_cut.exr; do
  scene $bad
  expect_exit 1 texrender "scene_$bad.json" -o out.png
  # (The scene's own name, scene_$bad.json, holds $bad: the line must name
  # the asset as a path of its own.)
  expect_one_line_error_path texrender "$bad"
  expect_no_file out.png
  expect_no_temporaries
done
# The table of zeros with every chunk whole: OpenEXR rebuilds the table from
# the chunks, so the pixels are all there. texrender must refuse it or
# render exactly the intact file's picture, never black tiles.
scene zeros.exr
set +e
texrender scene_zeros.exr.json -o zeros.png -q 2>err.txt
status=$?
set -e
if [ "$status" -eq 0 ]; then
  idiff_ok zeros.png ok_tex.exr.png
else
  [ "$status" -eq 1 ] || fail "zeros.exr: exit $status"
  expect_no_file zeros.png
fi
