# Exit codes mean the same in every tool: 0 done (also -u up to date,
# --help, --version, --completion), 1 the work failed (an input file missing
# or broken, an output that cannot be written), 2 a usage error; and every
# man page's EXIT STATUS says so in the same words.
source "$TEXKIT_CLI_LIB"
source "$TEXKIT_SRC/tests/cli/common/helpers.bash"
small_inputs
printf 'not an image' >broken.png
printf 'not an image' >broken.exr
printf '{"objects": [' >broken.json

for tool in $TEXKIT_TOOLS; do
  # shellcheck disable=SC2046
  set -- $(base_args "$tool")
  input=$1 args=("${@:2}") o=0
  while [ "${args[o]}" != -o ]; do o=$((o + 1)); done
  out=${args[o + 1]}
  expect_exit 0 "$tool" "$@"
  [ -s "$out" ] || fail "$tool: exit 0 but no $out"
  expect_exit 0 "$tool" "$@" -u
  expect_exit 0 "$tool" --help
  expect_exit 0 "$tool" --version
  expect_exit 0 "$tool" --completion bash
  rm -f "$out"
  # 1: the input is missing, is not what it should be, the output folder is missing.
  shift
  expect_exit 1 "$tool" "missing.${input##*.}" "$@"
  expect_one_line_error "$tool" "missing.${input##*.}"
  broken=broken.${input##*.}
  [ "$tool" = cubemap2sphere ] && broken=broken.exr
  expect_exit 1 "$tool" "$broken" "$@"
  expect_one_line_error "$tool" "$broken"
  args[o + 1]=nofolder/$out
  expect_exit 1 "$tool" "$input" "${args[@]}"
  expect_one_line_error "$tool" "nofolder/$out"
  # 2: usage.
  expect_exit 2 "$tool"
  expect_exit 2 "$tool" "$input" "$@" --no-such-option
  expect_one_line_error "$tool" "--no-such-option"
  expect_no_file "$out"
  expect_no_temporaries
done

# The EXIT STATUS sections: the same text in every page, but for the lines
# that begin "For TOOL:" (what is particular to the tool) and the tool's name.
exit_status() {  # PAGE TOOL: the section, the particular lists dropped, TOOL as @
  awk '/^\.SH /{p = ($2 == "EXIT")} p' "$1" |
    awk '/^For [a-z0-9]+:/{skip=1} /^\.(TP|PP|SH)/{skip=0} !skip' | sed "s/$2/@/g"
}
exit_status "$TEXKIT_SRC/man/mipgen.1" mipgen >reference.txt
grep -q "Every texkit tool exits with the same three codes" reference.txt || fail "mipgen(1) has no common EXIT STATUS"
for tool in $TEXKIT_TOOLS; do
  page=$TEXKIT_SRC/man/$tool.1
  exit_status "$page" "$tool" >section.txt
  diff reference.txt section.txt || fail "$tool(1): EXIT STATUS differs from mipgen(1)'s"
  grep -q "^For $tool: " "$page" || fail "$tool(1): EXIT STATUS says nothing particular to $tool"
done
echo "exit codes: 0, 1 and 2 alike in every tool and page"
