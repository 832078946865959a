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

# names_path PATH [FILE]: FILE (default err.txt) names PATH as a whole
# path: PATH is neither preceded by a character of a file name (a letter, a
# digit, '_', '-' or '.'; a folder's '/' may precede it) nor followed by one
# ('/' included; a '.' only at the end of a sentence). "cut.tx" is then not
# found in "scene_cut.tx.json", nor "a.png" in "a.png.tmp".
names_path() {
  # (In bash itself, no process a call: the corpus cases make hundreds.
  # The quoted "$1" in the pattern is matched as it is, not as a regex.)
  local pre='(^|[^A-Za-z0-9_.-])' post='($|[^A-Za-z0-9_./-]|\.($|[^A-Za-z0-9_]))' line
  local -a lines
  mapfile -t lines <"${2:-err.txt}"
  for line in "${lines[@]}"; do
    [[ $line =~ $pre"$1"$post ]] && return 0
  done
  return 1
}

# expect_one_line_error_path TOOL PATH: expect_one_line_error, and the line
# names PATH as a whole path (names_path), not as a part of another name.
expect_one_line_error_path() {
  expect_one_line_error "$1" "$2"
  names_path "$2" || { cat err.txt; fail "the error does not name '$2' as a path of its own (only within another name)"; }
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

# idiff_ok A B [idiff options]: OpenImageIO's idiff says they match: exit 0,
# so no pixel differs by more than -fail (idiff raises -warn to -fail).
# -failpercent and -warnpercent are refused: with idiff 2.4 the pixels that
# -failpercent lets pass are a warning (exit 1) unless -warn and -warnpercent
# say the same, so a percentage there never allowed anything; a case says
# what it allows with -fail (and -hardfail, -allowfailures).
idiff_ok() {
  local a=$1 b=$2; shift 2
  case " $* " in
    *" -failpercent "* | *" -warnpercent "*) fail "idiff_ok: -failpercent and -warnpercent are inert with idiff 2.4; say what the case allows with -fail" ;;
  esac
  idiff "$@" "$a" "$b" >idiff.txt 2>&1 || { cat idiff.txt; fail "idiff: '$a' and '$b' differ beyond the thresholds"; }
}

# updating_goldens: true when TEXKIT_UPDATE_GOLDENS=1 asks the golden tests
# to rewrite their goldens in the source tree. Under CI (CI set, and not
# "false" or "0") that would make every golden test pass: it is refused, and
# the case fails.
updating_goldens() {
  [ "${TEXKIT_UPDATE_GOLDENS:-0}" = 1 ] || return 1
  case "${CI:-}" in
    "" | false | 0) return 0 ;;
    *) fail "TEXKIT_UPDATE_GOLDENS=1 is refused under CI (CI=$CI): it would rewrite the goldens instead of testing them" ;;
  esac
}

# Golden images: compare with tests/cli/golden/NAME, or (re)write the golden
# when TEXKIT_UPDATE_GOLDENS=1 (never under CI: updating_goldens).
golden_ok() {
  local file=$1 name=$2; shift 2
  local golden="$TEXKIT_SRC/tests/cli/golden/$name"
  if updating_goldens; then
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

# psnr_of A B: the PSNR of B against A (oiiotool --diff, peak 1), or
# nothing when they are identical.
psnr_of() {
  oiiotool "$1" $(colour_only "$1") "$2" $(colour_only "$2") --diff 2>&1 | awk '/Peak SNR/ {print $4}' || true
}

# psnr_at_least A B DB: the PSNR of B against A (oiiotool --diff, peak 1)
# is at least DB decibels.
# (texrender's beauty images carry a coverage alpha; the colour is compared.)
psnr_at_least() {
  local diff psnr
  diff=$(oiiotool "$1" $(colour_only "$1") "$2" $(colour_only "$2") --diff 2>&1 || true)
  psnr=$(awk '/Peak SNR/ {print $4}' <<<"$diff")
  # (Identical images: oiiotool prints PASS and no figures.)
  [ -n "$psnr" ] || { [ "$(awk '/RMS error/ {print $4}' <<<"$diff")" = 0 ] && return 0
    grep -qx "PASS" <<<"$diff" && { echo "$2 vs $1: identical"; return 0; }
    fail "no PSNR for $1 vs $2: $diff"; }
  awk -v p="$psnr" -v m="$3" 'BEGIN {exit !(p >= m)}' ||
    fail "$2 vs $1: PSNR $psnr dB, below $3 dB"
  echo "$2 vs $1: PSNR $psnr dB (at least $3)"
}

# colour_only FILE: the oiiotool option that keeps FILE's R, G, B when it
# also has an alpha (R, G, B, A), else nothing.
colour_only() {
  iinfo -v "$1" | grep -q "channel list: R, G, B, A$" && echo "--ch R,G,B" || true
}

# value FILE X Y [N]: the first N channels (default 1) of FILE's pixel at
# (X, Y), as oiiotool --printstats prints them ("0.080000 0.080000 ...").
value() {
  oiiotool "$1" --cut "1x1+$2+$3" --printstats |
    awk -v n="${4:-1}" '/Avg/ {s = $3; for (i = 1; i < n; i++) s = s " " $(3 + i); print s}'
}

# mirror_sphere_scene FILE ENV SEGMENTS: a texrender scene (200 x 200) of a
# mirror sphere of radius 1 and SEGMENTS segments, Phong-shaded, reflecting
# the environment map ENV, seen from 3 units away on +z (the scene
# tests/reference's glref and texkit_reflection_truth render too).
mirror_sphere_scene() {
  cat >"$1" <<JSON
{
  "camera": {"position": [0, 0, 3], "look_at": [0, 0, 0], "fov": 40},
  "image": {"width": 200, "height": 200},
  "objects": [{"type": "sphere", "scale": [2, 2, 2], "segments": $3,
               "material": {"environment": "$2", "shading": "phong"}}]
}
JSON
}

# make_sky FILE W: a smooth W x W/2 float lat-long environment with no seam:
# a sky gradient from top to bottom (the same along every row, so the poles
# and the seam are consistent) and a soft warm "sun" left of centre (on +x,
# away from the seam and the poles).
make_sky() {
  local w=$2 h=$(($2 / 2)) s=$(($2 / 8))
  oiiotool --pattern constant:color=1.5,1.2,0.6 ${s}x${s} 3 \
    --pattern constant:color=0,0,0 ${w}x${h} 3 --paste +$((w / 4 - s / 2))+$((h / 2 - s / 2)) \
    --blur $((s + 1))x$((s + 1)) -d float -o "$1.sun.exr"
  oiiotool --pattern fill:top=0.2,0.4,1.0:bottom=0.9,0.7,0.4 ${w}x${h} 3 "$1.sun.exr" --add \
    -d float -o "$1"
  rm -f "$1.sun.exr"
}

# check_man_matches_help TOOL MANPAGE: the man page and --help must not drift
# apart (STYLE.md, item 12):
#   - every long option that `TOOL --help` prints, and every short option it
#     declares, is documented in the OPTIONS section of MANPAGE;
#   - every long option named in that OPTIONS section is declared by --help.
# The page is roff, so `\-` is turned into `-` (and font escapes such as `\fB`
# are dropped) before comparing. Options of other programs that either text
# names ("maketx --bumpslopes") are left out: a long option right after the
# name of another tool.
check_man_matches_help() {
  local tool=$1 man=$2
  [ -f "$man" ] || fail "no man page at $man"
  # Removes "TOOL --option" for the other tools that the texts mention.
  drop_foreign() {
    sed -E 's/(^|[^A-Za-z0-9_-])(maketx|mipgen|oiiotool|nvcompress|testtex|iinfo|idiff|exrenvmap)[[:space:]]+--[A-Za-z0-9][A-Za-z0-9_-]*/\1\2/g'
  }

  expect_exit 0 "$tool" --help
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
      echo "$opt: printed by '$tool --help' but not in the OPTIONS section of $man" >&2
      problems=$((problems + 1))
    fi
  done <help_long.txt

  # 2. Every short option that --help declares is there too, as a word of its
  #    own (not part of a longer option or of a word such as "-d float").
  while read -r opt; do
    if ! grep -qE -- "(^|[^A-Za-z0-9-])$opt([^A-Za-z0-9-]|\$)" man_options.txt; then
      echo "$opt: declared by '$tool --help' but not in the OPTIONS section of $man" >&2
      problems=$((problems + 1))
    fi
  done <help_declared_short.txt

  # 3. Every long option of the man page's OPTIONS section is declared by --help.
  while read -r opt; do
    if ! grep -qxF -- "$opt" help_declared_long.txt; then
      echo "$opt: in the OPTIONS section of $man but not an option of '$tool --help'" >&2
      problems=$((problems + 1))
    fi
  done <man_long.txt

  [ "$problems" -eq 0 ] || fail "$problems difference(s) between '$tool --help' and $man"
}

# expect_usage_help_version TOOL WORD [WHAT]: the contract's first lines.
# TOOL alone prints its usage on stderr (exit 2); --help exits 0 and names
# WORD (else the case fails saying "--help WHAT", by default "lists no
# WORD"); --version exits 0 with "TOOL (texkit) VERSION".
expect_usage_help_version() {
  local tool=$1 word=$2 what=${3:-lists no $2}
  expect_exit 2 "$tool"
  grep -q "Usage:" err.txt || fail "no usage"
  expect_exit 0 "$tool" --help
  grep -q -- "$word" out.txt || fail "--help $what"
  expect_exit 0 "$tool" --version
  grep -Eq "^$tool \(texkit\) [0-9.]+$" out.txt || fail "--version"
}

# expect_usage_error TOOL ARGS...: TOOL ARGS exits 2 with exactly one line
# "TOOL: error: ..." on stderr, and leaves none of the files named in
# $UNWANTED_OUTPUTS and no temporary behind.
expect_usage_error() {
  local tool=$1; shift
  expect_exit 2 "$tool" "$@"
  [ "$(wc -l <err.txt)" -eq 1 ] || { cat err.txt; fail "'$tool $*': stderr is not one line"; }
  grep -q "^$tool: error: " err.txt || { cat err.txt; fail "'$tool $*': no '$tool: error:'"; }
  # shellcheck disable=SC2086
  expect_no_file ${UNWANTED_OUTPUTS:-}
  expect_no_temporaries
}

# wait_for_temporary PID [DIR]: waits until a texkit temporary exists in DIR
# (default .) while PID runs; fails if PID ends, or 60 s pass, first (the
# signal would then test nothing).
wait_for_temporary() {
  local pid=$1 dir=${2:-.} i
  for ((i = 0; i < 6000; i++)); do
    compgen -G "$dir/.*.tmp-*" >/dev/null && return 0
    kill -0 "$pid" 2>/dev/null || fail "the run ended before a temporary appeared in $dir: no signal was tested"
    sleep 0.01
  done
  fail "no temporary appeared in $dir within 60 s"
}

# interrupt_while_writing SIG CMD...: starts CMD, sends SIG once a temporary
# of it exists, and checks that CMD ends with status 128 + SIG's number (the
# default action, as the shell reports it) and leaves no temporary. (What it
# leaves at its outputs is for the caller to check.)
interrupt_while_writing() {
  local sig=$1; shift
  "$@" >/dev/null 2>signal_err.txt &
  local pid=$!
  wait_for_temporary "$pid"
  kill -s "$sig" "$pid"
  local rc=0
  wait "$pid" || rc=$?
  local want=$((128 + $(kill -l "$sig")))
  [ "$rc" -eq "$want" ] || { cat signal_err.txt; fail "SIG$sig while writing: '$*' exited $rc, expected $want (128 + $(kill -l "$sig"))"; }
  expect_no_temporaries
}
