# --normal-map filters normals as vectors and renormalises every level.
source "$TEXKIT_CLI_LIB"
# A bumpy field of unit normals, encoded N/2 + 1/2: N = normalize(x, y, 1).
oiiotool --pattern noise:type=uniform:min=-1:max=1:seed=5 64x64 2 --ch R,G,B=1.0 -d float -o raw.exr
# (R,G,1)/|(R,G,1)| with oiiotool: divide by the length.
oiiotool raw.exr --powc 2 --chsum --powc 0.5 --ch 0,0,0 -o len.exr
oiiotool raw.exr len.exr --div --mulc 0.5 --addc 0.5 -d float -o normals.exr
mipgen normals.exr -o n.exr --normal-map -d float --levels-out 'n_%d.exr' --wrap periodic
for k in 1 3 5; do
  oiiotool n_$k.exr --mulc 2 --subc 1 --powc 2 --chsum --printstats >s.txt
  grep -q "Stats Min: 0.99999" s.txt || grep -q "Stats Min: 1.0000" s.txt || { cat s.txt; fail "level $k not unit length"; }
  grep -q "Stats Max: 1.0000" s.txt || grep -q "Stats Max: 0.99999" s.txt || { cat s.txt; fail "level $k not unit length"; }
done
# Without --normal-map the plain average is shorter than one.
mipgen normals.exr -o plain.exr --data -d float --levels-out 'p_%d.exr' --wrap periodic
oiiotool p_5.exr --mulc 2 --subc 1 --powc 2 --chsum --printstats | grep -q "Stats Max: 0\.[0-8]" ||
  fail "the plain average is not shorter: the test input is too smooth"
iinfo -v n.exr | grep -q 'texkit:normalmap: 1' || fail "no texkit:normalmap"
