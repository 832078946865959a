# texrender(1) and `texrender --help` document the same options (lib.sh).
# TEXRENDER_MAN overrides the page to check (used to test this test).
source "$TEXKIT_CLI_LIB"
check_man_matches_help texrender "${TEXRENDER_MAN:-$TEXKIT_SRC/man/texrender.1}"
