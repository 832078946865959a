# texrender reads UDIM sets (issue 25): the tile under floor(s), floor(t),
# and a footprint across a tile edge read from the neighbour at its level,
# so that a receding plane textured with mipgen's set renders as with the
# one big texture the tiles were cut from, down to the lowest levels near
# the horizon; with each tile pyramided alone the seam shows there.
source "$TEXKIT_CLI_LIB"
oiiotool --pattern checker:width=8:height=8:color1=0.9,0.85,0.8:color2=0.1,0.15,0.35 256x128 3 \
  --pattern noise:type=gaussian:mean=0:stddev=0.05:seed=3 256x128 3 --add -d uint8 -o big.png
oiiotool big.png --cut 128x128+0+0 --origin +0+0 -o t.1001.png
oiiotool big.png --cut 128x128+128+0 --origin +0+0 -o t.1002.png
mipgen big.png -o big.tx --wrap clamp
mipgen 't.<UDIM>.png' -o 't.<UDIM>.tx' --wrap clamp
mipgen t.1001.png -o alone.1001.tx --wrap clamp
mipgen t.1002.png -o alone.1002.tx --wrap clamp
plane() {  # plane TEXTURE REPEAT-S FILE: the big texture spans s 0..1, the set 0..2
  cat >"$3" <<JSON
{"camera": {"position": [0, 0.5, 0], "look_at": [0, 0.2, -10], "fov": 50},
 "image": {"width": 320, "height": 180, "background": [0.55, 0.7, 0.9], "samples": 1},
 "objects": [{"type": "plane", "scale": [8, 1, 400], "repeat": [$2, 1],
              "material": {"texture": "$1", "mode": "replace"}}]}
JSON
}
plane big.tx 1 big.json
plane 't.<UDIM>.tx' 2 set.json
plane 'alone.<UDIM>.tx' 2 alone.json
for j in big set alone; do texrender "$j.json" -o "$j.png"; done
# The seam runs down the middle to the horizon, where levels 5 and 6 of 7
# are read (the miplevel view says so).
texrender big.json -o lod.exr --aov miplevel
for f in big set alone; do oiiotool "$f.png" --cut 24x30+148+75 -o "seam_$f.png"; done
oiiotool lod.exr --cut 24x30+148+75 --printstats >stats.txt
awk '/Stats Max/ {exit !($3 >= 5)}' stats.txt || { cat stats.txt; fail "the seam's crop does not reach level 5"; }
psnr_at_least big.png set.png 50
psnr_at_least seam_big.png seam_set.png 50
# Per-tile levels fall short at the seam (measured 39.1 dB).
psnr=$( (oiiotool seam_big.png --ch R,G,B seam_alone.png --ch R,G,B --diff 2>&1 || true) | awk '/Peak SNR/ {print $4}')
awk -v p="$psnr" 'BEGIN {exit !(p != "" && p < 50)}' || fail "per-tile levels reach $psnr dB at the seam: the check cannot tell them apart"
echo "per-tile levels at the seam: $psnr dB"

# The depfile names every tile; a missing tile's texels are black.
texrender set.json -o set2.png --depfile set.d
for t in 1001 1002; do grep -q "t.$t.tx" set.d || { cat set.d; fail "the depfile misses t.$t.tx"; }; done
cp t.1001.tx sparse.1001.tx
plane 'sparse.<UDIM>.tx' 2 sparse.json
texrender sparse.json -o sparse.png
black() { awk -v v="$(value sparse.png "$1" "$2" 3)" 'BEGIN {split(v, c, " "); exit !(c[1] + c[2] + c[3] == 0)}'; }
black 250 170 || fail "s in 1..2 of a set without 1002 is not black: $(value sparse.png 250 170 3)"
! black 70 170 || fail "s in 0..1 of the set is black"
# A tile unlike the others: one line naming it.
oiiotool --pattern constant:color=0.5,0.5,0.5 64x64 3 -d uint8 -o odd.png
mipgen odd.png -o odd.1002.tx
cp t.1001.tx odd.1001.tx
plane 'odd.<UDIM>.tx' 2 odd.json
expect_exit 1 texrender odd.json -o odd_out.png
expect_one_line_error texrender odd.1002.tx
expect_no_file odd_out.png
# No tile at all: the scene's line names the pattern.
plane 'none.<UDIM>.tx' 2 none.json
expect_exit 1 texrender none.json -o none.png
expect_one_line_error texrender 'none.<UDIM>.tx'
expect_no_file none.png
# A token in a folder: the pattern named once, and no word of mipgen's
# (it said "INPUT: 'd.<UDIM>/a.tx': d.<UDIM>/a.tx: ...").
plane 'd.<UDIM>/a.tx' 2 folder.json
expect_exit 1 texrender folder.json -o folder.png
expect_one_line_error texrender "texture: d.<UDIM>/a.tx: the tile token belongs in the file name"
! grep -q "INPUT" err.txt || fail "texrender's error speaks of mipgen's INPUT: $(cat err.txt)"
expect_no_file folder.png

# A 2 x 2 set (t up: 1011 and 1012 are the picture's top half), where the
# seams cross and a corner past the set's edge continues the tile above or
# below: the same render as the big texture, corners and all.
oiiotool --pattern checker:width=8:height=8:color1=0.9,0.5,0.2:color2=0.1,0.4,0.35 256x256 3 \
  --pattern noise:type=gaussian:mean=0:stddev=0.05:seed=5 256x256 3 --add -d uint8 -o sq.png
oiiotool sq.png --cut 128x128+0+128 --origin +0+0 -o q.1001.png
oiiotool sq.png --cut 128x128+128+128 --origin +0+0 -o q.1002.png
oiiotool sq.png --cut 128x128+0+0 --origin +0+0 -o q.1011.png
oiiotool sq.png --cut 128x128+128+0 --origin +0+0 -o q.1012.png
mipgen sq.png -o sq.tx --wrap clamp
mipgen 'q.<UDIM>.png' -o 'q.<UDIM>.tx' --wrap clamp
square() {  # square TEXTURE REPEAT FILE
  cat >"$3" <<JSON
{"camera": {"position": [0, 1.0, 1.6], "look_at": [0, 0, -0.2], "fov": 50},
 "image": {"width": 320, "height": 240, "background": [0.3, 0.3, 0.3], "samples": 1},
 "objects": [{"type": "plane", "scale": [2, 1, 2], "repeat": [$2, $2],
              "material": {"texture": "$1", "mode": "replace"}}]}
JSON
}
square sq.tx 1 sq.json
square 'q.<UDIM>.tx' 2 q.json
texrender sq.json -o sq_render.png
texrender q.json -o q_render.png
psnr_at_least sq_render.png q_render.png 50
# (Every pixel within two codes: before a missing corner tile was looked up
# an axis at a time, the set's right edge on the t = 1 seam was 17 codes off.)
idiff_ok sq_render.png q_render.png -fail 0.008
