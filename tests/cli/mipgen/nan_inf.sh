# NaN and Inf are refused with their count and first position, or repaired.
source "$TEXKIT_CLI_LIB"
# 0^-1 = Inf through oiiotool: half the 4x4 cells of a checker are 0.
oiiotool --pattern checker:width=4:height=4:color1=1,1,1:color2=0,0,0 16x16 3 -d float -o mask.exr
oiiotool mask.exr --powc -1 -d float -o bad.exr
expect_exit 1 mipgen bad.exr -o out.exr
expect_one_line_error mipgen bad.exr
grep -q "has 384 NaN or infinite value(s), the first at pixel (4, 0) channel 0" err.txt ||
  { cat err.txt; fail "count or position"; }
grep -q -- "--fixnan" err.txt || fail "the error does not say how to repair"
expect_no_file out.exr
expect_no_temporaries
expect_exit 0 mipgen bad.exr -o black.exr --fixnan black -d float
grep -q "repaired 384" err.txt || { cat err.txt; fail "no warning about the repair"; }
oiiotool black.exr --printstats | grep -q "Stats InfCount: 0 0 0" || fail "Inf left"
oiiotool black.exr --printstats | grep -q "Stats NanCount: 0 0 0" || fail "NaN left"
expect_exit 0 mipgen bad.exr -o box3.exr --fixnan box3 -d float -q
[ ! -s err.txt ] || fail "-q did not silence the warning"
# box3 fills from the finite neighbours (all 1): level 0 is 1 wherever a
# finite neighbour exists, and 0 in the middle of the Inf cells.
oiiotool box3.exr --printstats | grep -q "Stats Max: 1.000000 1.000000 1.000000" || fail "box3 repair values"
