# Every bad value exits 2 with one error line and leaves no output at all.
source "$TEXKIT_CLI_LIB"
make_checker in.png 16
ln -s in.png link.png
UNWANTED_OUTPUTS="out.tx out.exr out.png out_0.png sheet.png deps.d"
bad() { expect_usage_error mipgen "$@"; }
bad in.png -o out.tx --filter sinc
bad in.png -o out.tx --mip-source chain
bad in.png -o out.tx --wrap repeat
bad in.png -o out.tx --swrap nope
bad in.png -o out.tx -d int8
bad in.png -o out.tx --tile 0 0
bad in.png -o out.tx --tile 30 30
bad in.png -o out.tx --tile 64
bad in.png -o out.tx --tile 8192 8192
bad in.png -o out.tx --compression jpeg2000
bad in.png -o out.exr --compression lzw
bad in.png -o out.exr -d uint8
bad in.png -o out.tx --resize sideways
bad in.png -o out.tx --fixnan zero
bad in.png -o out.tx --levels-out out.png
bad in.png -o out.tx --levels-out 'out_%s.png'
bad in.png -o out.png
bad in.png -o out.tx --colorspace NoSuchSpace
bad in.png -o out.tx --out-colorspace NoSuchSpace
# Data takes no colour space (it would be ignored).
bad in.png -o out.tx --normal-map --colorspace sRGB
bad in.png -o out.tx --data --out-colorspace sRGB
bad in.png -o out.tx --threads -1
bad in.png -o out.tx --max-side 0
bad in.png -o out.tx --colorconfig missing.ocio
bad in.png -o out.tx --frobnicate
bad in.png
bad -o out.tx
bad in.png -o out.tx --contact-sheet in.png
bad in.png -o out.tx --contact-sheet sheet.jpg
bad in.png -o out.tx --levels-out 'out_%d.bmp'
bad in.png -o out.tx --contact-sheet ./out.tx
bad in.png -o out.tx --depfile link.png
