# shadowbake(1) and `shadowbake --help` document the same options (lib.sh).
source "$TEXKIT_CLI_LIB"
check_man_matches_help shadowbake "$TEXKIT_SRC/man/shadowbake.1"
