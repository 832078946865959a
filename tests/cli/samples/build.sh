# The samples build (samples/Makefile) in two temporary copies, as a user
# runs it: a clean `make -j2`; a second make that remakes nothing (and
# `make -q` agrees); a touch of one source remakes exactly what read it
# (from the outputs' times: a texture's source, not what reads geometry
# only); a second clean build with the same
# SOURCE_DATE_EPOCH gives the same bytes, sources included; the dates are
# SOURCE_DATE_EPOCH's; the exercises' known answers; small goldens.
source "$TEXKIT_CLI_LIB"
export LC_ALL=C
command -v make >/dev/null || { echo "no make"; exit 77; }
export SOURCE_DATE_EPOCH=1700000000  # 2023:11:14 22:13:20
copy() { cp -r "$TEXKIT_SRC/samples" "$1" && rm -rf "$1/out"; }
build() { make -C "$1" -j2 TEXKIT_BIN="$TEXKIT_BIN" "${@:2}" >"$1.log" 2>&1 || { cat "$1.log"; fail "make in $1 failed"; }; }
# times DIR: "file mtime" for every file the build made.
times() { (cd "$1/out" && find . -type f -printf '%P %T@\n' | sort); }
# remade BEFORE AFTER: the files whose time changed, without depfiles.
remade() { join "$1" "$2" | awk '$2 != $3 {print $1}' | grep -v '\.d$' | sort; }

copy a
build a
grep -qi "warning" a.log && { cat a.log; fail "the samples build printed warnings"; }

# A second make remakes nothing, and make -q agrees.
times a >t0.txt
make -C a -q TEXKIT_BIN="$TEXKIT_BIN" || fail "make -q after a clean build: something is out of date"
build a
times a >t1.txt
[ -z "$(remade t0.txt t1.txt)" ] || fail "a second make remade: $(remade t0.txt t1.txt)"
grep -q "Nothing to be done" a.log || { cat a.log; fail "a second make ran something"; }

# A texture's source (touched itself): its pyramid and what reads it (not
# the shadow maps, which read geometry only).
sleep 1.1
touch a/out/src/bricks.png
build a
times a >t2.txt
printf '%s\n' src/bricks.png bricks.tx bricks_sheet.png scene.png scene_levels.png room_+X.exr room_-X.exr room_+Y.exr \
  room_-Y.exr room_+Z.exr room_-Z.exr room_sphere.png room.png ex12_11_levels.exr ex12_11_levels.png |
  sort >want.txt
remade t1.txt t2.txt >got.txt
diff want.txt got.txt >diff.txt || { cat diff.txt; fail "touching out/src/bricks.png remade other targets"; }
make -C a -q TEXKIT_BIN="$TEXKIT_BIN" || fail "make -q after the rebuild: out of date"
# The gallery's rules are all there (not run: they write docs/gallery).
make -C a -n gallery GALLERY="$PWD/gallery" TEXKIT_BIN="$TEXKIT_BIN" >gallery.txt ||
  { cat gallery.txt; fail "make -n gallery"; }

# Dates: SOURCE_DATE_EPOCH's, in the sources and the assets.
dated="src/bricks.png src/sky.exr bricks.tx sky_cube.exr scene.png scene_shadow.exr room_+X.exr"
[ "$(cd a/out && iinfo -v $dated | grep -c 'DateTime: "2023:11:14 22:13:20"')" = 7 ] ||
  fail "not SOURCE_DATE_EPOCH's DateTime in all of $dated: $(cd a/out && iinfo -v $dated | grep DateTime)"

# Known answers (one oiiotool for all the pixels). 12.11: the 512^2
# texture at 4 x 4 texels a pixel is level 2 (the chapter's i = 3), at
# 128 x 128 texels a pixel level 7 (i = 8). 12.9: near each corner of the
# cube's front face (z = -4.5, the only face the origin sees), the (s, t)
# the mirror looks up is the sphere map's function of the reflection R of
# the view ray V off N = (0, 0, 1): R = (Vx, Vy, -Vz).
corners="23,23 104,23 23,104 104,104"
oiiotool a/out/ex12_11_levels.exr --cut 1x1+64+64 --printstats a/out/ex12_11_levels.exr --cut 1x1+132+62 --printstats \
  $(for p in $corners; do echo "a/out/ex12_9.exr --cut 1x1+${p%,*}+${p#*,} --printstats"; done) |
  awk '/Avg/ {print $3, $4}' >pixels.txt
level() { sed -n "$1p" pixels.txt | cut -d' ' -f1; }
[ "$(level 1)" = 2.000000 ] || fail "12.11, 4 x 4 texels: level $(level 1), not 2"
[ "$(level 2)" = 7.000000 ] || fail "12.11, 128 x 128 texels: level $(level 2), not 7"
sed -n '3,$p' pixels.txt | awk -v corners="$corners" 'BEGIN { split(corners, c, " ") } {
  split(c[NR], xy, ","); x = xy[1]; y = xy[2]
  a = 8 * atan2(0, -1) / 180; f = sin(a) / cos(a) / 64  # a pixel at unit distance (fov 16, 128 px)
  vx = (x + 0.5 - 64) * f; vy = (64 - y - 0.5) * f; n = sqrt(vx * vx + vy * vy + 1)
  rx = vx / n; ry = vy / n; rz = 1 / n
  m = 2 * sqrt(rx * rx + ry * ry + (rz + 1) ^ 2); s = rx / m + 0.5; t = ry / m + 0.5
  if ((($1 - s) ^ 2) > 4e-6 || (($2 - t) ^ 2) > 4e-6) {
    printf "12.9 at (%d, %d): (s, t) = (%s, %s), by hand (%.4f, %.4f)\n", x, y, $1, $2, s, t; bad = 1
  }
} END { exit bad || NR != 4 }' || fail "exercise 12.9's (s, t)"

# A small golden of the outputs (each fitted into 160 x 90, one image):
# no pixel more than one 8-bit code away.
oiiotool $(for f in scene checker_plane_levels bump reflect_sphere reflect_cube room ex12_2_baked bricks_sheet; do
  echo "a/out/$f.png --ch R,G,B --fit 160x90"; done) --mosaic 4x2 -o outputs.png
golden_ok outputs.png samples/outputs.png -fail 0.0041

# A second clean build, elsewhere and later, with the same SOURCE_DATE_EPOCH:
# the same bytes, every file (a's rebuilt files too).
copy b
build b
(cd a/out && find . -type f | sort) >files_a.txt
(cd b/out && find . -type f | sort) >files_b.txt
diff files_a.txt files_b.txt >diff.txt || { cat diff.txt; fail "the two builds made other files"; }
while read -r f; do cmp -s "a/out/$f" "b/out/$f" || fail "$f differs between two clean builds"; done <files_a.txt
