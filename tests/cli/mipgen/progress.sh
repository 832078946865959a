# --progress into a log: plain lines, no terminal codes, ending at n/n.
# Without it (and stderr not a terminal) nothing but errors and warnings.
source "$TEXKIT_CLI_LIB"
oiiotool --pattern noise 64x32 3 -d uint8 -o in.png
expect_exit 0 mipgen in.png -o out.tx --progress
grep -q $'\r' err.txt && fail "carriage returns in a log"
grep -q $'\033' err.txt && fail "terminal escapes in a log"
grep -q "^mipgen: reading 1/1$" err.txt || { cat err.txt; fail "no reading line"; }
tail -1 err.txt | grep -q "^mipgen: levels 7/7$" || { cat err.txt; fail "progress does not end at 7/7"; }
expect_exit 0 mipgen in.png -o out2.tx
[ ! -s err.txt ] || { cat err.txt; fail "output on stderr without --progress"; }
[ ! -s out.txt ] || fail "output on stdout"
