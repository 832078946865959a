# HDR ringing (issues 11 and 21): no level of a float source leaves the
# source's range, channel by channel, whatever the filter; mipgen records
# the range in texkit:clamp. A source with a little noise below zero (5
# texels at -0.0003 beside the sun, as in a captured HDRI) is clamped at
# its own minimum, not let ring to -28. 8/16-bit sources are clamped at
# zero. Filters without negative lobes need no clamp.
source "$TEXKIT_CLI_LIB"
# A dim sky with a 2000-times-brighter sun: mitchell's lobes ring to about
# -0.02 of the sun next to it.
oiiotool --pattern constant:color=0.1,0.1,0.1 256x128 3 --fill:color=2000,1900,1500 4x4+150+60 -d float -o hdr.exr
level_stats() {  # level_stats FILE Min|Max: that stat of every MIP level of FILE, "R G B" a line
  local n k
  n=$(iinfo -v "$1" | awk '/MIP-map levels:/ {print NF - 2}')
  [ -n "$n" ] && [ "$n" -gt 1 ] || fail "$1: no MIP levels"
  for k in $(seq 0 $((n - 1))); do
    oiiotool "$1" --selectmip "$k" --printstats | awk -v s="$2" '$1 == "Stats" && $2 == s ":" {print $3, $4, $5}'
  done
}
level_minima() {  # the smallest channel minimum of every MIP level of $1, one a line
  level_stats "$1" Min | awk '{m = $1; if ($2 < m) m = $2; if ($3 < m) m = $3; print m}'
}
for filter in mitchell lanczos3 catmull-rom; do
  expect_exit 0 mipgen hdr.exr -o "hdr_$filter.exr" -d half --filter "$filter"
  [ "$(level_minima "hdr_$filter.exr" | wc -l)" -eq 9 ] || fail "$filter: not 9 levels"
  level_minima "hdr_$filter.exr" | awk -v f="$filter" '$1 < 0 {print "FAIL: " f ": a level has " $1 >"/dev/stderr"; bad = 1} END {exit bad}' ||
    fail "$filter rang below zero"
  iinfo -v "hdr_$filter.exr" | grep -q 'texkit:clamp: "range min=0.1,0.1,0.1 max=2000,1900,1500"' ||
    fail "$filter: no texkit:clamp of the source's range"
done
# The same in a .tx (half TIFF).
expect_exit 0 mipgen hdr.exr -o hdr_tx.tx -d half
level_minima hdr_tx.tx | awk '$1 < 0 {bad = 1} END {exit bad}' || fail ".tx: a level below zero"
# A source with noise below zero beside the sun: no level goes below the
# source's minimum nor above its maximum, channel by channel (without the
# clamp mitchell rings below -1 here).
oiiotool hdr.exr --fill:color=-0.0003,-0.0003,-0.0003 5x1+140+62 --fill:color=0.1,-0.0002,0.1 1x1+0+0 -d float -o hdr_neg.exr
expect_exit 0 mipgen hdr_neg.exr -o hdr_neg.exr.tx.exr -d float
iinfo -v hdr_neg.exr.tx.exr | grep -q 'texkit:clamp: "range min=-3e-04,-3e-04,-3e-04 max=2000,1900,1500"' ||
  { iinfo -v hdr_neg.exr.tx.exr | grep clamp; fail "no texkit:clamp of the source's range"; }
level_stats hdr_neg.exr.tx.exr Min |
  awk '$1 < -0.0003 || $2 < -0.0003 || $3 < -0.0003 {print "FAIL: a level has " $0 >"/dev/stderr"; bad = 1} END {exit bad}' ||
  fail "a level went below the source's minimum"
level_stats hdr_neg.exr.tx.exr Max |
  awk '$1 > 2000 || $2 > 1900 || $3 > 1500 {print "FAIL: a level has " $0 >"/dev/stderr"; bad = 1} END {exit bad}' ||
  fail "a level went above the source's maximum"
# A wide bright block: lanczos3 overshoots above it (to 2190 of 2000 at
# level 2 without the clamp); no level goes above the source's maximum.
oiiotool --pattern constant:color=0.1,0.1,0.1 256x128 3 --fill:color=2000,1900,1500 32x32+150+60 -d float -o block.exr
expect_exit 0 mipgen block.exr -o block.tx.exr -d float --filter lanczos3
level_stats block.tx.exr Max |
  awk '$1 > 2000 || $2 > 1900 || $3 > 1500 {print "FAIL: a level has " $0 >"/dev/stderr"; bad = 1} END {exit bad}' ||
  fail "lanczos3 overshot the source's maximum"
# Box has no negative lobes: no clamp, no attribute.
expect_exit 0 mipgen hdr.exr -o hdr_box.exr -d half --filter box
iinfo -v hdr_box.exr | grep -q 'texkit:clamp' && fail "box recorded a clamp"
# An 8-bit source through the cascade: clamped too (recorded), and its
# levels equal the in-memory path's (--levels-out takes that one).
oiiotool --pattern constant:color=0,0,0 256x256 3 --fill:color=1,1,1 8x8+100+100 -d uint8 -o spot.png
expect_exit 0 mipgen spot.png -o spot.tx -v
grep -q "band by band" err.txt || fail "the 8-bit source did not take the cascade"
expect_exit 0 mipgen spot.png -o spot_mem.tx --levels-out 'spot_%d.tif'
for f in spot.tx spot_mem.tx; do
  iinfo -v "$f" | grep -Eq 'texkit:clamp(: "|=)zero' || fail "$f: no texkit:clamp"
done
idiff_ok spot_mem.tx spot.tx -a -fail 0
exit 0
