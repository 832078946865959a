# bumpnormal(1) and `bumpnormal --help` document the same options (lib.sh).
# BUMPNORMAL_MAN overrides the page to check (used to test this test).
source "$TEXKIT_CLI_LIB"
check_man_matches_help bumpnormal "${BUMPNORMAL_MAN:-$TEXKIT_SRC/man/bumpnormal.1}"
