# The band cascade (cascade.h: level 0 decoded, compressed and filtered band
# by band) makes the same levels as the in-memory path, which mipgen takes
# when the levels are wanted as files too (--levels-out): every wrap mode,
# filters of every width, sizes that are not powers of two, thin images, 8
# and 16 bits; tiled TIFF (.tx) and OpenEXR (half and float, zip and zips),
# whose header holds the source's hash that is known only at the end.
source "$TEXKIT_CLI_LIB"
oiiotool --pattern noise:type=gaussian:mean=0.5:stddev=0.25:seed=5 613x389 4 -d uint8 -o rgba8.png
oiiotool --pattern noise:type=uniform:seed=9 77x1000 3 -d uint16 -o rgb16.png
oiiotool --pattern noise:seed=2 1000x3 1 -d uint8 -o thin.png
count=0
same_levels() {  # SRC FILTER WRAP [EXT [MIPGEN OPTIONS...]]
  local src=$1 filter=$2 wrap=$3 ext=${4:-tx}
  shift 3; shift $(($# > 0 ? 1 : 0))
  mipgen "$src" -o "cascade.$ext" --filter "$filter" --wrap "$wrap" --tile 32 16 "$@" -v 2>log.txt
  grep -q "band by band" log.txt || { cat log.txt; fail "$src: mipgen did not take the cascade"; }
  mipgen "$src" -o "memory.$ext" --filter "$filter" --wrap "$wrap" --tile 32 16 "$@" \
    --levels-out 'lv_%d.tif' -v 2>log.txt
  ! grep -q "band by band" log.txt || fail "$src: --levels-out took the cascade"
  idiff_ok "memory.$ext" "cascade.$ext" -a -fail 0
  # The same layout and attributes, but for the options (--levels-out).
  diff <(iinfo -v -a "memory.$ext" | tail -n +2 | grep -v texkit:options) \
    <(iinfo -v -a "cascade.$ext" | tail -n +2 | grep -v texkit:options) ||
    fail "$src $filter $wrap .$ext: the levels differ in layout or attributes"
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
# OpenEXR: the late source hash is patched into the header it wrote first.
same_levels rgba8.png mitchell periodic exr
same_levels rgb16.png lanczos3 clamp exr -d float --compression zips
same_levels thin.png box mirror exr -d float
mipgen rgba8.png -o hashed.exr --tile 32 16
mipgen rgba8.png -o hashed.tx --tile 32 16
exr_hash=$(iinfo -v hashed.exr | sed -n 's/.*texkit:sourcehash: "\(.*\)"/\1/p')
tx_hash=$(iinfo -v hashed.tx | grep -o 'sourcehash=[0-9a-f]*' | cut -d= -f2)
[[ $exr_hash =~ ^[0-9a-f]{16}$ ]] || fail "hashed.exr's source hash is '$exr_hash'"
[ "$exr_hash" = "$tx_hash" ] || fail "source hash $exr_hash in the .exr, $tx_hash in the .tx"
mipgen rgba8.png -o hashed.exr --tile 32 16 -u -v 2>log.txt
grep -q "up to date" log.txt || { cat log.txt; fail "-u does not find hashed.exr up to date"; }
for t in 1 3; do
  mipgen rgba8.png -o "t$t.exr" --tile 32 16 --threads "$t"
  same_bytes hashed.exr "t$t.exr"
done
expect_no_temporaries
echo "$count cascades equal to the in-memory pyramids"
