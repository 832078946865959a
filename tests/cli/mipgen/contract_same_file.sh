# An output that is the input, directly or through a link, is refused, and the
# input is left as it was.
source "$TEXKIT_CLI_LIB"
make_checker src.png 32
mipgen src.png -o tex.tx
cp tex.tx backup.tx
ln -s tex.tx sym.tx
ln tex.tx hard.tx
for out in tex.tx ./tex.tx sym.tx hard.tx "$PWD/tex.tx"; do
  expect_exit 2 mipgen tex.tx -o "$out"
  expect_one_line_error mipgen "$out"
  same_bytes tex.tx backup.tx
  expect_no_temporaries
done
# A level file that would be the input: the input is named as level 0 of
# the --levels-out pattern (the pattern's extension is a good one, so it is
# the overwrite check that refuses it, not the extension check).
cp src.png lvl_0.png
cp lvl_0.png lvl_0.keep
expect_exit 2 mipgen lvl_0.png -o new.tx --levels-out 'lvl_%d.png'
expect_one_line_error mipgen "lvl_0.png"
grep -q "refusing to overwrite" err.txt || { cat err.txt; fail "the level file that is the input was not refused as an overwrite"; }
same_bytes lvl_0.png lvl_0.keep
expect_no_file new.tx lvl_1.png
expect_no_temporaries
