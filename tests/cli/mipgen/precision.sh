# 16-bit and float inputs never pass through 8 bits; -d picks the type.
source "$TEXKIT_CLI_LIB"
# A 16-bit ramp whose neighbours differ by 1/65535: 8 bits would merge them.
oiiotool --pattern fill:left=0.25:right=0.2539 1024x4 1 -d uint16 -o ramp16.tif
mipgen ramp16.tif -o out16.tx
iinfo -v out16.tx | grep -q "uint16" || fail "16-bit input did not stay 16-bit"
oiiotool out16.tx --selectmip 0 -d uint16 -o level0.tif
idiff_ok level0.tif ramp16.tif -fail 0 -warn 0
# (Through 8 bits this ramp would collapse to two codes and fail the exact
# comparison above.)
oiiotool --pattern noise 32x32 3 -d float -o f.exr
mipgen f.exr -o f.exr.tx
iinfo -v f.exr.tx | grep -q "float" || fail "float input did not stay float"
mipgen f.exr -o f16.exr -d half
iinfo -v f16.exr | grep -q "half" || fail "-d half"
mipgen ramp16.tif -o r8.tx -d uint8
iinfo -v r8.tx | grep -q "uint8" || fail "-d uint8"
mipgen ramp16.tif -o r.exr
iinfo -v r.exr | grep -q "half" || fail "16-bit input to .exr is not half by default"
# TIFF holds no half: -d half into .tx says so and writes float.
expect_exit 0 mipgen f.exr -o half.tx -d half
grep -q "TIFF cannot hold half" err.txt || { cat err.txt; fail "no warning for half in TIFF"; }
iinfo -v half.tx | grep -q "float" || fail "half TIFF is not float"
