# The bad-file corpus (issue 12), OBJ meshes: indices 0, 2^31 - 1, 2^31,
# 2^32 + 1, 2^64 + 1 and negative beyond the start, faces of no or two
# vertices, nan, inf and 1e400 in vertices, a zero normal, a face of 100k
# indices, a 10 MB line, CR-only line ends, NUL bytes; each through the
# scene readers (corpus.bash), the error naming the OBJ. What exporters
# write (issue 21: a zero normal, a face of no vertices beside a triangle)
# is read by the renderers, with one warning naming the OBJ and its line.
source "$TEXKIT_CLI_LIB"
source "$TEXKIT_SRC/tests/cli/corrupt/corpus.bash"
make_corpus
RUNS=0
forgiven="obj_face_empty.obj obj_vn_zero.obj"
for f in $(cd corpus && ls obj_*.obj); do
  case " $forgiven " in *" $f "*) continue ;; esac
  scene_tools "${f%.obj}.json" "$f"
done
for f in $forgiven; do
  for run in "texrender corpus/${f%.obj}.json -o out/r.png" \
             "spheremap --scene corpus/${f%.obj}.json --at 0,0,0 -o out/s.png --size 8"; do
    expect_exit 0 $run
    grep -q "warning: .*$f: line [0-9]*: " err.txt || { cat err.txt; fail "$run: no warning naming $f and a line"; }
  done
done
# The errors say where: the line, and for a limit how to raise it.
expect_exit 1 texrender corpus/obj_index_2p32p1.json -o out/r.png
grep -qF "obj_index_2p32p1.obj' line 10: the vertex index 4294967297 is out of range" err.txt || { cat err.txt; fail "no line"; }
expect_exit 1 texrender corpus/obj_face_100k.json -o out/r.png
grep -qF "line 100001: a face of 100000 vertices, over the limit of 65536 (raise it with --limit face-vertices=N)" err.txt ||
  { cat err.txt; fail "the limit is not named"; }
expect_exit 1 texrender corpus/obj_cr_only.json -o out/r.png
grep -qF "obj_cr_only.obj' line 11:" err.txt || { cat err.txt; fail "CR-only lines are not counted"; }
# Raised, the face of 100,000 corners (a convex ring, rounded to 6
# decimals: many corners slightly reflex) renders in about the time of the
# same ring already split as a fan (tinyobjloader's ear clipping took
# 18-26 s), and gives the same picture.
python3 - corpus/obj_face_100k.obj corpus/fan.obj <<'PY'
import sys
src, dst = sys.argv[1], sys.argv[2]
lines = [l for l in open(src) if l.startswith("v ")]
with open(dst, "w") as f:
    f.writelines(lines)
    f.writelines("f 1 %d %d\n" % (k, k + 1) for k in range(2, len(lines)))
PY
sed 's/obj_face_100k.obj/fan.obj/' corpus/obj_face_100k.json >corpus/fan.json
ms_of() {
  local start=$(date +%s%N)
  expect_exit 0 "$@"
  echo $((($(date +%s%N) - start) / 1000000))
}
fan_ms=$(ms_of texrender corpus/fan.json -o out/fan.png)
ring_ms=$(ms_of texrender corpus/obj_face_100k.json -o out/ring.png --limit face-vertices=100000)
echo "the face of 100k corners: $ring_ms ms; as 99,998 triangles: $fan_ms ms"
[ "$ring_ms" -le $((2 * fan_ms + 2000)) ] || fail "the face of 100k corners took $ring_ms ms, the fan $fan_ms ms"
idiff_ok out/ring.png out/fan.png
rm corpus/fan.obj corpus/fan.json
corpus_unchanged
# make_corpus.py's 16 meshes (obj_*.obj) but the 2 forgiven, each through the
# 3 scene tools: a corpus that lost files (or a loop that found none) ran
# fewer.
[ "$RUNS" -ge $(((16 - 2) * 3)) ] || fail "only $RUNS runs, not at least 42"
echo "$RUNS runs refused their input"
