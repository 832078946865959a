# No arguments: usage on stderr, exit 2.
source "$TEXKIT_CLI_LIB"
expect_exit 2 mipgen
grep -q "Usage:" err.txt || fail "no usage on stderr"
[ ! -s out.txt ] || fail "stdout not empty"
