# bumpnormal's contract: usage, help, version, bad values exit 2 and leave
# nothing, bad inputs exit 1 with one line, an output that is the input is
# refused.
source "$TEXKIT_CLI_LIB"
expect_usage_help_version bumpnormal --procedural
oiiotool --pattern fill:left=0:right=1 32x32 1 -d uint8 -o h.png
UNWANTED_OUTPUTS="out.png out.exr out.tx out.d"
bad() { expect_usage_error bumpnormal "$@"; }
bad h.png -o out.png --kind bumps
bad h.png -o out.png --kernel prewitt
bad h.png -o out.png --wrap black
bad h.png -o out.png --channel Z
bad h.png -o out.png --channel G
bad h.png -o out.png --scale 0
bad h.png -o out.png -d int8
bad h.png -o out.png --kind slopes
bad h.png -o out.exr --kind slopes -d uint8
bad h.png -o out.exr -d uint8
bad h.png -o out.tx --mip --tile 24 24
bad h.png -o out.nosuchformat
bad h.png -o out.jpg
bad h.png -o out.jp2
bad h.png -o out.png --compression lzw
bad h.png -o out.tif --compression piz
bad h.png -o out.png --depfile ""
bad -o out.png
bad h.png --procedural sine --size 8x8 -o out.png
bad --procedural sine -o out.png
bad --procedural sine --size 0x4 -o out.png
bad --procedural sine --size big -o out.png
bad --procedural clouds --size 8x8 -o out.png
bad --procedural fbm:freq=2.5:periodic=1 --size 8x8 -o out.png
bad --procedural fbm:octaves=x --size 8x8 -o out.png
bad --procedural perlin:colour=1 --size 8x8 -o out.png
bad h.png -o h.png
bad h.png -o out.png --depfile h.png
: >empty.png
head -c 100 h.png >cut.png
for f in missing.png empty.png cut.png; do
  expect_exit 1 bumpnormal "$f" -o out.png --depfile out.d
  expect_one_line_error bumpnormal "$f"
  expect_no_file out.png out.d
  expect_no_temporaries
done
