# mipgen --encode (issue 24): every block format into KTX2 and DDS, near
# the source, the same bytes whatever the threads, -u by content, and the
# refusals of what a container cannot hold.
source "$TEXKIT_CLI_LIB"
decode=$(dirname "$TEXKIT_GLREF")/texkit_gpu_decode  # built beside texkit_glref
oiiotool --pattern fill:topleft=0.9,0.2,0.1:topright=0.1,0.8,0.2:bottomleft=0.2,0.3,0.9:bottomright=0.9,0.9,0.8 96x80 3 \
  --pattern noise:type=gaussian:mean=0:stddev=0.03:seed=4 96x80 3 --add -d uint8 -o in.png
# Level 0 of each, decoded by texkit, against the source (sRGB codes for the
# colour formats, so the comparison is in the file's own space).
for enc in bc1 bc3 bc7 astc:6x6 astc:4x4:fast; do
  for ext in ktx2 dds; do
    [ "$ext" = dds ] && [[ $enc == astc* ]] && continue
    out="t_${enc//:/_}.$ext"
    mipgen in.png -o "$out" --encode "$enc"
    "$decode" "$out" dec.exr
    [ "$(iinfo -v dec.exr | grep -c 'MIP-map levels: 96x80 48x40 24x20 12x10 6x5 3x2 1x1')" -eq 1 ] ||
      { iinfo -v dec.exr; fail "$out: not the 7 levels of 96x80"; }
    oiiotool dec.exr --colorconvert linear sRGB -d uint8 -o dec0.png
    psnr_at_least in.png dec0.png 32
  done
done
# The same bytes on one thread and on two.
mipgen in.png -o one.ktx2 --encode bc1 --threads 1
mipgen in.png -o two.ktx2 --encode bc1 --threads 2
same_bytes one.ktx2 two.ktx2
mipgen in.png -o one.ktx2 --encode astc:6x6 --threads 1
mipgen in.png -o two.ktx2 --encode astc:6x6 --threads 2
same_bytes one.ktx2 two.ktx2
# Zstandard: smaller, and the same levels.
mipgen in.png -o z.ktx2 --encode bc1 --zstd 19
"$decode" z.ktx2 z.exr
"$decode" one.ktx2 one.exr 2>/dev/null || true
mipgen in.png -o plain.ktx2 --encode bc1
"$decode" plain.ktx2 plain.exr
idiff_ok plain.exr z.exr -fail 0 -a
[ "$(stat -c %s z.ktx2)" -lt "$(stat -c %s plain.ktx2)" ] || fail "zstd did not shrink the file"
# -u by content: the KTX2 records the provenance, the DDS its fingerprint.
for out in u.ktx2 u.dds; do
  mipgen in.png -o "$out" --encode bc3
  mipgen in.png -o "$out" --encode bc3 -u -v 2>err.txt
  grep -q "up to date" err.txt || { cat err.txt; fail "$out: -u rebuilt an up-to-date texture"; }
  mipgen in.png -o "$out" --encode bc7 -u -v 2>err.txt
  grep -q "up to date" err.txt && fail "$out: -u kept a texture of other blocks"
done
# A normal map in BC5 keeps x and y; texkit's reader rebuilds z.
bumpnormal --procedural perlin:freq=4 --size 64x64 --scale 0.2 -o n_raw.png
mipgen n_raw.png -o n.tx --normal-map
mipgen n_raw.png -o n.ktx2 --normal-map --encode bc5
"$decode" n.ktx2 n.exr
[ "$(iinfo -v n.exr | grep -c 'channel list: R, G, B$')" -eq 1 ] || fail "a BC5 normal map does not read as three channels"
psnr_at_least n.tx n.exr 38
# Refusals: one line each, naming the option, no file left.
expect_exit 2 mipgen in.png -o x.tx --encode bc1
expect_one_line_error mipgen "--encode"
expect_exit 2 mipgen in.png -o x.ktx2
expect_one_line_error mipgen "--encode"
expect_exit 2 mipgen in.png -o x.dds --encode astc:6x6
expect_one_line_error mipgen "--encode"
expect_exit 2 mipgen in.png -o x.dds --encode bc1 --zstd 3
expect_one_line_error mipgen "--zstd"
expect_exit 2 mipgen in.png -o x.ktx2 --encode bc2
expect_one_line_error mipgen "--encode"
expect_exit 2 mipgen in.png -o x.ktx2 --encode bc1 -d half
expect_one_line_error mipgen "-d"
expect_exit 2 mipgen in.png -o x.ktx2 --encode bc1 --out-colorspace Rec709
expect_one_line_error mipgen "--out-colorspace"
expect_no_file x.tx x.ktx2 x.dds
expect_no_temporaries
# Alpha: the blocks hold straight codes, and texkit's reader premultiplies
# them once (a texel of alpha 0.3 must not come back 3.3 times too bright:
# before the fix, 4.9 where 0.3 was meant). The tolerance is the blocks'
# own error in linear light, which reaches 0.05 at the bright end.
oiiotool --pattern fill:topleft=0.2,0.9,0.3,1:topright=0.9,0.9,0.9,0.3:bottomleft=0.9,0.2,0.2,0.3:bottomright=0.1,0.1,0.8,1 \
  64x64 4 -d uint8 -o rgba.png
mipgen rgba.png -o ref.exr
for enc in bc3 bc7 astc:4x4; do
  mipgen rgba.png -o "a_${enc//:/_}.ktx2" --encode "$enc"
  mipgen "a_${enc//:/_}.ktx2" -o back.exr
  oiiotool ref.exr --selectmip 0 -o ref0.exr
  oiiotool back.exr --selectmip 0 -o back0.exr
  idiff_ok ref0.exr back0.exr -fail 0.08
done
# A DDS cut short is an error naming it, not black texels from another reader.
mipgen in.png -o cut_src.dds --encode bc7
head -c 3000 cut_src.dds >cut.dds
expect_exit 1 mipgen cut.dds -o cut_out.exr
expect_one_line_error_path mipgen cut.dds
grep -q "cut short" err.txt || { cat err.txt; fail "a cut DDS is not said to be cut short"; }
expect_no_file cut_out.exr
# What a new user typed: other tools' names and the case get a hint; what
# would lose data is refused (a normal map in one channel, an environment
# in two) or said (alpha dropped, a range clamped).
expect_exit 2 mipgen in.png -o x.ktx2 --encode BC7
expect_one_line_error mipgen "did you mean bc7?"
expect_exit 2 mipgen in.png -o x.ktx2 --encode dxt5
expect_one_line_error mipgen "did you mean bc3?"
expect_exit 2 mipgen n_raw.png -o x.ktx2 --normal-map --encode bc4
expect_one_line_error mipgen "--encode"
expect_exit 2 bumpnormal --procedural perlin:freq=4 --size 32x32 -o x.dds --encode bc5
expect_one_line_error bumpnormal "add --mip"
oiiotool --pattern fill:top=0.2,0.3,4:bottom=0.5,0.5,0.5 32x16 3 -d half -o sky.exr
expect_exit 2 spheremap sky.exr --input-layout latlong -o x.ktx2 --layout cube --size 8 --mip --encode bc5
expect_one_line_error spheremap "--encode"
expect_exit 2 spheremap sky.exr --input-layout latlong -o x.ktx2 --layout cube --size 8 --mip --encode bc6h --out-colorspace sRGB
expect_one_line_error spheremap "--out-colorspace"
mipgen rgba.png -o w.dds --encode bc1 2>err.txt
grep -q "drops the source's alpha" err.txt || { cat err.txt; fail "bc1 of an RGBA source says nothing of its alpha"; }
mipgen sky.exr -o w.ktx2 --encode bc7 2>err.txt
grep -q "clamped" err.txt || { cat err.txt; fail "bc7 of an HDR source says nothing of the clamp"; }
expect_no_file x.ktx2 x.dds
expect_exit 2 mipgen in.png -o x.ktx2 --encode bc7 --compression zip
expect_one_line_error mipgen "--zstd"
# A header that claims a huge texture: the limits refuse it before a level
# is read or inflated (the levels are read on the first decode).
mipgen in.png -o z_small.ktx2 --encode bc1 --zstd 3
python3 - <<'PY'
import struct
b = bytearray(open('z_small.ktx2', 'rb').read())
struct.pack_into('<II', b, 20, 65536, 65536)  # pixelWidth, pixelHeight
open('huge.ktx2', 'wb').write(b)
PY
expect_exit 1 /usr/bin/time -f "%M" -o peak.txt mipgen huge.ktx2 -o huge.exr
grep -q "over the limit" err.txt || { cat err.txt; fail "a huge header is not refused by the limits"; }
[ "$(tail -1 peak.txt)" -lt 200000 ] || fail "the refusal of a huge header took $(tail -1 peak.txt) KiB"
expect_no_file huge.exr
# An RGB source in blocks of four channels reads back as RGB (texkit:channels).
mipgen in.png -o rgb.ktx2 --encode bc7
"$decode" rgb.ktx2 rgb.exr
[ "$(iinfo -v rgb.exr | grep -c 'channel list: R, G, B$')" -eq 1 ] || { iinfo -v rgb.exr; fail "an RGB source's BC7 does not read back as RGB"; }
# spheremap's cube map and GGX chain, and cubemap2sphere's sphere map, as
# BC6H KTX2: near the uncompressed maps they are encoded from.
spheremap sky.exr --input-layout latlong -o env.exr --layout cube --size 16 --mip
spheremap sky.exr --input-layout latlong -o env.ktx2 --layout cube --size 16 --mip --encode bc6h
"$decode" env.ktx2 env_dec.exr
[ "$(iinfo -v env_dec.exr | grep -cE ' 16 x +96,')" -eq 1 ] || { iinfo -v env_dec.exr; fail "a cube KTX2 is not six 16^2 faces"; }
oiiotool env.exr --selectmip 0 -o env0.exr
oiiotool env_dec.exr --selectmip 0 -o env_dec0.exr
psnr_at_least env0.exr env_dec0.exr 40
spheremap sky.exr --input-layout latlong -o ggx.ktx2 --layout cube --size 16 --prefilter ggx --encode bc6h
"$decode" ggx.ktx2 ggx_dec.exr
cubemap2sphere env.exr -o sph.ktx2 --size 32 --mip --encode bc6h
"$decode" sph.ktx2 sph_dec.exr
[ "$(iinfo -v sph_dec.exr | grep -cE ' 32 x +32,')" -eq 1 ] || { iinfo -v sph_dec.exr; fail "cubemap2sphere's KTX2 is not 32^2"; }
