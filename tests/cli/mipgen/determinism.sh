# The same bytes for the same input and options, whatever --threads is.
source "$TEXKIT_CLI_LIB"
oiiotool --pattern noise:seed=9 333x211 4 -d uint8 -o in.png
for out in a.tx a.exr; do
  for filter in box lanczos3; do
    mipgen in.png -o t1_$out --threads 1 --filter $filter --mip-source level0
    mipgen in.png -o t2_$out --threads 2 --filter $filter --mip-source level0
    mipgen in.png -o t0_$out --filter $filter --mip-source level0
    same_bytes t1_$out t2_$out
    same_bytes t1_$out t0_$out
  done
done
# Level 0 of an 8-bit input is freed band by band (256 rows) once written and
# filtered from, unless a per-level view keeps it: both ways, the same bytes.
oiiotool --pattern noise:seed=4 97x1100 4 -d uint8 -o tall.png
for filter in box mitchell lanczos3; do
  mipgen tall.png -o freed.tx --filter $filter --wrap mirror
  mipgen tall.png -o kept.tx --filter $filter --wrap mirror --contact-sheet sheet.png
  same_bytes freed.tx kept.tx
done
# Per-level files and contact sheets carry the source's DateTime, not the
# clock: the same bytes from runs seconds apart.
mipgen in.png -o a1.tx --levels-out 'a1_%d.tif' --contact-sheet a1.png
sleep 1.1
mipgen in.png -o a2.tx --levels-out 'a2_%d.tif' --contact-sheet a2.png --threads 1
same_bytes a1_0.tif a2_0.tif
same_bytes a1_3.tif a2_3.tif
same_bytes a1.png a2.png
