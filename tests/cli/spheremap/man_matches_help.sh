# spheremap(1) and `spheremap --help` document the same options (lib.sh).
# SPHEREMAP_MAN overrides the page to check (used to test this test).
source "$TEXKIT_CLI_LIB"
check_man_matches_help spheremap "${SPHEREMAP_MAN:-$TEXKIT_SRC/man/spheremap.1}"
