# The bad-file corpus (issue 12), images: damaged and hostile PNG, TIFF,
# JPEG, HDR, TGA, BMP and GIF files, each run through every tool that reads
# images (corpus.bash: exit 1 or 2, one line naming the file, no output, no
# temporary, the input unchanged). The EXR files and the images with NaN or
# Inf pixels are images_exr.sh's.
# The files cut short (*_cut_40, *_cut_98: 40% of the bytes kept, or all but
# 2%) are cut from *_whole, which every tool must read: the refusal is the
# cut's, not the file's.
source "$TEXKIT_CLI_LIB"
source "$TEXKIT_SRC/tests/cli/corrupt/corpus.bash"
make_corpus
RUNS=0
for f in $(cd corpus && ls png_* tif_* jpg_* hdr_* tga_* bmp_* gif_* | grep -v _whole); do
  image_tools "$f"
done
for f in $(cd corpus && ls *_whole.*); do
  (cd corpus && mipgen "$f" -o ../out/whole.tx && bumpnormal "$f" -o ../out/whole.png) ||
    fail "$f, the file the cut ones were cut from, was not read"
  rm -f out/whole.tx out/whole.png
done
corpus_unchanged
[ "$RUNS" -ge 95 ] || fail "only $RUNS runs"
echo "$RUNS runs refused their input"
