# A one-pixel black-and-white sRGB checker filters to linear 0.5 at level 1:
# sRGB 188 in 8 bits, not the 128 of averaging the codes (maketx's mistake).
source "$TEXKIT_CLI_LIB"
make_checker checker.png 64
oiiotool --pattern constant:color=0.737255,0.737255,0.737255 32x32 3 -d uint8 -o expect188.png
for filter in box triangle mitchell kaiser; do
  mipgen checker.png -o out.tx --filter $filter --wrap periodic --levels-out "lvl_%d.png"
  idiff_ok lvl_1.png expect188.png -fail 0 -warn 0
  # Every coarser level is the same grey.
  oiiotool lvl_3.png --printstats | grep -q "Constant Color: 188.00 188.00 188.00" ||
    fail "$filter: level 3 is not constant 188"
done
# With --data the codes are averaged as plain numbers: 0.5 is code 128.
mipgen checker.png -o data.tx --data --filter box --levels-out "data_%d.png"
oiiotool data_1.png --printstats | grep -q "Constant Color: 128.00 128.00 128.00" ||
  fail "--data does not average the codes"
