# Pipes: "-" as INPUT reads standard input, "-o -" writes standard output
# (format from --format, else the input's), in every tool; the bytes are the
# same as through files; the errors of a pipe are one line each; nothing is
# left in TMPDIR, also when the reader of the pipe goes away.
source "$TEXKIT_CLI_LIB"
source "$TEXKIT_SRC/tests/cli/common/helpers.bash"
small_inputs
mkdir tmp
export TMPDIR=$PWD/tmp
nothing_in_tmpdir() {
  [ -z "$(ls -A tmp)" ] || fail "left in TMPDIR after $1: $(ls -A tmp)"
}

# 1. Every tool writes standard output: the same bytes as its file.
for tool in $TEXKIT_TOOLS; do
  # shellcheck disable=SC2046
  set -- $(base_args "$tool")
  args=("$@") o=0
  while [ "${args[o]}" != -o ]; do o=$((o + 1)); done
  out=${args[o + 1]} ext=${out##*.}
  "$tool" "$@" -q
  args[o + 1]=-
  "$tool" "${args[@]}" --format "$ext" -q >"piped.$ext" || fail "$tool -o - --format $ext failed"
  same_bytes "$out" "piped.$ext"
  nothing_in_tmpdir "$tool -o -"
  # The tools that read an image read standard input too: the same bytes.
  case $tool in
    shadowbake | texrender) ;;
    *)
      args[0]=- args[o + 1]=$out.stdin.$ext
      "$tool" "${args[@]}" -q <"$1" || fail "$tool - <$1 failed"
      same_bytes "$out" "$out.stdin.$ext"
      nothing_in_tmpdir "$tool -" ;;
  esac
  rm -f "$out" "piped.$ext" "$out.stdin.$ext"
done

# 2. The pipeline, with no file between the tools: what the two runs
# through a file give.
bumpnormal --procedural fbm:freq=8 --size 128x128 -o - --format png |
  mipgen - -o rock_n.tx --normal-map
bumpnormal --procedural fbm:freq=8 --size 128x128 -o rock_n.png
mipgen rock_n.png -o rock_n_files.tx --normal-map
same_bytes rock_n.tx rock_n_files.tx
# Without --format, -o - writes the input's format (mipgen: .tx, or .exr for
# an .exr); a PNG piped into bumpnormal comes out as a PNG.
bumpnormal in.png -o - -q | cmp -s - <(bumpnormal in.png -o in_n.png -q && cat in_n.png) ||
  fail "bumpnormal in.png -o - is not the PNG that -o in_n.png writes"
mipgen sky.exr -o - -q | head -c 4 | od -An -tx1 | grep -q "76 2f 31 01" ||
  fail "mipgen sky.exr -o - did not write OpenEXR"
mipgen in.png -o - -q | head -c 4 | od -An -tx1 | grep -q "49 49 2a 00" ||
  fail "mipgen in.png -o - did not write TIFF"

# 3. --depfile and -u with standard input: the depfile lists no temporary,
# and -u compares what the pipe holds, as a file's pixels: the same bytes
# again are up to date, other bytes are not.
mipgen - -o d.tx --depfile d.d <in.png
grep -q '^d.tx:' d.d || { cat d.d; fail "the depfile's target is not d.tx"; }
if grep -q 'texkit-stdin\|standard' d.d; then cat d.d; fail "the depfile names standard input"; fi
mipgen - -o d.tx -u -v <in.png 2>log.txt
grep -q "up to date" log.txt || { cat log.txt; fail "-u redid a run whose standard input held the same pixels"; }
oiiotool in.png --mulc 0.5 -o other.png
mipgen - -o d.tx -u -v <other.png 2>log.txt
if grep -q "up to date" log.txt; then cat log.txt; fail "-u skipped a run whose standard input held other pixels"; fi

# 4. Errors: one line, exit 1 (the data) or 2 (the command), nothing left.
expect_exit 1 mipgen - -o e.tx </dev/null
expect_one_line_error mipgen "standard input: is empty"
printf 'hello' >junk.bin
expect_exit 1 mipgen - -o e.tx <junk.bin
expect_one_line_error mipgen "standard input: is not an image"
oiiotool in.png -o trunc_src.png && head -c 200 trunc_src.png >trunc.png
expect_exit 1 mipgen - -o e.tx <trunc.png
expect_one_line_error mipgen "standard input"
if grep -q "texkit-stdin" err.txt; then cat err.txt; fail "the error names the temporary, not standard input"; fi
expect_no_file e.tx
nothing_in_tmpdir "the errors of standard input"
usage_says mipgen "-u: needs an output file to compare with" in.png -o - -u
usage_says mipgen "--depfile: standard output" in.png -o - --depfile x.d
usage_says mipgen "--format: says the format of -o -" in.png -o x.tx --format exr
usage_says texrender "needs the format to write" scene.json -o -
usage_says texrender "a scene cannot come from standard input" - -o x.png
usage_says shadowbake "a scene cannot come from standard input" - --light sun -o x.exr
usage_says mipgen "--format" in.png -o - --format jpg
usage_says texrender "--format: write images as png" scene.json -o - --format tx
usage_says mipgen "--format: png is not a texture format" in.png -o - --format png
usage_says mipgen "only -o can write standard output" in.png -o x.tx --contact-sheet -
expect_no_file x.tx -
# Standard output or input that is a terminal (script(1) gives it one).
if command -v script >/dev/null; then
  script -qec "mipgen $PWD/in.png -o -" /dev/null >tty.txt 2>&1 </dev/null || true
  grep -q "mipgen: error: -o: '-' writes standard output, which is a terminal" tty.txt ||
    { cat tty.txt; fail "-o - on a terminal is not refused"; }
  script -qec "mipgen - -o $PWD/t.tx" /dev/null >tty.txt 2>&1 </dev/null || true
  grep -q "mipgen: error: INPUT: '-' reads standard input, which is a terminal" tty.txt ||
    { cat tty.txt; fail "- on a terminal is not refused"; }
fi
nothing_in_tmpdir "the usage errors"

# 5. The reader goes away: the writer ends (SIGPIPE, as cat does), and its
# temporary goes with it.
oiiotool --pattern noise:type=uniform 512x512 3 -d uint8 -o big.png
set +e
mipgen big.png -o - --format exr -q | head -c 10 >/dev/null
status=${PIPESTATUS[0]}
set -e
# 141 = 128 + SIGPIPE's 13: killed by the signal, as cat is (its handler
# removes the temporary and raises it again), not an exit of its own (1: an
# error, 0: success).
[ "$status" -eq 141 ] || fail "mipgen writing into a closed pipe exited $status, not 141 (128 + SIGPIPE)"
nothing_in_tmpdir "a closed pipe"
echo "pipes: every tool reads - and writes -o -, same bytes as files, errors one line"
