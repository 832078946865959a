# A full disk fails the run (exit 1, one line) and leaves no partial asset,
# also for writers that do not report write errors themselves (PNG).
# Needs a small tmpfs (root); skipped (exit 77) where mounting is not allowed.
source "$TEXKIT_CLI_LIB"
mkdir -p small
mount -t tmpfs -o size=200k tmpfs small 2>/dev/null || { echo "SKIP: cannot mount a tmpfs here"; exit 77; }
trap 'umount "$PWD/small" 2>/dev/null || true' EXIT
oiiotool --pattern noise:seed=1 512x512 3 -d uint8 -o big.png
expect_exit 1 mipgen big.png -o small/a.tx
expect_one_line_error mipgen small/a.tx
expect_exit 1 mipgen big.png -o ok.tx --levels-out 'small/l_%d.png'
expect_one_line_error mipgen small/l_
expect_exit 1 bumpnormal --procedural fbm --size 1024x1024 -o small/n.png
expect_one_line_error bumpnormal small/n.png
expect_no_file small/a.tx small/l_0.png small/n.png ok.tx
expect_no_temporaries small
