# texkit's KTX2 reader against a file it did not write (issue 24): ARM's
# astcenc encodes the blocks, and this test packs them into a KTX2 of one
# level by the specification itself (python's struct, no texkit code);
# texkit must decode the same texels as astcenc's own decompressor. Then
# OpenImageIO reads texkit's DDS files of the formats it knows.
source "$TEXKIT_CLI_LIB"
command -v astcenc >/dev/null || { echo "no astcenc (apt-get install astcenc)"; exit 77; }
decode=$(dirname "$TEXKIT_GLREF")/texkit_gpu_decode
oiiotool --pattern fill:topleft=0.9,0.2,0.1:bottomright=0.1,0.3,0.9 40x24 3 \
  --pattern noise:type=uniform:min=0:max=0.2:seed=5 40x24 3 --add --ch R,G,B,A=1.0 -d uint8 -o in.png
astcenc -cl in.png in.astc 6x6 -medium >/dev/null
astcenc -dl in.astc astcenc_dec.png >/dev/null
python3 - in.astc packed.ktx2 <<'PY'
import struct, sys
data = open(sys.argv[1], 'rb').read()
assert data[:4] == bytes([0x13, 0xAB, 0xA1, 0x5C])  # the .astc file's magic
bw, bh = data[4], data[5]
w = data[7] | data[8] << 8 | data[9] << 16
h = data[10] | data[11] << 8 | data[12] << 16
blocks = data[16:]
assert len(blocks) == ((w + bw - 1) // bw) * ((h + bh - 1) // bh) * 16
vk = 165  # VK_FORMAT_ASTC_6x6_UNORM_BLOCK
# The data format descriptor: one basic block, one sample (KDFS 1.3).
dfd_block = struct.pack('<IHHBBBB4B8B', 0, 2, 24 + 16, 162, 1, 1, 0, bw - 1, bh - 1, 0, 0, 16, 0, 0, 0, 0, 0, 0, 0)
sample = struct.pack('<HBB4BII', 0, 127, 0, 0, 0, 0, 0, 0, 0xFFFFFFFF)
dfd = struct.pack('<I', 4 + len(dfd_block) + len(sample)) + dfd_block + sample
kv = b'KTXorientation\0rd\0'
kvd = struct.pack('<I', len(kv)) + kv
kvd += b'\0' * (-len(kvd) % 4)
header_end = 12 + 9 * 4 + 4 * 4 + 2 * 8 + 24
dfd_at = header_end
kvd_at = dfd_at + len(dfd)
level_at = kvd_at + len(kvd)
level_at += -level_at % 16
out = bytes([0xAB, 0x4B, 0x54, 0x58, 0x20, 0x32, 0x30, 0xBB, 0x0D, 0x0A, 0x1A, 0x0A])
out += struct.pack('<9I', vk, 1, w, h, 0, 0, 1, 1, 0)
out += struct.pack('<4I2Q', dfd_at, len(dfd), kvd_at, len(kvd), 0, 0)
out += struct.pack('<3Q', level_at, len(blocks), len(blocks))
out += dfd + kvd
out += b'\0' * (level_at - len(out))
out += blocks
open(sys.argv[2], 'wb').write(out)
PY
"$decode" packed.ktx2 texkit_dec.exr
oiiotool texkit_dec.exr -d uint8 -o texkit_dec.png
oiiotool astcenc_dec.png --ch R,G,B -o astcenc_rgb.png
oiiotool texkit_dec.png --ch R,G,B -o texkit_rgb.png
idiff_ok astcenc_rgb.png texkit_rgb.png -fail 0
# OpenImageIO 2.4 reads texkit's DDS files of linear BC1, BC3, BC4 and BC5
# (the legacy FourCC) and BC4, BC5 of the DX10 header, the same texels as texkit.
for enc in bc1 bc3 bc4 bc5; do
  mipgen in.png -o "l_$enc.dds" --encode "$enc" --data
  iinfo -v "l_$enc.dds" >info.txt || { cat info.txt; fail "iinfo cannot read l_$enc.dds"; }
  grep -q "MIP-map levels: 40x24 20x12 10x6 5x3 2x1 1x1" info.txt || { cat info.txt; fail "l_$enc.dds: levels"; }
  "$decode" "l_$enc.dds" "texkit_$enc.exr"
  for level in 0 1 2 3 4 5; do
    # (OpenImageIO gives BC1 an alpha of 1, which texkit's reader leaves out.)
    oiiotool "l_$enc.dds" --selectmip "$level" $([ "$enc" = bc1 ] && echo "--ch R,G,B") -d float -o oiio.exr
    oiiotool "texkit_$enc.exr" --selectmip "$level" -d float -o ours.exr
    idiff_ok oiio.exr ours.exr -fail 1e-6
  done
done
