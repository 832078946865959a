# The bad-file corpus (issue 12), scenes: broken and hostile JSON, and
# scenes that name /dev/zero, a FIFO or a folder as a texture or OBJ, run
# through texrender, spheremap --scene and shadowbake (corpus.bash).
source "$TEXKIT_CLI_LIB"
source "$TEXKIT_SRC/tests/cli/corrupt/corpus.bash"
make_corpus
RUNS=0
for f in $(cd corpus && ls json_*); do
  scene_tools "$f"
done
# The scene itself a FIFO, /dev/zero or a folder: refused at once, by kind.
mkfifo corpus/scene_fifo.json
mkdir corpus/folder.json
for s in scene_fifo.json /dev/zero folder.json; do
  scene_tools "$s"
done
expect_exit 1 texrender corpus/scene_fifo.json -o out/r.png
grep -qF "corpus/scene_fifo.json: is a FIFO, not a file" err.txt || { cat err.txt; fail "the FIFO is not named as one"; }
expect_exit 1 texrender /dev/zero -o out/r.png
grep -qF "/dev/zero: is a character device, not a file" err.txt || { cat err.txt; fail "/dev/zero is not named a device"; }
# The scene that names its own output as a texture.
printf '{"image": {"width": 8, "height": 8}, "objects": [{"type": "plane", "material": {"texture": "self.png"}}]}\n' \
  >corpus/json_self.json
oiiotool --pattern constant:color=0.5 4x4 3 -d uint8 -o corpus/self.png
cp corpus/self.png self_copy.png
refuses self.png texrender json_self.json -o self.png
same_bytes corpus/self.png self_copy.png
rm -r corpus/self.png corpus/json_self.json corpus/scene_fifo.json corpus/folder.json
corpus_unchanged
# 19 scenes of make_corpus.py (json_*) and the 3 scenes that are no file,
# each through the 3 scene tools, and the scene naming its own output: a
# corpus that lost files (or a loop that found none) ran fewer.
[ "$RUNS" -ge $((19 * 3 + 3 * 3 + 1)) ] || fail "only $RUNS runs, not at least 67"
echo "$RUNS runs refused their input"
