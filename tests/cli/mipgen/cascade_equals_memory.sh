# The band cascade (cascade.h: level 0 decoded, compressed and filtered band
# by band) makes the same levels as the in-memory path, which mipgen takes
# when the levels are wanted as files too (--levels-out): every wrap mode,
# filters of every width, sizes that are not powers of two, thin images, 8
# and 16 bits.
source "$TEXKIT_CLI_LIB"
oiiotool --pattern noise:type=gaussian:mean=0.5:stddev=0.25:seed=5 613x389 4 -d uint8 -o rgba8.png
oiiotool --pattern noise:type=uniform:seed=9 77x1000 3 -d uint16 -o rgb16.png
oiiotool --pattern noise:seed=2 1000x3 1 -d uint8 -o thin.png
count=0
same_levels() {  # SRC FILTER WRAP
  mipgen "$1" -o cascade.tx --filter "$2" --wrap "$3" --tile 32 16 -v 2>log.txt
  grep -q "band by band" log.txt || { cat log.txt; fail "$1: mipgen did not take the cascade"; }
  mipgen "$1" -o memory.tx --filter "$2" --wrap "$3" --tile 32 16 --levels-out 'lv_%d.tif' -v 2>log.txt
  ! grep -q "band by band" log.txt || fail "$1: --levels-out took the cascade"
  idiff_ok memory.tx cascade.tx -a -fail 0
  diff <(iinfo -a memory.tx | tail -n +2) <(iinfo -a cascade.tx | tail -n +2) >/dev/null ||
    fail "$1 $2 $3: the levels differ in layout"
  count=$((count + 1))
}
for wrap in black periodic clamp mirror; do
  same_levels rgba8.png mitchell "$wrap"
done
for filter in box lanczos3; do
  for src in rgba8.png rgb16.png thin.png; do
    same_levels "$src" "$filter" periodic
  done
done
same_levels thin.png mitchell clamp
same_levels rgb16.png mitchell black
echo "$count cascades equal to the in-memory pyramids"
