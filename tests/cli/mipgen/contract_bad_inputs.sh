# A missing, empty, truncated or non-image input exits 1 with one line that
# names the file, and leaves no output and no temporary.
source "$TEXKIT_CLI_LIB"
make_checker full.png 256
head -c 300 full.png >truncated.png
: >zero.png
echo "not an image" >text.png
oiiotool --pattern noise 512x512 3 -d half -o full.exr
head -c 4000 full.exr >truncated.exr
mkdir folder.png
for f in missing.png zero.png truncated.png text.png truncated.exr folder.png; do
  expect_exit 1 mipgen "$f" -o out.tx --depfile out.d --levels-out 'lvl_%d.png' --contact-sheet sheet.png
  expect_one_line_error mipgen "$f"
  expect_no_file out.tx out.d lvl_0.png sheet.png
  expect_no_temporaries
done
# The reason, not only the name (no file name here says "empty"), and the
# exit status of mipgen itself.
expect_exit 1 mipgen zero.png -o out.tx
expect_one_line_error mipgen "zero.png: is empty"
expect_exit 1 mipgen missing.png -o out.tx
expect_one_line_error mipgen "missing.png: "
grep -qi "no such file\|does not exist\|not found" err.txt || { cat err.txt; fail "missing input: the error does not say it is missing"; }
# Outputs that cannot be written: exit 1, the reason named, nothing left.
expect_exit 1 mipgen full.png -o full.png/out.tx
expect_one_line_error mipgen "full.png/out.tx"
grep -q "is not a folder" err.txt || { cat err.txt; fail "no 'is not a folder'"; }
expect_exit 1 mipgen full.png -o no/such/dir/out.tx
grep -q "No such file or directory" err.txt || { cat err.txt; fail "no reason given"; }
expect_no_temporaries
