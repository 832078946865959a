# Resource limits are checked from the header, before any pixel is allocated.
source "$TEXKIT_CLI_LIB"
oiiotool --pattern constant:color=0.5 300x200 3 -d uint8 -o in.png
expect_exit 1 mipgen in.png -o out.tx --max-side 256
expect_one_line_error mipgen in.png
grep -q -- "--max-side" err.txt || fail "the error does not say how to raise the limit"
expect_exit 1 mipgen in.png -o out.tx --max-gib 0.0005
grep -q -- "--max-gib" err.txt || fail "the error does not say how to raise the limit"
expect_no_file out.tx
expect_exit 0 mipgen in.png -o out.tx --max-side 300
