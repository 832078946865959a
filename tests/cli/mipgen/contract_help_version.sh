# --help and --version succeed and print to stdout.
source "$TEXKIT_CLI_LIB"
expect_exit 0 mipgen --help
grep -q "Usage: mipgen" out.txt || fail "--help shows no usage"
grep -q -- "--filter" out.txt || fail "--help does not list --filter"
grep -q "default mitchell" out.txt || fail "--help does not name the default filter"
expect_exit 0 mipgen --version
grep -Eq "^mipgen \(texkit\) [0-9]+\.[0-9]+\.[0-9]+$" out.txt || { cat out.txt; fail "--version"; }
