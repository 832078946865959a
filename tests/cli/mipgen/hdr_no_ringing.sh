# HDR ringing (issue 11): a source with no value below zero gets no level
# with one, whatever the filter; mipgen says so in texkit:clamp. A source
# with negative values keeps them (they are data), and filters without
# negative lobes need no clamp.
source "$TEXKIT_CLI_LIB"
# A dim sky with a 2000-times-brighter sun: mitchell's lobes ring to about
# -0.02 of the sun next to it.
oiiotool --pattern constant:color=0.1,0.1,0.1 256x128 3 --fill:color=2000,1900,1500 4x4+150+60 -d float -o hdr.exr
level_minima() {  # the smallest channel minimum of every MIP level of $1, one a line
  local n k
  n=$(iinfo -v "$1" | awk '/MIP-map levels:/ {print NF - 2}')
  [ -n "$n" ] && [ "$n" -gt 1 ] || fail "$1: no MIP levels"
  for k in $(seq 0 $((n - 1))); do
    oiiotool "$1" --selectmip "$k" --printstats |
      awk '/Stats Min:/ {m = $3; if ($4 < m) m = $4; if ($5 < m) m = $5; print m}'
  done
}
for filter in mitchell lanczos3 catmull-rom; do
  expect_exit 0 mipgen hdr.exr -o "hdr_$filter.exr" -d half --filter "$filter"
  [ "$(level_minima "hdr_$filter.exr" | wc -l)" -eq 9 ] || fail "$filter: not 9 levels"
  level_minima "hdr_$filter.exr" | awk -v f="$filter" '$1 < 0 {print "FAIL: " f ": a level has " $1 >"/dev/stderr"; bad = 1} END {exit bad}' ||
    fail "$filter rang below zero"
  iinfo -v "hdr_$filter.exr" | grep -q 'texkit:clamp: "zero"' || fail "$filter: no texkit:clamp in the provenance"
done
# The same in a .tx (half TIFF).
expect_exit 0 mipgen hdr.exr -o hdr_tx.tx -d half
level_minima hdr_tx.tx | awk '$1 < 0 {bad = 1} END {exit bad}' || fail ".tx: a level below zero"
# Without the clamp the same filter does ring: a source with one value below
# zero is data, kept as it is, and its levels go far below it.
oiiotool hdr.exr --fill:color=-0.001,-0.001,-0.001 1x1+0+0 -d float -o hdr_neg.exr
expect_exit 0 mipgen hdr_neg.exr -o hdr_neg.exr.tx.exr -d float
iinfo -v hdr_neg.exr.tx.exr | grep -q 'texkit:clamp' && fail "a source with negative values was clamped"
level_minima hdr_neg.exr.tx.exr | awk 'NR > 1 && $1 < -1 {found = 1} END {exit !found}' ||
  fail "no ringing below -1 without the clamp: the test does not test the clamp"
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
