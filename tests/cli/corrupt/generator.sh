# corpus/make_corpus.py (tests/cli/corrupt/corpus/, beside this script)
# makes the committed corpus byte for byte; the files over 64 KiB (a 10 MB
# line, a face of 100k indices, depth 10^6) are not committed
# (corpus/.gitignore) and made by each test.
source "$TEXKIT_CLI_LIB"
python3 "$TEXKIT_SRC/tests/cli/corrupt/corpus/make_corpus.py" made >/dev/null
src="$TEXKIT_SRC/tests/cli/corrupt/corpus"
same_bytes made/MANIFEST "$src/MANIFEST"
committed=0
while read -r f; do
  size=$(stat -c %s "made/$f")
  if [ "$size" -le 65536 ]; then
    [ -f "$src/$f" ] || fail "$f ($size bytes) is made but not committed in tests/cli/corrupt/corpus/"
    same_bytes "made/$f" "$src/$f"
    committed=$((committed + 1))
  else
    grep -qxF "$f" "$src/.gitignore" || fail "$f ($size bytes) is too big to commit, and not in tests/cli/corrupt/corpus/.gitignore"
  fi
done <made/MANIFEST
# Nothing committed that the script does not make.
for f in "$src"/*; do
  n=$(basename "$f")
  case $n in make_corpus.py|MANIFEST|README.md) continue ;; esac
  grep -qxF "$n" made/MANIFEST || fail "tests/cli/corrupt/corpus/$n is not made by make_corpus.py"
done
echo "$committed committed files reproduced"
