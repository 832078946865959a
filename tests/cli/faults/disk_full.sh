# A full disk, or a file past `ulimit -f`: exit 1, one line that names the
# output and says the disk is full or the file too large, nothing at the
# output path (no zero-length file) and no temporary, also for writers that
# do not report write errors themselves (PNG). The full disk is a small
# tmpfs where mount works (root); `ulimit -f` needs no privilege and always
# runs, so no run of this case skips the failed write. (texkit ignores
# SIGXFSZ, so the write fails with EFBIG instead of killing the process.)
source "$TEXKIT_CLI_LIB"
oiiotool --pattern noise:seed=1 512x512 3 -d uint8 -o big.png
expect_full() {  # expect_full TOOL OUTPUT: the last run's error
  expect_one_line_error "$1" "$2"
  grep -Eqi "disk is full|too large|no space" err.txt || { cat err.txt; fail "the error does not say the disk is full or the file too large"; }
}
# At most 64 KiB a file.
limited() { (ulimit -f 64 && exec "$@"); }
mkdir lim
expect_exit 1 limited mipgen big.png -o lim/a.tx
expect_full mipgen lim/a.tx
expect_exit 1 limited mipgen big.png -o lim/a.exr
expect_full mipgen lim/a.exr
expect_exit 1 limited bumpnormal --procedural fbm --size 1024x1024 -o lim/n.png
expect_full bumpnormal lim/n.png
expect_no_file lim/a.tx lim/a.exr lim/n.png
expect_no_temporaries lim
# Within the limit, the same run succeeds (the limit is what failed).
make_checker small.png 16
expect_exit 0 limited mipgen small.png -o lim/small.tx
# A full tmpfs, where mounting is allowed.
mkdir small
if mount -t tmpfs -o size=200k tmpfs small 2>/dev/null; then
  trap 'umount "$PWD/small" 2>/dev/null || true' EXIT
  expect_exit 1 mipgen big.png -o small/a.tx
  expect_full mipgen small/a.tx
  expect_exit 1 mipgen big.png -o ok.tx --levels-out 'small/l_%d.png'
  expect_full mipgen small/l_
  expect_exit 1 bumpnormal --procedural fbm --size 1024x1024 -o small/n.png
  expect_full bumpnormal small/n.png
  expect_no_file small/a.tx small/l_0.png small/n.png ok.tx
  expect_no_temporaries small
else
  echo "note: cannot mount a tmpfs here; the ulimit -f part ran"
fi
