# Bash completion: every tool's script is what `TOOL --completion bash`
# prints (the build writes it from the same CLI11 definitions as --help); in
# bash it offers every option --help declares, the words of every option
# that takes words, the colour spaces of the config, files where a file goes,
# and nothing after a number.
source "$TEXKIT_CLI_LIB"
source "$TEXKIT_SRC/tests/cli/common/helpers.bash"
built=$TEXKIT_BIN/../completion

# complete_words TOOL WORD...: what bash offers for the last WORD (the words
# as bash splits them, the tool's name first), one a line, sorted.
complete_words() {
  local tool=$1; shift
  bash -c '
    source "$1"; shift
    COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1))
    _texkit_$1
    printf "%s\n" "${COMPREPLY[@]}"' complete "$built/$tool" "$tool" "$@" | sort
}
# expect_completion TOOL "WANTED WORDS" WORD...
expect_completion() {
  local tool=$1 want; want=$(tr ' ' '\n' <<<"$2" | { grep . || true; } | sort); shift 2
  local got; got=$(complete_words "$tool" "$@")
  [ "$got" = "$want" ] || fail "completing '$tool $*': got '$(echo $got)', wanted '$(echo $want)'"
}

for tool in $TEXKIT_TOOLS; do
  [ -f "$built/$tool" ] || fail "the build wrote no completion for $tool"
  "$tool" --completion bash >script.txt
  same_bytes script.txt "$built/$tool"
  [ "$(bash -c "source '$built/$tool'; complete -p $tool")" = "complete -F _texkit_$tool $tool" ] ||
    fail "$tool: the script does not register _texkit_$tool"
  # Every option that --help declares, and no other, after a dash.
  "$tool" --help | grep -E '^  -' | awk '{print $1}' | tr ',' '\n' | grep -E '^-' | sort >declared.txt
  complete_words "$tool" - >offered.txt
  diff declared.txt offered.txt || fail "$tool: the options completed are not those of --help"
  # The words of every option whose --help lists them as TEXT:{a,b,c}.
  "$tool" --help | grep -oE '^  (-[a-z],)?--[a-z0-9-]+ [A-Z]+:\{[^}]*\}' | while read -r names type; do
    words=$(sed 's/.*{\(.*\)}/\1/' <<<"$type" | tr ',' ' ')
    for name in $(tr ',' ' ' <<<"$names"); do
      expect_completion "$tool" "$words" "$name" ""
    done
  done
  expect_completion "$tool" "" --threads 1
done
# Some by hand: a prefix, --option=value, a file, nothing after a number.
expect_completion mipgen "--filter --fixnan --format" --f
expect_completion mipgen "periodic" in.png --wrap = per
expect_completion mipgen "periodic" in.png --swrap per
expect_completion bumpnormal "slopes" --kind sl
expect_completion texrender "miplevel" scene.json --aov m
expect_completion bumpnormal "perlin" --procedural per
touch brick_base.png brick_normal.png
expect_completion mipgen "brick_base.png brick_normal.png" brick_
expect_completion mipgen "brick_base.png brick_normal.png" in.png -o brick_
expect_completion shadowbake "" scene.json --size 10
# Colour spaces: the built-in config's, $OCIO's, or that of --colorconfig.
expect_completion mipgen "linear sRGB Rec709 Gamma2.2 raw" in.png --colorspace ""
expect_completion spheremap "sRGB" in.exr --out-colorspace s
make_two_space_config two.ocio
expect_completion mipgen "scene_lin plain" in.png --colorconfig two.ocio --colorspace ""
OCIO=two.ocio expect_completion cubemap2sphere "scene_lin" c.exr --colorspace s
echo "bash completion: every option and word of every tool"
