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
expect_exit 2 mipgen tex.tx -o new.tx --levels-out 'tex.t%d'
