# The bad-file corpus (issue 12), images: damaged and hostile EXR, PNG,
# TIFF, JPEG and HDR files and images with NaN or Inf pixels, each run
# through every tool that reads images (corpus.bash: exit 1 or 2, one line
# naming the file, no output, no temporary, the input unchanged).
source "$TEXKIT_CLI_LIB"
source "$TEXKIT_SRC/tests/cli/corrupt/corpus.bash"
make_corpus
RUNS=0
for f in $(cd corpus && ls exr_* nan_* png_* tif_* jpg_* hdr_*); do
  image_tools "$f"
done
corpus_unchanged
[ "$RUNS" -ge 150 ] || fail "only $RUNS runs"
echo "$RUNS runs refused their input"
