# Exercise 12.6 through the whole renderer: the chapter's two triangles in
# device coordinates, (0,0,0.4) (6,0,0.4) (3,8,0.8) and (2,2,0.6) (8,1,0.2)
# (5,7,0.2), with texture coordinates (0,0,1) (1,0,1) (1,1,1), drawn by an
# orthographic camera that maps device (x, y) onto a 16x16 image (y up) and
# device z onto depth (smaller is nearer).
# By hand (pixel centres at half-integers, no centre on an edge of the first
# triangle): the first covers 24 pixels, rows y = 0..7 holding 6, 4, 4, 4, 2,
# 2, 2, 0; on it s = x/6 + y/16 and t = y/8. The second has twice its area
# 33 and, at the centre (3.5, 3.5), l0 = 19.5/33: z = 0.2 + 0.4 l0 = 0.436,
# nearer than the first's 0.575 there, so it shows.
source "$TEXKIT_CLI_LIB"
tri() {  # tri FILE with-first with-second
  {
    echo '{"camera": {"position": [8, 8, 5], "look_at": [8, 8, 0], "projection": "orthographic",'
    echo '            "height": 16, "near": 1, "far": 10},'
    echo ' "image": {"width": 16, "height": 16}, "objects": ['
    [ "$2" = 1 ] && echo '  {"type": "triangles", "positions": [[0,0,-0.4],[6,0,-0.4],[3,8,-0.8]],'
    [ "$2" = 1 ] && echo '   "stq": [[0,0,1],[1,0,1],[1,1,1]]}'"$([ "$3" = 1 ] && echo ,)"
    [ "$3" = 1 ] && echo '  {"type": "triangles", "positions": [[2,2,-0.6],[8,1,-0.2],[5,7,-0.2]],'
    [ "$3" = 1 ] && echo '   "stq": [[0,0,1],[1,0,1],[1,1,1]]}'
    echo ']}'
  } >"$1"
}
tri first.json 1 0
tri both.json 1 1
texrender first.json -o first_depth.exr --aov depth -d float
texrender first.json -o first_uv.exr --aov uv -d float
texrender both.json -o both_depth.exr --aov depth -d float
infs=$(oiiotool first_depth.exr --printstats | awk '/InfCount/ {print $3}')
[ "$infs" = 232 ] || fail "the first triangle covers $((256 - infs)) pixels, not 24"
# Row by row (device row y is image row 15 - y).
expected=(6 4 4 4 2 2 2 0)
for y in 0 1 2 3 4 5 6 7; do
  n=$(oiiotool first_depth.exr --cut 16x1+0+$((15 - y)) --printstats | awk '/InfCount/ {print 16 - $3}')
  [ "$n" = "${expected[$y]}" ] || fail "row $y holds $n pixels, not ${expected[$y]}"
done
# s and t at some covered centres: (0.5, 0.5), (2.5, 4.5), (3.5, 6.5).
for p in "0 0" "2 4" "3 6"; do
  set -- $p
  got=$(value first_uv.exr $1 $((15 - $2)) 2)
  want=$(awk -v x="$1.5" -v y="$2.5" 'BEGIN {printf "%.6f %.6f", x / 6 + y / 16, y / 8}')
  [ "$got" = "$want" ] || fail "(s, t) at ($1.5, $2.5) is $got, by hand $want"
done
# The z-buffer: at (3.5, 3.5) the second triangle, depth 5 + 0.436.
got=$(value both_depth.exr 3 12)
awk -v g="$got" 'BEGIN {exit !(g > 5.43636 && g < 5.43637)}' || fail "depth at (3.5, 3.5) is $got, not 5.436364"
# At (1.5, 0.5) only the first: depth 5 + 0.4 + 0.05 * 0.5.
got=$(value both_depth.exr 1 15)
awk -v g="$got" 'BEGIN {exit !(g > 5.42499 && g < 5.42501)}' || fail "depth at (1.5, 0.5) is $got, not 5.425"
