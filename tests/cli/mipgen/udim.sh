# mipgen on a UDIM set (issue 25): each tile's levels filtered with its
# neighbours' texels across its edges, so that they are the regions of one
# big texture's pyramid; missing neighbours follow the wrap mode; one
# texture a tile, all or none; -u and the depfile cover the set.
source "$TEXKIT_CLI_LIB"
# level FILE K CUT OUT: level K of FILE, cut to CUT (WxH+X+Y), as OUT.
level() { oiiotool "$1" --selectmip "$2" --cut "$3" --origin +0+0 -o "$4"; }

# A 256x128 picture cut into tiles 1001 | 1002 of 128^2.
oiiotool --pattern noise:type=uniform:min=0:max=1:seed=3 256x128 3 --blur 5x5 -d half -o big.exr
oiiotool big.exr --cut 128x128+0+0 --origin +0+0 -o t.1001.exr
oiiotool big.exr --cut 128x128+128+0 --origin +0+0 -o t.1002.exr

# Box: every texel of every level is its region of the big pyramid.
mipgen 't.<UDIM>.exr' -o 'box.<UDIM>.exr' --filter box --wrap periodic
mipgen big.exr -o bigbox.exr --filter box --wrap periodic
for k in 0 1 2 4 7; do
  w=$((128 >> k))
  level box.1001.exr $k "${w}x${w}+0+0" a.exr
  level bigbox.exr $k "${w}x${w}+0+0" b.exr
  idiff_ok a.exr b.exr -fail 1e-6
  level box.1002.exr $k "${w}x${w}+0+0" a.exr
  level bigbox.exr $k "${w}x${w}+${w}+0" b.exr
  idiff_ok a.exr b.exr -fail 1e-6
done

# Mitchell: the same wherever the taps stay inside the set, that is but for
# the set's outer left and right edges, where the big texture wraps to its
# other side and a tile to its own. The seam between the tiles is inside.
mipgen 't.<UDIM>.exr' -o 'm.<UDIM>.exr' --filter mitchell --wrap periodic
mipgen big.exr -o bigm.exr --filter mitchell --wrap periodic
for k in 1 2 3; do
  w=$((128 >> k)) m=8
  level m.1001.exr $k "$((w - m))x${w}+${m}+0" a.exr
  level bigm.exr $k "$((w - m))x${w}+${m}+0" b.exr
  idiff_ok a.exr b.exr -fail 1e-6
  level m.1002.exr $k "$((w - m))x${w}+0+0" a.exr
  level bigm.exr $k "$((w - m))x${w}+${w}+0" b.exr
  idiff_ok a.exr b.exr -fail 1e-6
done
# A tile pyramided alone differs there, at the seam (so the check can fail).
mipgen t.1001.exr -o alone.exr --filter mitchell --wrap periodic
level alone.exr 3 "4x16+12+0" a.exr
level bigm.exr 3 "4x16+12+0" b.exr
expect_exit 2 idiff -fail 1e-3 a.exr b.exr  # idiff: 2 is a failure

# A sparse set, 1001, 1002 and 1012 (u 1, v 1: above 1002), clamp.
cp t.1001.exr s.1001.exr
cp t.1002.exr s.1002.exr
oiiotool --pattern noise:type=uniform:min=0:max=1:seed=5 128x128 3 --blur 5x5 -d half -o s.1012.exr
mipgen 's.<UDIM>.exr' -o 's.<UDIM>.tx' --filter mitchell --wrap clamp
for t in 1001 1002 1012; do [ -f "s.$t.tx" ] || fail "s.$t.tx was not made"; done
expect_no_file s.1011.tx
# 1001's missing neighbours (left, above, below) clamp, as the clamped big
# 1001 | 1002 does: its left half is that picture's.
mipgen big.exr -o bigc.tx --filter mitchell --wrap clamp
for k in 1 3 5; do
  w=$((128 >> k))
  level s.1001.tx $k "$((w / 2))x${w}+0+0" a.exr
  level bigc.tx $k "$((w / 2))x${w}+0+0" b.exr
  idiff_ok a.exr b.exr -fail 1e-6
done
# 1012 sits above 1002 in texture space (t up): its right half is the top
# of the clamped 1012-over-1002 picture's.
oiiotool s.1012.exr t.1002.exr --mosaic 1x2 -o col.exr
mipgen col.exr -o colc.tx --filter mitchell --wrap clamp
for k in 1 3 5; do
  w=$((128 >> k))
  level s.1012.tx $k "$((w / 2))x${w}+$((w / 2))+0" a.exr
  level colc.tx $k "$((w / 2))x${w}+$((w / 2))+0" b.exr
  idiff_ok a.exr b.exr -fail 1e-6
done

# The same bytes on one thread and on two; Mudbox's names as well.
mipgen 's.<UDIM>.exr' -o 'one.<UDIM>.tx' --threads 1
mipgen 's.<UDIM>.exr' -o 'two.<UVTILE>.tx' --threads 2
same_bytes one.1012.tx two.u2_v2.tx
mipgen 's.<UDIM>.exr' -o 'two.<UDIM>.tx' --threads 2
for t in 1001 1002 1012; do same_bytes "one.$t.tx" "two.$t.tx"; done
for t in u1_v1 u2_v1; do cp "s.$( [ $t = u1_v1 ] && echo 1001 || echo 1002).exr" "mud_$t.exr"; done
mipgen 'mud_<UVTILE>.exr' -o 'mud_u<U>_v<V>.tx'
[ -f mud_u1_v1.tx ] && [ -f mud_u2_v1.tx ] || fail "Mudbox-named tiles were not made"

# The depfile names every tile; -u covers the set: a change to one tile
# dates every texture (1001's seam reads 1002).
mipgen 's.<UDIM>.exr' -o 'u.<UDIM>.tx' --depfile u.d
for t in 1001 1002 1012; do grep -q "s.$t.exr" u.d || { cat u.d; fail "the depfile misses s.$t.exr"; }; done
mipgen 's.<UDIM>.exr' -o 'u.<UDIM>.tx' -u -v 2>err.txt
grep -q "up to date" err.txt || { cat err.txt; fail "-u did not find the set up to date"; }
cp u.1001.tx before.tx
oiiotool s.1002.exr --addc 0.25 -d half -o s.1002.exr
mipgen 's.<UDIM>.exr' -o 'u.<UDIM>.tx' -u -v 2>err.txt
grep -q "up to date" err.txt && { cat err.txt; fail "-u kept the set after a tile changed"; }
cmp -s before.tx u.1001.tx && fail "1001's texture was not remade when its neighbour changed"

# A tile of another size: one line naming it, and no texture of the set.
oiiotool --pattern constant:color=0.5,0.5,0.5 64x64 3 -d half -o bad.1001.exr
cp t.1002.exr bad.1002.exr
expect_exit 1 mipgen 'bad.<UDIM>.exr' -o 'bad.<UDIM>.tx'
expect_one_line_error mipgen bad.1002.exr
expect_no_file bad.1001.tx bad.1002.tx
expect_no_temporaries
# No tile; -o without a token; a token in -o only.
expect_exit 1 mipgen 'none.<UDIM>.exr' -o 'none.<UDIM>.tx'
expect_one_line_error mipgen 'none.<UDIM>.exr'
expect_exit 2 mipgen 's.<UDIM>.exr' -o one.tx
expect_one_line_error mipgen '<UDIM>'
expect_exit 2 mipgen t.1001.exr -o 'x.<UDIM>.tx'
expect_one_line_error mipgen 'one image'
# A format no name tells: said of -o's pattern (not of its first tile),
# before a tile is read; nothing written.
expect_exit 2 mipgen 's.<UDIM>.exr' -o 'x.<UDIM>.xyz'
expect_one_line_error mipgen "-o: 'x.<UDIM>.xyz': cannot tell the texture format"
grep -q "1001" err.txt && fail "the format error names a tile: $(cat err.txt)"
expect_no_file x.1001.xyz
# A token in a folder, or u without v: refused before reading, and by
# --check-args (what texkit-batch asks).
expect_exit 2 mipgen 'd.<UDIM>/a.png' -o 'd.<UDIM>/a.tx'
expect_one_line_error mipgen 'not in a folder'
expect_exit 2 mipgen --check-args 'd.<UDIM>/a.png' -o 'd.<UDIM>/a.tx'
expect_exit 2 mipgen 's.<UDIM>.exr' -o 'w.<U>.tx'
expect_one_line_error mipgen 'add <V>'
expect_exit 2 mipgen --check-args 's.<UDIM>.exr' -o 'w.<U>.tx'
expect_no_file w.1.tx w.2.tx
# A texture of the set whose tile is gone is left, and said; a tile of
# another bit depth is said.
mipgen 's.<UDIM>.exr' -o 'gone.<UDIM>.tx'
mkdir -p g && cp s.1001.exr s.1002.exr g/ && cp gone.1012.tx g/
oiiotool s.1002.exr -d float -o g/s.1002.exr
(cd g && mipgen 's.<UDIM>.exr' -o 'gone.<UDIM>.tx' 2>../err.txt)
grep -q "gone.1012.tx: a texture of this set whose tile s.1012.exr is gone" err.txt || { cat err.txt; fail "the orphan was not said"; }
grep -q "s.1002.exr: is float, the set's first tile half" err.txt || { cat err.txt; fail "the other bit depth was not said"; }
[ -f g/gone.1012.tx ] || fail "the orphan was removed"
