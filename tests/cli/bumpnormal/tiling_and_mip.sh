# A periodic source gives a tiling normal map (the derivatives wrap), and
# mipgen --normal-map takes bumpnormal's normal maps with unit-length levels.
source "$TEXKIT_CLI_LIB"
bumpnormal --procedural fbm:freq=4:octaves=4:periodic=1:seed=2 --size 128x128 -o h.exr --kind height
iinfo -v h.exr | grep -q 'texkit:kind: "height"' || fail "no texkit:kind"
oiiotool h.exr --cshift +64+64 -o h_shift.exr
bumpnormal h.exr -o n.exr -d float --wrap periodic --scale 0.05
bumpnormal h_shift.exr -o n_shift.exr -d float --wrap periodic --scale 0.05
oiiotool n.exr --cshift +64+64 -o n_then_shift.exr
# Shifting commutes with the normal map only if the first and last columns
# (and rows) continue each other.
idiff_ok n_shift.exr n_then_shift.exr -fail 0.000001
# With clamp the seam shows: they differ.
bumpnormal h_shift.exr -o c_shift.exr -d float --wrap clamp --scale 0.05
if idiff -fail 0.001 c_shift.exr n_then_shift.exr >/dev/null 2>&1; then fail "clamp and periodic agree"; fi
# --mip: a tiled MIP texture with unit normals at every level.
bumpnormal h.exr -o n.tx --mip --wrap periodic --scale 0.05 -d float
iinfo -v n.tx | grep -q "MIP-map levels: 128x128 64x64" || { iinfo -v n.tx; fail "--mip levels"; }
# mipgen --normal-map on an 8-bit bumpnormal normal map.
bumpnormal h.exr -o n8.png --wrap periodic --scale 0.05
mipgen n8.png -o n8.tx --normal-map --wrap periodic -d float --levels-out 'l_%d.exr'
for k in 1 3 5; do
  oiiotool l_$k.exr --mulc 2 --subc 1 --powc 2 --chsum --printstats >s.txt
  grep -Eq "Stats Min: (0.99999|1.0000)" s.txt && grep -Eq "Stats Max: (0.99999|1.0000)" s.txt ||
    { cat s.txt; fail "mipgen level $k of a bumpnormal map is not unit length"; }
done
# Per-axis wrap: periodic in s, clamp in t.
bumpnormal h.exr -o mixed.exr --swrap periodic --twrap clamp -d float --scale 0.05
iinfo -v mixed.exr | grep -q 'wrapmodes: "periodic,clamp"' || fail "per-axis wrap not recorded"
