# Every man page with an EXAMPLES section has its case here,
# man_examples_PAGE.sh, and every command of every page is a program the
# cases know (EXAMPLE_PROGRAMS): no example is left untried.
source "$TEXKIT_CLI_LIB"
source "$TEXKIT_SRC/tests/cli/common/helpers.bash"
for page in "$TEXKIT_SRC"/man/*.[1-9]; do
  grep -q '^\.SH EXAMPLES' "$page" || continue
  name=$(basename "$page"); name=${name%.1}; name=${name/./}
  [ -f "$TEXKIT_SRC/tests/cli/common/man_examples_$name.sh" ] || fail "no man_examples_$name.sh for $(basename "$page")"
  # A line of a block that looks like a command (a word, a space, a dash
  # or a file) but is not one the cases run.
  man_example_blocks "$page" | grep -E '^[a-z][a-z0-9-]+ [-a-z0-9_.'"'"']' | grep -vE '^(#|")' >lines.txt || true
  man_example_commands "$page" >commands.txt
  if grep -vxFf commands.txt lines.txt; then fail "$(basename "$page"): EXAMPLES lines that no case runs (above)"; fi
done
echo "every EXAMPLES command of every page is run"
