# --check-args (issue 21, item 10): every tool parses and checks its options
# and their values as a run would, without reading an input or writing
# anything, and exits 0 (the run would start) or 2 with the run's one-line
# usage error. The inputs named here do not exist: a check that read them
# would fail.
source "$TEXKIT_CLI_LIB"
source "$TEXKIT_SRC/tests/cli/common/helpers.bash"
# checks_ok TOOL ARGS...: exit 0, nothing on stdout or stderr, nothing made.
checks_ok() {
  expect_exit 0 "$@" --check-args
  [ ! -s out.txt ] && [ ! -s err.txt ] || { cat out.txt err.txt; fail "'$*': --check-args printed something"; }
  [ -z "$(ls)" ] || [ "$(ls)" = "$(printf 'err.txt\nout.txt')" ] || { ls; fail "'$*': --check-args made files"; }
}
# check_refuses TOOL TEXT ARGS...: exit 2, one line that says TEXT.
check_refuses() {
  local tool=$1 text=$2; shift 2
  expect_usage_error "$tool" --check-args "$@"
  grep -qF -- "$text" err.txt || { cat err.txt; fail "'$tool --check-args $*' does not say: $text"; }
}
UNWANTED_OUTPUTS="out.tx out.png out.exr out.d"

checks_ok mipgen in.png -o out.tx --wrap periodic -u -v
checks_ok bumpnormal --procedural fbm:freq=4 --size 8x8 -o out.png
checks_ok bumpnormal height.png -o out.exr --kind slopes
checks_ok spheremap sky.exr -o out.exr --layout cube --size 8
checks_ok cubemap2sphere 'cube_%.exr' -o out.png
checks_ok shadowbake scene.json --light sun -o out.exr --size 64
checks_ok texrender scene.json -o out.png --sampling bilinear
# The option errors of every tool.
for tool in $TEXKIT_TOOLS; do
  check_refuses "$tool" "unknown option" in.png -o out.exr --no-such-option
done
check_refuses mipgen "--wrp: unknown option (did you mean --wrap?)" in.png -o out.tx --wrp periodic
# Values checked after parsing, needing no input: the output's kind, options
# that go together, -u with standard output.
check_refuses mipgen "cannot tell the texture format" in.png -o out.png
check_refuses mipgen "--tile: TIFF tiles must be multiples of 16" in.png -o out.tx --tile 24 24
check_refuses mipgen "-u: needs an output file to compare with" in.png -o - -u
check_refuses mipgen "--colorspace: 'sRBG' is not a colour space" in.png -o out.tx --colorspace sRBG
check_refuses bumpnormal "--size: --procedural needs --size" --procedural fbm -o out.png
check_refuses bumpnormal "slopes are signed floats" height.png -o out.png --kind slopes
check_refuses bumpnormal "unknown key 'frq' for fbm" --procedural fbm:frq=2 --size 8x8 -o out.png
check_refuses spheremap "--at: --scene needs --at" --scene scene.json -o out.exr
check_refuses cubemap2sphere "a % pattern names six cube faces" 'cube_%.exr' -o 'out_%.exr'
check_refuses shadowbake "--softness: goes with --bake-object" scene.json --light sun -o out.exr --softness 2
check_refuses shadowbake "--kind: moments make a shadow map" scene.json --light sun -o out.exr --bake-object floor --kind moments
check_refuses shadowbake "--box: '1,2' is not X0,Y0,Z0,X1,Y1,Z1" scene.json --light sun -o out.exr --box 1,2
check_refuses texrender "--aov: depth is data" scene.json -o out.png --aov depth
check_refuses texrender "--size: goes with --cubemap-at" scene.json -o out.exr --size 8
[ "$(ls | sort | tr '\n' ' ')" = "err.txt out.txt " ] || { ls; fail "--check-args left files"; }
echo "--check-args: every tool checks its options without reading or writing"
