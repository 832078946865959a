# spheremap --prefilter ggx|lambert, --sh and --dfg-table (issue 23): the
# chain's levels and texkit:roughness, level 0 the mirror map, a constant
# environment prefiltered to itself at every level, a white one's
# irradiance 1, the SH file and attribute, the DFG table's known limits,
# the same bytes on 1 and 2 threads, -u, and the usage errors.
# (The chain against a brute-force truth: tests/unit/test_prefilter.cpp.)
source "$TEXKIT_CLI_LIB"
make_sky sky.exr 256
spheremap sky.exr --input-layout latlong -o chain.exr --layout cube --size 32 --prefilter ggx --depfile chain.d
iinfo -v chain.exr >info.txt
grep -q "MIP-map levels: 32x192 16x96 8x48 4x24 2x12 1x6 1x3 1x1" info.txt || { cat info.txt; fail "not a chain from 32x192 down to 1x1"; }
# (Roughness 1 at the 8 x 8 level; the smaller ones repeat it.)
grep -q 'texkit:roughness: 0, 0.5, 1, 1, 1, 1$' info.txt || { grep roughness info.txt; fail "texkit:roughness is not 0, 0.5, 1 to 8x8"; }
grep -q 'texkit:prefilter: "ggx"' info.txt || fail "no texkit:prefilter"
grep -q 'envmap: "cube"\|textureformat: "CubeFace Environment"' info.txt || fail "not recorded as a cube map"
# Level 0 is the mirror map spheremap makes without --prefilter.
spheremap sky.exr --input-layout latlong -o mirror.exr --layout cube --size 32
oiiotool chain.exr --selectmip 0 -o level0.exr
idiff_ok mirror.exr level0.exr -fail 1e-6
# Rougher levels are blurrier: the sun's peak falls level by level.
peak() { oiiotool chain.exr --selectmip "$1" --printstats 2>&1 | awk '/Stats Max:/ {print $3; exit}'; }
p1=$(peak 1); p2=$(peak 2)
awk -v a="$p1" -v b="$p2" 'BEGIN {exit !(a > b)}' || fail "level 2's peak $p2 is not below level 1's $p1"
# The depfile names the map.
grep -q "^chain.exr:" chain.d || { cat chain.d; fail "depfile"; }

# A constant environment is itself at every level; a white one's irradiance is 1.
oiiotool --pattern constant:color=0.25,0.5,2 128x64 3 -d float -o flat.exr
spheremap flat.exr --input-layout latlong -o flat_chain.exr --layout latlong --size 16 --prefilter ggx -d float
for k in 0 1 2 3 4; do
  oiiotool flat_chain.exr --selectmip $k --printstats >stats.txt 2>&1
  grep -q "Stats Min: 0.250000 0.500000 2.000000" stats.txt && grep -q "Stats Max: 0.250000 0.500000 2.000000" stats.txt ||
    { cat stats.txt; fail "level $k of a constant environment's chain is not the constant"; }
done
oiiotool --pattern constant:color=1,1,1 128x64 3 -d float -o white.exr
spheremap white.exr --input-layout latlong -o irr.exr --layout cube --size 8 --prefilter lambert -d float --sh sh.json
oiiotool irr.exr --printstats >stats.txt 2>&1
grep -q "Stats Min: 1.000000 1.000000 1.000000" stats.txt && grep -q "Stats Max: 1.000000 1.000000 1.000000" stats.txt ||
  { cat stats.txt; fail "a white environment's irradiance is not 1"; }
iinfo -v irr.exr | grep -q 'texkit:prefilter: "lambert"' || fail "no texkit:prefilter lambert"
# Its harmonics: L00 = sqrt(4 pi) = 3.5449, the rest 0; in the file and the map.
python3 - sh.json <<'PY' || fail "sh.json"
import json, math, sys
j = json.load(open(sys.argv[1]))
c = j["coefficients"]
assert j["channels"] == 3 and len(c) == 9, j
assert all(abs(v - math.sqrt(4 * math.pi)) < 1e-3 for v in c[0]), c[0]
assert all(abs(v) < 1e-3 for row in c[1:] for v in row), c
PY
iinfo -v irr.exr | grep -q "texkit:sh: 3.54" || { iinfo -v irr.exr | grep sh; fail "no texkit:sh in the map"; }

# Threads change nothing.
spheremap sky.exr --input-layout latlong -o t1.exr --layout cube --size 16 --prefilter ggx --threads 1
spheremap sky.exr --input-layout latlong -o t2.exr --layout cube --size 16 --prefilter ggx --threads 2
same_bytes t1.exr t2.exr
# -u: the second run is up to date; six face files each a chain.
spheremap sky.exr --input-layout latlong -o 'f_%.tx' --layout cube --size 16 --prefilter ggx --sh f.json -u -v 2>log1.txt
spheremap sky.exr --input-layout latlong -o 'f_%.tx' --layout cube --size 16 --prefilter ggx --sh f.json -u -v 2>log2.txt
grep -q "up to date" log2.txt || { cat log2.txt; fail "-u ran again"; }
for f in +X -X +Y -Y +Z -Z; do
  iinfo -v "f_$f.tx" | grep -q "MIP-map levels: 16x16 8x8 4x4 2x2 1x1" || fail "f_$f.tx is not a chain"
done

# The DFG table: two channels, A + B -> 1 for a smooth surface seen head on.
spheremap --dfg-table 16 -o dfg.exr
iinfo -v dfg.exr | grep -q "16 x   16, 2 channel, float" || { iinfo -v dfg.exr; fail "not a 16x16 float table of 2 channels"; }
oiiotool dfg.exr --cut 1x1+15+0 --printstats 2>&1 | awk '/Stats Avg:/ {s = $3 + $4; f = 1} END {exit !(f && s > 0.97 && s < 1.01)}' ||
  fail "A + B at n.v = 1, roughness ~0 is not ~1"

UNWANTED_OUTPUTS="bad.exr bad.png bad.json"
expect_usage_error spheremap sky.exr --input-layout latlong -o bad.exr --prefilter ggx --size 100
expect_usage_error spheremap sky.exr --input-layout latlong -o bad.png --prefilter ggx --size 16
expect_usage_error spheremap sky.exr --input-layout latlong -o bad.exr --prefilter ggx --size 16 --mip
expect_usage_error spheremap sky.exr --input-layout latlong -o bad.exr --prefilter phong
expect_usage_error spheremap sky.exr --input-layout latlong -o bad.exr --sh bad.txt
expect_usage_error spheremap sky.exr -o bad.exr --dfg-table 16
expect_usage_error spheremap --dfg-table 16 -o bad.png
expect_usage_error spheremap --dfg-table 0 -o bad.exr
