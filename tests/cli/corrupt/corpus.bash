# Helpers of the bad-file corpus tests (sourced after lib.sh; not a case).
# The corpus is made afresh into ./corpus (the scratch folder's) by
# corpus/make_corpus.py, beside this file (generator.sh checks that it makes
# the committed files), with the FIFOs the scenes name beside it.

make_corpus() {
  python3 "$TEXKIT_SRC/tests/cli/corrupt/corpus/make_corpus.py" corpus >/dev/null
  mkfifo corpus/fifo.tx corpus/fifo.obj
  mkdir -p out
}

# The 4 GiB bound of a run: ulimit -v; under AddressSanitizer (a
# TEXKIT_SANITIZE build, which maps terabytes of shadow memory and cannot
# start under ulimit -v) its allocator's own limits instead: no allocation
# over 4 GiB (it fails as std::bad_alloc does), and the process killed past
# 8 GiB resident (the sanitizer's shadow and quarantine on top of the 4).
limit_memory() {
  if [ -n "${TEXKIT_SANITIZED:-}" ]; then
    export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}max_allocation_size_mb=4096:allocator_may_return_null=1:hard_rss_limit_mb=8192"
  else
    ulimit -v 4194304
  fi
}

# refuses SUBJECT TOOL ARGS...: TOOL (run in ./corpus, on the inputs it is
# given) exits 1 or 2 within 60 s and under 4 GiB of memory, never by a
# signal; stderr is one line "TOOL: error: ..." naming SUBJECT as a path of
# its own (names_path: image_tools' scene_of_FILE.json holds FILE); stdout is
# empty; nothing is left in ../out (its outputs) and no temporary anywhere;
# every file of the corpus is unchanged.
refuses() {
  local subject=$1 tool=$2; shift 2
  local got
  set +e
  (cd corpus && limit_memory && exec timeout -s KILL 60 "$tool" "$@") >out.txt 2>err.txt
  got=$?
  set -e
  if [ "$got" -ne 1 ] && [ "$got" -ne 2 ]; then
    echo "--- stderr"; cat err.txt
    fail "'$tool $*' on $subject exited $got, expected 1 or 2 (>= 128: a signal; 137: killed after 60 s or out of memory)"
  fi
  expect_one_line_error_path "$tool" "$subject"
  [ -z "$(ls -A out)" ] || fail "'$tool $*' left $(ls -A out) at its output path"
  expect_no_temporaries .
  RUNS=$((RUNS + 1))
}

# corpus_unchanged: every corpus file still has the bytes it was made with.
corpus_unchanged() {
  python3 "$TEXKIT_SRC/tests/cli/corrupt/corpus/make_corpus.py" pristine >/dev/null
  for f in pristine/*; do
    cmp -s "$f" "corpus/$(basename "$f")" || fail "corpus/$(basename "$f") was changed by a tool"
  done
}

# The tools that read images, each with tiny outputs; image FILE.
image_tools() {
  local f=$1
  refuses "$f" mipgen "$f" -o ../out/t.tx
  refuses "$f" bumpnormal "$f" -o ../out/n.png
  refuses "$f" spheremap "$f" -o ../out/s.png --size 8
  refuses "$f" cubemap2sphere "$f" -o ../out/c.png --size 8
  # texrender reads it as a texture of a scene
  printf '{"image": {"width": 8, "height": 8}, "objects": [{"type": "plane", "material": {"texture": "%s"}}]}\n' \
    "$f" >"corpus/scene_of_$f.json"
  refuses "$f" texrender "scene_of_$f.json" -o ../out/r.png
  rm "corpus/scene_of_$f.json"
}

# The tools that read scenes; scene FILE, the error naming SUBJECT.
scene_tools() {
  local f=$1 subject=${2:-$1}
  refuses "$subject" texrender "$f" -o ../out/r.png
  refuses "$subject" spheremap --scene "$f" --at 0,0,0 -o ../out/s.png --size 8
  refuses "$subject" shadowbake "$f" --light 0 -o ../out/m.exr --size 8
}
