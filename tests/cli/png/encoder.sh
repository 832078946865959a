# texkit's parallel PNG encoder (pngwrite.h) end to end, through the tools
# that write PNG: pngcheck accepts every file; OpenImageIO reads back exactly
# the pixels of the same image written by OpenImageIO itself (the TIFF that
# the same command writes); the bytes do not depend on --threads (1, 2 and 7,
# for an odd split of the bands); grey and RGB, 8 and 16 bits, one row and
# one pixel; RGBA with unassociated alpha from spheremap; and the size stays
# within 2% of OpenImageIO's PNG of the same pixels.
source "$TEXKIT_CLI_LIB"
command -v pngcheck >/dev/null || { echo "SKIP: no pngcheck"; exit 77; }

# png_ok FILE: pngcheck finds no error.
png_ok() { pngcheck -q "$1" >pngcheck.txt 2>&1 || { cat pngcheck.txt; fail "pngcheck refuses $1"; }; }

# same_whatever_threads NAME CMD...: CMD -o NAME.png at --threads 1, 2 and 7
# gives the same bytes, pngcheck accepts it, and it holds the pixels of
# CMD -o NAME.tif (written by OpenImageIO).
same_whatever_threads() {
  local name=$1; shift
  "$@" -o "$name.png" --threads 1
  png_ok "$name.png"
  for t in 2 7; do
    "$@" -o "$name.t$t.png" --threads "$t"
    same_bytes "$name.png" "$name.t$t.png"
  done
  "$@" -o "$name.tif" --compression none
  idiff_ok "$name.tif" "$name.png" -fail 0
}

# Heights (grey), 8 and 16 bits; many bands (300x200) and one band.
fbm="--procedural fbm:freq=8:octaves=6:seed=3"
same_whatever_threads g8 bumpnormal $fbm --size 300x400 --kind height -d uint8
same_whatever_threads g16 bumpnormal $fbm --size 300x400 --kind height -d uint16
same_whatever_threads small bumpnormal $fbm --size 23x7 --kind height -d uint8
# Normal maps (RGB) from those heights, 8 and 16 bits.
same_whatever_threads n8 bumpnormal g8.png
same_whatever_threads n16 bumpnormal g8.png -d uint16
# One row, one pixel.
same_whatever_threads row bumpnormal $fbm --size 257x1 --kind normal -d uint8
same_whatever_threads pixel bumpnormal $fbm --size 1x1 --kind normal -d uint16

# The grey 16-bit file really is 16-bit, and the RGB one RGB.
pngcheck -v g16.png | grep -q "16-bit grayscale" || fail "g16.png is not 16-bit grey"
pngcheck -v n8.png | grep -q "24-bit RGB" || fail "n8.png is not 8-bit RGB"

# RGBA with unassociated alpha (a sphere map: alpha 0 outside the disc).
make_sky sky.exr 128
spheremap sky.exr -o sph.png --size 64 -d uint8
png_ok sph.png
pngcheck -v sph.png | grep -q "32-bit RGB+alpha" || fail "sph.png is not RGBA"
# The same map through OpenImageIO's TIFF writer, which keeps alpha
# associated: its colour codes are the premultiplied ones rounded, a code
# (1/255) apart from the PNG's where alpha is fractional; its alpha is the
# PNG's exactly. (OpenImageIO's re-encoding of sph.png was compared before:
# any PNG passed, one with its channels swapped too.)
spheremap sky.exr -o sph.tif --size 64 -d uint8
idiff_ok sph.tif sph.png -fail 0.0040
oiiotool sph.tif --ch A -o sph_a.tif
oiiotool sph.png --ch A -o sph_a.png
idiff_ok sph_a.tif sph_a.png -fail 0
oiiotool sph.png --ch B,G,R,A -o swapped.png
if idiff -fail 0.0040 sph.tif swapped.png >idiff.txt 2>&1; then fail "a PNG with its channels swapped passes"; fi

# Size: a 1024^2 normal map of fBm heights (a photo-like texture) against
# OpenImageIO's PNG of the same pixels, at the same zlib level (6).
bumpnormal $fbm --size 1024x1024 --kind normal -d uint8 -o big.png
bumpnormal $fbm --size 1024x1024 --kind normal -d uint8 -o big.tif --compression none
oiiotool --nosoftwareattrib big.tif -o big_oiio.png
idiff_ok big_oiio.png big.png -fail 0
ours=$(stat -c %s big.png) theirs=$(stat -c %s big_oiio.png)
echo "size: ours $ours bytes, OpenImageIO's $theirs bytes"
awk -v a="$ours" -v b="$theirs" 'BEGIN {exit !(a <= 1.02 * b)}' ||
  fail "big.png is $ours bytes, more than 2% over OpenImageIO's $theirs"
expect_no_temporaries
