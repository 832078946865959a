# A big OBJ shows the progress of its reading (issue 11): with --progress
# (or on a terminal) the megabytes read and the triangles made, in steps;
# without, nothing; and progress never changes the image.
source "$TEXKIT_CLI_LIB"
python3 "$TEXKIT_SRC/bench/make_sphere_obj.py" sphere.obj 200 100  # 40,000 triangles, 4 MB
cat >scene.json <<'JSON'
{"camera": {"position": [0, 0, 3], "look_at": [0, 0, 0]},
 "image": {"width": 16, "height": 16},
 "objects": [{"type": "obj", "file": "sphere.obj"}]}
JSON
expect_exit 0 texrender scene.json -o quiet.png
[ ! -s err.txt ] || { cat err.txt; fail "progress without --progress on a log"; }
expect_exit 0 texrender scene.json -o shown.png --progress
grep -q "^texrender: reading sphere.obj (MiB) [0-9]*/4$" err.txt || { cat err.txt; fail "no progress of the reading"; }
grep -q "^texrender: reading sphere.obj (MiB) 4/4$" err.txt || { cat err.txt; fail "the reading does not end at 4/4"; }
grep -q "^texrender: making triangles of sphere.obj 40000/40000$" err.txt ||
  { cat err.txt; fail "no progress of the triangles"; }
reads=$(grep -c "reading sphere.obj" err.txt)
[ "$reads" -le 11 ] || fail "$reads reading lines: a log gets tenths, not every chunk"
same_bytes quiet.png shown.png
