# -u and make: when -u finds the outputs up to date, every tool sets their
# times to now (without rewriting them) and writes the depfile again, so a
# rule that make ran because some prerequisite is newer than its outputs
# (here a stamp file, as the Makefile itself would be) is done: the next
# `make -q` agrees. Outputs of several files (contact sheet and per-level
# files, six cube faces, six shadow-map faces) are all touched.
source "$TEXKIT_CLI_LIB"
make_checker src.png 32
make_sky sky.exr 64
spheremap sky.exr --input-layout latlong -o sky_cube.exr --layout cube --size 8
cat >scene.json <<'JSON'
{
  "image": {"width": 32, "height": 24},
  "lights": [{"name": "bulb", "type": "point", "position": [0, 3, 0]}],
  "objects": [
    {"type": "plane", "scale": [8, 1, 8], "material": {"texture": "tex.tx"}},
    {"name": "ball", "type": "sphere", "translate": [0, 1, 0]}
  ]
}
JSON
cp src.png tex.png
mipgen tex.png -o tex.tx

# One rule a tool: OUTPUTS &: INPUT stamp, the stamp made newer than every
# output after the first build.
cat >Makefile <<'MAKE'
.DELETE_ON_ERROR:
all: a.tx n.png sphere.exr cube_+X.exr r.png r_+X.exr bulb_+X.exr
a.tx a_sheet.png a_0.png a_1.png a_2.png a_3.png a_4.png a_5.png &: src.png stamp
	mipgen src.png -o a.tx --contact-sheet a_sheet.png --levels-out 'a_%d.png' -u --depfile a.d
n.png: src.png stamp
	bumpnormal src.png -o n.png -u --depfile n.d
sphere.exr: sky.exr stamp
	spheremap sky.exr --input-layout latlong -o sphere.exr --size 16 -u --depfile sphere.d
cube_+X.exr cube_-X.exr cube_+Y.exr cube_-Y.exr cube_+Z.exr cube_-Z.exr &: sky_cube.exr stamp
	cubemap2sphere sky_cube.exr -o 'cube_%.exr' --layout cube --size 8 -u --depfile cube.d
r.png: scene.json tex.tx stamp
	texrender scene.json -o r.png -u --depfile r.d
r_+X.exr r_-X.exr r_+Y.exr r_-Y.exr r_+Z.exr r_-Z.exr &: scene.json tex.tx stamp
	texrender scene.json --cubemap-at 0,1,0 --exclude ball --size 8 -o 'r_%.exr' -u --depfile rc.d
bulb_+X.exr bulb_-X.exr bulb_+Y.exr bulb_-Y.exr bulb_+Z.exr bulb_-Z.exr &: scene.json stamp
	shadowbake scene.json --light bulb -o 'bulb_%.exr' --size 16 -u --depfile bulb.d
MAKE
touch -d '2001-01-01' stamp
make -s >make1.txt 2>&1 || { cat make1.txt; fail "the first make failed"; }
make -q || fail "make -q after the first build: not up to date"

outputs="a.tx a_sheet.png a_0.png a_5.png n.png sphere.exr cube_+X.exr cube_-Z.exr r.png r_+X.exr r_-Z.exr
  bulb_+X.exr bulb_-Z.exr"
inodes() { for f in $outputs; do stat -c %i "$f"; done; }
before=$(inodes)
rm -f ./*.d
sleep 1.1
touch stamp
make -q && fail "make -q after touching the stamp: up to date"
make >make2.txt 2>&1 || { cat make2.txt; fail "the second make failed"; }
[ "$(grep -c -- ' -u ' make2.txt)" = 7 ] || { cat make2.txt; fail "make did not run the 7 rules again"; }
# Nothing was rewritten (the same files), every output is now newer than
# the stamp, and every depfile is back.
[ "$(inodes)" = "$before" ] || fail "-u rewrote an up-to-date output"
for f in $outputs; do
  [ "$f" -nt stamp ] || fail "$f: -u did not touch it (older than the stamp)"
done
for d in a n sphere cube r rc bulb; do [ -s $d.d ] || fail "$d.d: -u did not write the depfile again"; done
grep -q '^a.tx a_sheet.png a_0.png' a.d || { cat a.d; fail "a.d does not name every output of mipgen"; }
make -q || fail "make -q after -u touched the outputs: not up to date"
# (A recipe that runs echoes its command, and every one has " -u "; make's
# own notes, such as a clock-skew warning on a loaded machine, are not runs.)
make >make3.txt 2>&1 || { cat make3.txt; fail "the third make failed"; }
if grep -q -- ' -u ' make3.txt; then cat make3.txt; fail "a third make ran something"; fi
grep -q 'Nothing to be done' make3.txt || { cat make3.txt; fail "the third make did not say it had nothing to do"; }
