# --progress in a log (issue 21, item 11): plain lines, one at each tenth of
# a stage and one at its end, as the man page says; the maps of an area
# light are one stage (a 64-point light wrote two lines a map, 128), and so
# are a point light's six views.
source "$TEXKIT_CLI_LIB"
cat >scene.json <<'JSON'
{"lights": [{"name": "key", "type": "spot", "position": [0, 4, 0], "direction": [0, -1, 0], "cone": 40},
            {"name": "bulb", "type": "point", "position": [0, 2, 0]}],
 "objects": [{"name": "floor", "type": "plane", "scale": [4, 1, 4]},
             {"name": "box", "type": "cube", "translate": [0, 0.6, 0], "scale": [0.8, 0.8, 0.8]}]}
JSON
# at_most_tenths: every stage of log.txt has at most 12 lines (its first,
# one a tenth, its end), and there are at most MAX stages.
at_most_tenths() {
  local max=$1
  awk '{sub(/ [0-9]+\/[0-9]+$/, ""); n[$0]++} END {for (s in n) {print n[s], s; if (n[s] > 12) bad = 1}; exit bad}' log.txt >stages.txt ||
    { cat stages.txt; fail "a stage wrote more than a line a tenth"; }
  [ "$(wc -l <stages.txt)" -le "$max" ] || { cat stages.txt; fail "more than $max stages"; }
  cat stages.txt
}
shadowbake scene.json --light key --bake-object floor -o floor.exr --size 64 --map-size 64 \
  --light-radius 0.2 --light-samples 64 --progress 2>log.txt
at_most_tenths 2
[ "$(wc -l <log.txt)" -le 24 ] || { cat log.txt; fail "$(wc -l <log.txt) lines of progress for a 64-sample bake"; }
grep -q "rendering maps" log.txt || { cat log.txt; fail "no 'rendering maps' stage"; }
shadowbake scene.json --light bulb -o bulb.exr --size 32 --progress 2>log.txt
at_most_tenths 1
