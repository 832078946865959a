# The parallel TIFF writer (tiffwrite.h) against OpenImageIO's own writer
# (TEXKIT_TIFF_WRITER=oiio) on mipgen's real outputs: iinfo lists the same
# levels and attributes, tiffdump the same tags and tile byte counts,
# testtex renders the same image, and the file is the same bytes whatever
# --threads is.
source "$TEXKIT_CLI_LIB"
oiiotool --pattern noise:type=gaussian:mean=0.5:stddev=0.2:seed=3 700x530 4 \
  --pattern fill:topleft=1,0,0,1:topright=0,1,0,1:bottomleft=0,0,1,0.3:bottomright=1,1,1,1 700x530 4 \
  --mul -d uint8 -o src.png
tags() { tiffdump "$1" | grep -v -e '^Directory' -e '^TileOffsets' -e '^34665' -e "^$1:" ; }
for type in uint8 uint16 float; do
  mipgen src.png -o "new_$type.tx" -d "$type" --filter box --wrap periodic
  TEXKIT_TIFF_WRITER=oiio mipgen src.png -o "old_$type.tx" -d "$type" --filter box --wrap periodic
  diff <(iinfo -a -v "old_$type.tx" | tail -n +2) <(iinfo -a -v "new_$type.tx" | tail -n +2) ||
    fail "iinfo -a -v differs for -d $type"
  diff <(tags "old_$type.tx") <(tags "new_$type.tx") || fail "the TIFF tags differ for -d $type"
  idiff_ok "old_$type.tx" "new_$type.tx" -a -fail 0
  old=$(stat -c %s "old_$type.tx") new=$(stat -c %s "new_$type.tx")
  awk -v o="$old" -v n="$new" 'BEGIN {exit !(n <= 1.02 * o)}' ||
    fail "-d $type: $new bytes, more than 2% over OpenImageIO's $old"
done
grep -q "MIP-map levels: 700x530 350x265" <(iinfo -v new_uint8.tx) || fail "iinfo does not list the levels"
# OpenImageIO's TextureSystem samples both files the same.
testtex new_uint8.tx --mipmode 3 --interpmode 1 --res 96 96 -o tt_new.exr >tt.txt 2>&1 ||
  { cat tt.txt; fail "testtex could not sample new_uint8.tx"; }
testtex old_uint8.tx --mipmode 3 --interpmode 1 --res 96 96 -o tt_old.exr >/dev/null 2>&1
idiff_ok tt_old.exr tt_new.exr -fail 0
# Same bytes whatever the thread count.
for n in 1 3; do
  mipgen src.png -o "t$n.tx" -d uint8 --filter box --wrap periodic --threads "$n"
done
same_bytes t1.tx new_uint8.tx
same_bytes t3.tx new_uint8.tx
