# The bad-file corpus (issue 12), OpenEXR: damaged and hostile EXR files and
# EXR images with NaN or Inf pixels, each run through every tool that reads
# images (corpus.bash: exit 1 or 2, one line naming the file, no output, no
# temporary, the input unchanged). The other formats are images.sh's: the
# two halves of the image corpus are two cases, each well inside ctest's
# timeout on a loaded machine (a refused EXR is read again by OpenImageIO's
# plugin, which each run then loads).
source "$TEXKIT_CLI_LIB"
source "$TEXKIT_SRC/tests/cli/corrupt/corpus.bash"
make_corpus
RUNS=0
for f in $(cd corpus && ls exr_* nan_* | grep -v _whole); do
  image_tools "$f"
done
corpus_unchanged
[ "$RUNS" -ge 55 ] || fail "only $RUNS runs"
echo "$RUNS runs refused their input"
