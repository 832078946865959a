# Colour is filtered premultiplied by alpha: invisible red texels next to
# opaque blue ones must not tint level 1 purple.
source "$TEXKIT_CLI_LIB"
# Columns alternate: opaque blue, fully transparent red.
oiiotool --pattern checker:width=1:height=64:color1=0,0,1,1:color2=1,0,0,0 64x64 4 -d uint8 -o in.png
mipgen in.png -o out.tx --filter box --wrap periodic
# Level 1: alpha 0.5, colour (premultiplied in the file) 0,0,0.5 -> pure blue.
oiiotool out.tx --selectmip 1 --unpremult --printstats >stats.txt
grep -q "Stats Max: 0.000000 0.000000 1.000000 0.501961" stats.txt || { cat stats.txt; fail "level 1 is not pure blue at alpha 0.5"; }
grep -q "Stats Min: 0.000000 0.000000 1.000000 0.501961" stats.txt || { cat stats.txt; fail "level 1 is not uniform"; }
