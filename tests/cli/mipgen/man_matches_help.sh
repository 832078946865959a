# mipgen(1) and `mipgen --help` document the same options (lib.sh).
# MIPGEN_MAN overrides the page to check (used to test this test).
source "$TEXKIT_CLI_LIB"
check_man_matches_help mipgen "${MIPGEN_MAN:-$TEXKIT_SRC/man/mipgen.1}"
