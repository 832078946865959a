# --levels-out writes every level as a file; --contact-sheet one review picture.
source "$TEXKIT_CLI_LIB"
oiiotool --pattern fill:topleft=1,0,0:topright=0,1,0:bottomleft=0,0,1:bottomright=1,1,1 64x32 3 -d uint8 -o in.png
mipgen in.png -o out.tx --levels-out 'lvl_%02d.png' --contact-sheet sheet.png
for k in 00 01 02 03 04 05 06; do [ -f lvl_$k.png ] || fail "lvl_$k.png missing"; done
expect_no_file lvl_07.png
oiiotool --info lvl_03.png | grep -Eq " 8 x +4," || { oiiotool --info lvl_03.png; fail "level 3 size"; }
# Level 0 as a file is the input itself (8-bit sRGB round trip).
idiff_ok lvl_00.png in.png -fail 0 -warn 0
# Each per-level file matches the level inside the texture.
oiiotool out.tx --selectmip 2 -o l2.png
idiff_ok lvl_02.png l2.png -fail 0 -warn 0
# The sheet is all levels side by side with 4-pixel gaps: 64+32+...+1 + 6*4.
oiiotool --info sheet.png | grep -Eq "151 x +32" || { oiiotool --info sheet.png; fail "sheet size"; }
