# spheremap's contract: usage, help, version; bad values exit 2 and leave
# nothing; bad inputs exit 1 with one line; an output that is the input is
# refused.
source "$TEXKIT_CLI_LIB"
expect_usage_help_version spheremap --view
oiiotool --pattern constant:color=0.5,0.5,0.5 64x32 3 -d half -o env.exr
UNWANTED_OUTPUTS="out.exr out.png out.tif out.d"
bad() { expect_usage_error spheremap "$@"; }
bad env.exr -o out.exr --layout octahedral
bad env.exr -o out.exr --input-layout dome
bad env.exr -o out.exr --size 0
bad env.exr -o out.exr --samples 0
bad env.exr -o out.exr --view 0,0
bad env.exr -o out.exr --view 0,1,0:0,1,0
bad env.exr -o out.exr --view a,b,c
bad env.exr -o out.exr -d uint8
bad env.exr -o out.png -d half
bad env.exr -o out.jpg
bad env.exr -o out.exr --out-colorspace NoSuch
bad env.exr -o env.exr
bad -o out.exr
oiiotool --pattern constant:color=0.5 50x30 3 -d half -o odd.exr
expect_exit 1 spheremap odd.exr -o out.exr
expect_one_line_error spheremap odd.exr
grep -q -- "--input-layout" err.txt || fail "no hint at --input-layout"
: >empty.exr
for f in missing.exr empty.exr; do
  expect_exit 1 spheremap "$f" -o out.exr --depfile out.d
  expect_one_line_error spheremap "$f"
  expect_no_file out.exr out.d
  expect_no_temporaries
done
