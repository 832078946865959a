# Helpers for the CLI test cases (sourced). Every check prints what it
# expected and what it got, then fails the case.

fail() { echo "FAIL: $*" >&2; exit 1; }

# expect_exit CODE CMD...: runs CMD, keeps stdout in ./out.txt and stderr in
# ./err.txt, and fails unless it exits with CODE.
expect_exit() {
  local want=$1; shift
  set +e
  "$@" >out.txt 2>err.txt
  local got=$?
  set -e
  if [ "$got" -ne "$want" ]; then
    echo "--- stdout"; cat out.txt; echo "--- stderr"; cat err.txt
    fail "'$*' exited $got, expected $want"
  fi
}

# expect_one_line_error TOOL SUBJECT: stderr is exactly one line
# "TOOL: error: ..." that names SUBJECT.
expect_one_line_error() {
  local tool=$1 subject=$2
  [ "$(wc -l <err.txt)" -eq 1 ] || { cat err.txt; fail "stderr is not one line"; }
  grep -q "^$tool: error: " err.txt || { cat err.txt; fail "stderr does not start with '$tool: error: '"; }
  grep -qF -- "$subject" err.txt || { cat err.txt; fail "the error does not name '$subject'"; }
  [ ! -s out.txt ] || { cat out.txt; fail "stdout is not empty on error"; }
}

# expect_no_file PATH...: none of them exists.
expect_no_file() {
  for f in "$@"; do [ ! -e "$f" ] || fail "'$f' exists but should not"; done
}

# expect_no_temporaries: no texkit temporary file is left in the folder.
expect_no_temporaries() {
  local left
  left=$(find "${1:-.}" -name '.*.tmp-*' | head -5)
  [ -z "$left" ] || fail "temporary files left behind: $left"
}

# same_bytes A B
same_bytes() { cmp -s "$1" "$2" || fail "'$1' and '$2' differ"; }

# idiff_ok A B [idiff options]: OpenImageIO's idiff says they match.
idiff_ok() {
  local a=$1 b=$2; shift 2
  idiff "$@" "$a" "$b" >idiff.txt 2>&1 || { cat idiff.txt; fail "idiff: '$a' and '$b' differ beyond the thresholds"; }
}

# Golden images: compare with tests/cli/golden/NAME, or (re)write the golden
# when TEXKIT_UPDATE_GOLDENS=1.
golden_ok() {
  local file=$1 name=$2; shift 2
  local golden="$TEXKIT_SRC/tests/cli/golden/$name"
  if [ "${TEXKIT_UPDATE_GOLDENS:-0}" = 1 ]; then
    mkdir -p "$(dirname "$golden")"
    cp "$file" "$golden"
    echo "updated golden $golden"
    return 0
  fi
  [ -f "$golden" ] || fail "no golden $golden (run with TEXKIT_UPDATE_GOLDENS=1 to make it)"
  idiff_ok "$file" "$golden" "$@"
}

# make_checker FILE N: an N x N one-pixel black-and-white 8-bit sRGB checker.
make_checker() {
  oiiotool --pattern checker:width=1:height=1:color1=1,1,1:color2=0,0,0 "$2x$2" 3 -d uint8 -o "$1"
}
