# cubemap2sphere(1) and `cubemap2sphere --help` document the same options.
source "$TEXKIT_CLI_LIB"
check_man_matches_help cubemap2sphere "${CUBEMAP2SPHERE_MAN:-$TEXKIT_SRC/man/cubemap2sphere.1}"
