# The man page and --help must not drift apart (STYLE.md, item 12):
#   - every long option that `bumpnormal --help` prints, and every short option
#     it declares, is documented in the OPTIONS section of man/bumpnormal.1;
#   - every long option named in that OPTIONS section is declared by --help.
# The man page is roff, so `\-` is turned into `-` (and font escapes such as
# `\fB` are dropped) before comparing.
# Options of other programs that either text names, such as
# "maketx --bumpslopes" in the description of --kind, are not bumpnormal's and
# are left out of the comparison: a long option right after the name of
# another tool.
# BUMPNORMAL_MAN overrides the page to check (used to test this test).
source "$TEXKIT_CLI_LIB"

man="${BUMPNORMAL_MAN:-$TEXKIT_SRC/man/bumpnormal.1}"
[ -f "$man" ] || fail "no man page at $man"

# Removes "TOOL --option" for the other tools that the texts mention.
drop_foreign() {
  sed -E 's/(^|[^A-Za-z0-9_-])(maketx|mipgen|oiiotool|nvcompress|testtex|iinfo|idiff|exrenvmap)[[:space:]]+--[A-Za-z0-9][A-Za-z0-9_-]*/\1\2/g'
}

expect_exit 0 bumpnormal --help
cp out.txt help.txt

# Long options anywhere in the help text (declarations and mentions such as
# "a slope of --scale").
drop_foreign <help.txt | grep -oE -- '--[A-Za-z0-9][A-Za-z0-9-]*' | sort -u >help_long.txt || true
# Options that --help declares: the lines of its option list start with two
# spaces and a dash ("  -o,--output TEXT REQUIRED"); their first word is the
# comma-separated list of names.
grep -E '^  -' help.txt | awk '{print $1}' | tr ',' '\n' | grep -E '^-' | sort -u >help_declared.txt || true
grep -E -- '^--' help_declared.txt >help_declared_long.txt || true
grep -E -- '^-[A-Za-z0-9]$' help_declared.txt >help_declared_short.txt || true

[ "$(wc -l <help_declared_long.txt)" -ge 10 ] ||
  { cat help.txt; fail "found only $(wc -l <help_declared_long.txt) long options in --help; has its layout changed?"; }

# The OPTIONS section of the man page: from `.SH OPTIONS` to the next `.SH`,
# without roff comments, with `\-` as `-` and without font escapes.
awk '/^\.SH[ \t]/ { inopt = ($2 == "OPTIONS" || $2 == "\"OPTIONS\"") ; next }
     inopt && !/^\.\\"/ { print }' "$man" |
  sed -e 's/\\-/-/g' -e 's/\\f[BIRP]//g' -e 's/\\f(..//g' | drop_foreign >man_options.txt
[ -s man_options.txt ] || fail "$man has no OPTIONS section"
grep -oE -- '--[A-Za-z0-9][A-Za-z0-9-]*' man_options.txt | sort -u >man_long.txt || true
[ -s man_long.txt ] || fail "the OPTIONS section of $man names no long option"

problems=0

# 1. Every long option of --help is in the man page's OPTIONS section.
while read -r opt; do
  if ! grep -qxF -- "$opt" man_long.txt; then
    echo "$opt: printed by 'bumpnormal --help' but not in the OPTIONS section of $man" >&2
    problems=$((problems + 1))
  fi
done <help_long.txt

# 2. Every short option that --help declares is there too, as a word of its
#    own (not part of a longer option or of a word such as "-d float").
while read -r opt; do
  if ! grep -qE -- "(^|[^A-Za-z0-9-])$opt([^A-Za-z0-9-]|\$)" man_options.txt; then
    echo "$opt: declared by 'bumpnormal --help' but not in the OPTIONS section of $man" >&2
    problems=$((problems + 1))
  fi
done <help_declared_short.txt

# 3. Every long option of the man page's OPTIONS section is declared by --help.
while read -r opt; do
  if ! grep -qxF -- "$opt" help_declared_long.txt; then
    echo "$opt: in the OPTIONS section of $man but not an option of 'bumpnormal --help'" >&2
    problems=$((problems + 1))
  fi
done <man_long.txt

[ "$problems" -eq 0 ] || fail "$problems difference(s) between 'bumpnormal --help' and $man"
