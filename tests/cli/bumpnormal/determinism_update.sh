# Same bytes whatever --threads is; -u skips up-to-date work; --depfile.
source "$TEXKIT_CLI_LIB"
oiiotool --pattern noise:seed=3 301x199 3 -d uint16 -o h.tif
for k in normal slopes height; do
  bumpnormal h.tif -o a_$k.exr --kind $k --kernel scharr --threads 1
  bumpnormal h.tif -o b_$k.exr --kind $k --kernel scharr --threads 2
  same_bytes a_$k.exr b_$k.exr
done
bumpnormal --procedural marble --size 97x61 -o p1.png --threads 1
bumpnormal --procedural marble --size 97x61 -o p2.png --threads 2
same_bytes p1.png p2.png
bumpnormal h.tif -o u.png -u --depfile u.d
printf 'u.png: h.tif\nh.tif:\n' >want.d
same_bytes u.d want.d
ino=$(stat -c %i u.png)
expect_exit 0 bumpnormal h.tif -o u.png -u -v
grep -q "up to date" err.txt || { cat err.txt; fail "-u did not skip"; }
[ "$(stat -c %i u.png)" = "$ino" ] || fail "-u rewrote the output"
expect_exit 0 bumpnormal h.tif -o u.png -u -v --kernel sobel
grep -q "up to date" err.txt && fail "-u skipped although the kernel changed"
true
