#!/usr/bin/env python3
"""Makes texkit's bad-file corpus (issue 12): small damaged or hostile files,
byte for byte the same on every run, written from scratch (no library: the
bytes are what this script says). Usage: make_corpus.py [FOLDER] (default:
the folder of this script). tests/cli/corrupt/*.sh run every tool that reads
a kind on each file; tests/cli/corrupt/generator.sh checks that this script
reproduces the committed files.

Kinds, by the name's prefix: exr_, png_, tif_, jpg_, hdr_, tga_, bmp_, gif_
(images that are damaged or claim too much; *_whole.* are the undamaged
files the cut ones were cut from), nan_ (well-formed images whose pixels are not
finite), json_ (scenes), obj_ (meshes, each with a scene obj_NAME.json that
names it).
"""
import os
import struct
import sys
import zlib

OUT = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
made = []


def put(name, data):
    if isinstance(data, str):
        data = data.encode("utf-8")
    with open(os.path.join(OUT, name), "wb") as f:
        f.write(data)
    made.append(name)


# --- OpenEXR: a scanline or tiled file of float RGBA, uncompressed ----------------

def attr(name, typ, value):
    return name.encode() + b"\0" + typ.encode() + b"\0" + struct.pack("<i", len(value)) + value


def box2i(x0, y0, x1, y1):
    return struct.pack("<4i", x0, y0, x1, y1)


def chlist(names, ptype=2):  # 2: FLOAT
    out = b""
    for n in sorted(names):
        out += n.encode() + b"\0" + struct.pack("<iB3xii", ptype, 0, 1, 1)
    return out + b"\0"


def exr_header(w, h, tiles=None, window=None, aspect=1.0, extra=b""):
    x0, y0, x1, y1 = window if window else (0, 0, w - 1, h - 1)
    hd = attr("channels", "chlist", chlist("ABGR"))
    hd += attr("compression", "compression", b"\0")
    hd += attr("dataWindow", "box2i", box2i(x0, y0, x1, y1))
    hd += attr("displayWindow", "box2i", box2i(x0, y0, x1, y1))
    hd += attr("lineOrder", "lineOrder", b"\0")
    hd += attr("pixelAspectRatio", "float", struct.pack("<f", aspect))
    hd += attr("screenWindowCenter", "v2f", struct.pack("<2f", 0, 0))
    hd += attr("screenWindowWidth", "float", struct.pack("<f", 1))
    if tiles:
        hd += attr("tiles", "tiledesc", struct.pack("<IIB", tiles, tiles, 0))
    hd += extra
    version = 2 | (0x200 if tiles else 0)
    return b"\x76\x2f\x31\x01" + struct.pack("<I", version) + hd + b"\0"


def exr_pixels(w, value):
    # one scanline: channels alphabetically (A, B, G, R), w floats each
    return b"".join(struct.pack("<%df" % w, *([value(c)] * w)) for c in "ABGR")


def exr_scanline(w, h, value=lambda c: 0.5, **kw):
    head = exr_header(w, h, **kw)
    table_at = len(head)
    chunks, offsets = b"", []
    for y in range(h):
        line = exr_pixels(w, value)
        offsets.append(table_at + 8 * h + len(chunks))
        chunks += struct.pack("<ii", y, len(line)) + line
    return head, head + struct.pack("<%dQ" % h, *offsets) + chunks


def exr_tiled(w, h, t):
    head = exr_header(w, h, tiles=t)
    nx, ny = (w + t - 1) // t, (h + t - 1) // t
    table_at = len(head)
    chunks, offsets = b"", []
    for ty in range(ny):
        for tx in range(nx):
            data = b"".join(struct.pack("<%df" % t, *([0.25] * t)) for _ in range(t) for _c in "ABGR")
            offsets.append(table_at + 8 * nx * ny + len(chunks))
            chunks += struct.pack("<iiiii", tx, ty, 0, 0, len(data)) + data
    return head, head + struct.pack("<%dQ" % (nx * ny), *offsets) + chunks


def make_exr():
    head, good = exr_scanline(8, 8)
    table = len(head)
    put("exr_trunc_in_header.exr", good[: table // 2])
    put("exr_trunc_after_header.exr", good[:table])
    put("exr_trunc_in_offsets.exr", good[: table + 20])
    put("exr_trunc_one_byte_short.exr", good[:-1])
    # a writer killed mid-file: the offset table still zeros, half the chunks written
    put("exr_offsets_zero.exr", head + b"\0" * 64 + good[table + 64: table + 64 + 4 * (8 + 4 * 32)])
    for name, window in [("huge", (0, 0, 2**30, 2**30)), ("inverted", (7, 7, 0, 0)),
                         ("intmax_half", (2**30 - 1, 2**30 - 1, 2**30 + 6, 2**30 + 6))]:
        h2, _ = exr_scanline(8, 8, window=window)
        put("exr_window_%s.exr" % name, h2 + good[table:])
    thead, tgood = exr_tiled(16, 16, 8)
    put("exr_trunc_in_tile.exr", tgood[: len(thead) + 32 + 40])
    # 1x1 tiles over a 65536^2 window: four billion table entries claimed
    put("exr_tiles_1x1_65536.exr", exr_header(65536, 65536, tiles=1) + b"\0" * 64)
    bogus = attr("chunkCount", "int", struct.pack("<i", 2**31 - 1))
    put("exr_chunkcount_bogus.exr", exr_header(8, 8, extra=bogus) + good[table:])
    for name, aspect in [("nan", float("nan")), ("zero", 0.0)]:
        h2, _ = exr_scanline(8, 8, aspect=aspect)
        put("exr_aspect_%s.exr" % name, h2 + good[table:])


def make_nan():
    nan, inf = float("nan"), float("inf")
    one = bytearray(exr_scanline(8, 8, value=lambda c: 0.5)[1])
    at = len(one) - 8 * 4 + 3 * 4  # the last row ends with its R channel: R of pixel (3, 7)
    one[at:at + 4] = struct.pack("<f", nan)
    put("nan_one.exr", bytes(one))
    put("nan_all.exr", exr_scanline(8, 8, value=lambda c: nan)[1])
    put("nan_plus_inf.exr", exr_scanline(8, 8, value=lambda c: inf if c == "R" else 0.5)[1])
    put("nan_minus_inf.exr", exr_scanline(8, 8, value=lambda c: -inf if c == "G" else 0.5)[1])
    put("nan_alpha_only.exr", exr_scanline(8, 8, value=lambda c: nan if c == "A" else 0.5)[1])


# --- PNG --------------------------------------------------------------------------

def chunk(kind, data, crc=None):
    c = zlib.crc32(kind + data) if crc is None else crc
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", c & 0xFFFFFFFF)


def png(w, h, rows=None, bad_crc=False):
    ihdr = struct.pack(">IIBBBBB", w, h, 8, 0, 0, 0, 0)
    raw = rows if rows is not None else b"".join(b"\0" + b"\x80" * w for _ in range(h))
    idat = zlib.compress(raw, 9)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) +
            chunk(b"IDAT", idat, crc=0x12345678 if bad_crc else None) + chunk(b"IEND", b""))


def make_png():
    put("png_claims_100000.png", png(100000, 100000, rows=b"\0" * 64))
    put("png_width_0.png", png(0, 8, rows=b"\0" * 8))
    put("png_width_2p31.png", png(2**31, 8, rows=b"\0" * 8))
    put("png_bad_crc.png", png(8, 8, bad_crc=True))
    put("png_truncated.png", png(8, 8)[:45])


# --- TIFF: little-endian, one strip a row, uncompressed ---------------------------

def tiff(w, h, bits=8, strip_offset_shift=0, cut=None, rows_per_strip=1):
    spp = 1
    row = (w * bits * spp + 7) // 8
    nstrips = (h + rows_per_strip - 1) // rows_per_strip
    strip_bytes = [row * min(rows_per_strip, h - i * rows_per_strip) for i in range(nstrips)]
    data = b"".join(bytes([(i * 37) & 0xFF]) * n for i, n in enumerate(strip_bytes))
    entries = []
    n_entries = 9
    ifd_at = 8
    arrays_at = ifd_at + 2 + 12 * n_entries + 4
    offs_at = arrays_at
    counts_at = offs_at + 4 * nstrips
    data_at = counts_at + 4 * nstrips
    offsets, at = [], data_at
    for n in strip_bytes:
        offsets.append(at + strip_offset_shift)
        at += n

    def e(tag, typ, count, value):
        entries.append(struct.pack("<HHII", tag, typ, count, value))
    e(256, 4, 1, w)                  # ImageWidth
    e(257, 4, 1, h)                  # ImageLength
    e(258, 3, 1, bits)               # BitsPerSample
    e(259, 3, 1, 1)                  # Compression: none
    e(262, 3, 1, 1)                  # Photometric: min-is-black
    e(273, 4, nstrips, offs_at if nstrips > 1 else offsets[0])  # StripOffsets
    e(277, 3, 1, spp)                # SamplesPerPixel
    e(278, 4, 1, rows_per_strip)     # RowsPerStrip
    e(279, 4, nstrips, counts_at if nstrips > 1 else strip_bytes[0])  # StripByteCounts
    body = (b"II*\0" + struct.pack("<I", ifd_at) + struct.pack("<H", n_entries) + b"".join(entries) +
            struct.pack("<I", 0) + struct.pack("<%dI" % nstrips, *offsets) +
            struct.pack("<%dI" % nstrips, *strip_bytes) + data)
    return body[:cut] if cut else body


def make_tiff():
    good = tiff(16, 16)
    put("tif_width_0.tif", tiff(0, 16))
    put("tif_5_bits.tif", tiff(16, 16, bits=5))
    put("tif_strip_past_end.tif", tiff(16, 16, strip_offset_shift=100000))
    put("tif_trunc_after_header.tif", good[:8 + 2 + 12 * 9 + 4])
    put("tif_trunc_in_data.tif", good[: len(good) - 100])
    put("tif_trunc_one_byte_short.tif", good[:-1])


# --- JPEG and Radiance HDR headers that claim too much ----------------------------

def jpeg(w, h):
    sof = struct.pack(">BHHB", 8, h, w, 1) + b"\x01\x11\x00"
    dqt = b"\x00" + bytes(range(1, 65))
    return (b"\xff\xd8" + b"\xff\xdb" + struct.pack(">H", len(dqt) + 2) + dqt +
            b"\xff\xc0" + struct.pack(">H", len(sof) + 2) + sof + b"\xff\xd9")


def make_jpeg_hdr():
    put("jpg_claims_65500.jpg", jpeg(65500, 65500))
    put("jpg_claims_40000.jpg", jpeg(40000, 40000))
    for n in (65500, 40000):
        put("hdr_claims_%d.hdr" % n, "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y %d +X %d\n" % (n, n) +
            "\x80\x80\x80\x80" * 16)


# --- Whole images cut short or damaged: JPEG, Radiance HDR, TGA, BMP, GIF ---------
# Each is first made whole and valid (a reader decodes it: the checks in
# tests/cli/corrupt/images.sh), then cut at 40% and by 2% of its bytes, as a
# download or a copy that stopped would leave it.

def noise_bytes(n, seed=12345):
    out = bytearray()
    x = seed
    for _ in range(n):
        x = (1103515245 * x + 12345) & 0x7FFFFFFF
        out.append((x >> 16) & 0xFF)
    return bytes(out)


def cuts(prefix, ext, good):
    put("%s_whole.%s" % (prefix, ext), good)
    put("%s_cut_40.%s" % (prefix, ext), good[: len(good) * 40 // 100])
    put("%s_cut_98.%s" % (prefix, ext), good[: len(good) * 98 // 100])


class Bits:
    """MSB-first bit writer with JPEG's 0xFF byte stuffing."""

    def __init__(self):
        self.out, self.acc, self.n = bytearray(), 0, 0

    def put(self, value, length):
        for i in range(length - 1, -1, -1):
            self.acc = (self.acc << 1) | ((value >> i) & 1)
            self.n += 1
            if self.n == 8:
                self.out.append(self.acc)
                if self.acc == 0xFF:
                    self.out.append(0)
                self.acc, self.n = 0, 0

    def flush(self):
        while self.n:
            self.put(1, 1)
        return bytes(self.out)


def jpeg_whole(w, h):
    """A baseline greyscale JPEG whose blocks carry DC steps and a few AC
    coefficients of +-1, with Huffman tables of three codes each (00, 01, 10):
    DC categories 0..2; AC symbols EOB, (run 0, size 1), (run 1, size 1)."""
    seg = lambda m, body: b"\xff" + bytes([m]) + struct.pack(">H", len(body) + 2) + body
    dqt = b"\x00" + bytes([4] * 64)
    sof = struct.pack(">BHHB", 8, h, w, 1) + b"\x01\x11\x00"
    three = bytes([0, 3] + [0] * 14)
    dht = b"\x00" + three + bytes([0, 1, 2]) + b"\x10" + three + bytes([0x00, 0x01, 0x11])
    sos = b"\x01\x01\x00\x00\x3f\x00"
    bits, rnd = Bits(), noise_bytes((w // 8) * (h // 8) * 4)
    for b in range((w // 8) * (h // 8)):
        r = rnd[4 * b: 4 * b + 4]
        cat = r[0] % 3                       # DC difference: 0, +-1 or +-2..3
        bits.put(cat, 2)
        if cat:
            bits.put(r[1] & ((1 << cat) - 1), cat)
        for k in range(r[2] % 6):            # a few AC terms, one at most a run apart
            sym = (0b01, 0b10)[(r[3] >> k) & 1]
            bits.put(sym, 2)
            bits.put((r[1] >> k) & 1, 1)
        bits.put(0b00, 2)                    # EOB
    return (b"\xff\xd8" + seg(0xDB, dqt) + seg(0xC0, sof) + seg(0xC4, dht) + seg(0xDA, sos) +
            bits.flush() + b"\xff\xd9")


def hdr_whole(w, h, rle):
    head = ("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y %d +X %d\n" % (h, w)).encode()
    px = bytes((v % 200) + 20 if i % 4 != 3 else 128 for i, v in enumerate(noise_bytes(w * h * 4)))
    if not rle:
        return head + px
    body = bytearray()
    for y in range(h):
        body += bytes([2, 2, w >> 8, w & 0xFF])
        for c in range(4):
            chan = px[4 * w * y + c: 4 * w * (y + 1): 4]
            for x in range(0, w, 128):
                part = chan[x: x + 128]
                body += bytes([len(part)]) + part
    return head + bytes(body)


def tga_whole(w, h, rle):
    head = struct.pack("<BBBHHBHHHHBB", 0, 0, 10 if rle else 2, 0, 0, 0, 0, 0, w, h, 24, 0)
    px = noise_bytes(w * h * 3)
    if not rle:
        return head + px
    body = bytearray()
    for i in range(0, w * h, 4):              # raw packets of 4 pixels, then a run of 4
        if (i // 4) % 2:
            body += bytes([0x80 | 3]) + px[3 * i: 3 * i + 3]
        else:
            body += bytes([3]) + px[3 * i: 3 * i + 12]
    return head + bytes(body)


def bmp_whole(w, h):
    row = (3 * w + 3) & ~3
    info = struct.pack("<IiiHHIIiiII", 40, w, h, 1, 24, 0, row * h, 2835, 2835, 0, 0)
    px = noise_bytes(row * h)
    return b"BM" + struct.pack("<IHHI", 14 + 40 + len(px), 0, 0, 54) + info + px


def gif_whole(w, h):
    """A GIF of 8-bit codes sent uncompressed: a clear code every 250 pixels
    keeps the LZW codes 9 bits wide."""
    head = b"GIF89a" + struct.pack("<HHBBB", w, h, 0xF7, 0, 0) + bytes(v for i in range(256) for v in (i, i, 255 - i))
    desc = b"\x2c" + struct.pack("<HHHHB", 0, 0, w, h, 0)
    acc = n = 0
    data = bytearray()

    def code(c):
        nonlocal acc, n
        acc |= c << n
        n += 9
        while n >= 8:
            data.append(acc & 0xFF)
            acc >>= 8
            n -= 8
    for i, v in enumerate(noise_bytes(w * h)):
        if i % 250 == 0:
            code(256)
        code(v)
    code(257)
    if n:
        data.append(acc & 0xFF)
    blocks = b"".join(bytes([len(data[i: i + 255])]) + data[i: i + 255] for i in range(0, len(data), 255))
    return head + desc + b"\x08" + blocks + b"\x00\x3b"


def make_cut_images():
    cuts("jpg", "jpg", jpeg_whole(128, 128))
    good = jpeg_whole(128, 128)
    sos = good.index(b"\xff\xda")
    put("jpg_bad_huffman.jpg", good[: sos + 200] + b"\xfe\xff\x00\xfe" * 8 + good[sos + 232:])
    cuts("hdr_flat", "hdr", hdr_whole(64, 64, rle=False))
    cuts("hdr_rle", "hdr", hdr_whole(64, 64, rle=True))
    cuts("tga", "tga", tga_whole(64, 64, rle=False))
    cuts("tga_rle", "tga", tga_whole(64, 64, rle=True))
    cuts("bmp", "bmp", bmp_whole(64, 64))
    cuts("gif", "gif", gif_whole(64, 64))


# --- Scenes -----------------------------------------------------------------------

GOOD = ('{"camera": {"position": [0, 0, 4], "look_at": [0, 0, 0], "fov": 40},\n'
        ' "image": {"width": 8, "height": 8},\n'
        ' "objects": [%s]}\n')
PLANE = '{"type": "plane"}'


def make_json():
    whole = GOOD % PLANE
    put("json_truncated.json", whole[: len(whole) // 2])
    put("json_trailing_comma.json", GOOD % (PLANE + ","))
    put("json_bom.json", "\ufeff" + whole)
    put("json_invalid_utf8.json", whole.encode().replace(b'"plane"', b'"pl\xff\xfene"'))
    put("json_nan.json", whole.replace('"fov": 40', '"fov": NaN'))
    put("json_1e400.json", whole.replace('"fov": 40', '"fov": 1e400'))
    put("json_duplicate_key.json", whole.replace('"fov": 40', '"fov": 40, "fov": 50'))
    put("json_depth_1e4.json", '{"objects": [%s], "x": %s}' % (PLANE, "[" * 10**4 + "]" * 10**4))
    put("json_depth_1e6.json", "[" * 10**6 + "]" * 10**6)
    put("json_wrong_type.json", whole.replace('"width": 8', '"width": "8"'))
    put("json_negative_size.json", whole.replace('"width": 8', '"width": -8'))
    put("json_fractional_size.json", whole.replace('"width": 8', '"width": 8.5'))
    put("json_matrix_overflow.json", GOOD % '{"type": "plane", "scale": [1e300, 1, 1], "translate": [1e300, 0, 0], '
                                            '"matrix": [1e300,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]}')
    put("json_camera_overflow.json", whole.replace('"position": [0, 0, 4]', '"position": [1.7e308, 0, 4]')
        .replace('"look_at": [0, 0, 0]', '"look_at": [-1.7e308, 0, 0]'))
    tex = GOOD % '{"type": "plane", "material": {"texture": "%s"}}'
    put("json_texture_dev_zero.json", tex % "/dev/zero")
    put("json_obj_dev_zero.json", GOOD % '{"type": "obj", "file": "/dev/zero"}')
    put("json_texture_folder.json", tex % ".")
    # (a FIFO cannot be committed: the tests make fifo.tx and fifo.obj beside
    # these scenes, and the output path is the test's own)
    put("json_texture_fifo.json", tex % "fifo.tx")
    put("json_obj_fifo.json", GOOD % '{"type": "obj", "file": "fifo.obj"}')


# --- OBJ --------------------------------------------------------------------------

QUAD = "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n"


def obj(name, text):
    if isinstance(text, str):
        text = text.encode()
    put("obj_%s.obj" % name, text)
    put("obj_%s.json" % name, GOOD % ('{"type": "obj", "file": "obj_%s.obj"}' % name))


def make_obj():
    obj("index_0", QUAD + "f 0 1 2\n")
    obj("index_2p31m1", QUAD + "f 1 2 2147483647\n")
    obj("index_2p31", QUAD + "f 1 2 2147483648\n")
    obj("index_2p32p1", QUAD + "f 1 2 4294967297\n")
    obj("index_2p64", QUAD + "f 1 2 18446744073709551617\n")
    obj("index_negative", QUAD + "f -1 -2 -5\n")
    obj("texcoord_beyond", QUAD + "f 1/9 2/2 3/3\n")
    obj("face_empty", QUAD + "f\nf 1 2 3\n")
    obj("face_two", QUAD + "f 1 2\n")
    obj("v_nan_inf", "v nan inf 0\n" + QUAD + "f 1 2 3\n")
    obj("vn_zero", QUAD + "vn 0 0 0\nf 1//2 2//2 3//2\n")
    obj("v_1e400", QUAD.replace("v 1 1 0", "v 1 1e400 0") + "f 1 2 3\n")
    n = 100000
    ring = "".join("v %.6f %.6f 0\n" % (__import__("math").cos(6.283185307179586 * k / n),
                                        __import__("math").sin(6.283185307179586 * k / n)) for k in range(n))
    obj("face_100k", ring + "f " + " ".join(str(k + 1) for k in range(n)) + "\n")
    obj("line_10mb", QUAD + "# " + "x" * (10 << 20) + "\nf 1 2 3\n")
    obj("cr_only", (QUAD + "f 1 2 3\nf 1 2 2147483648\n").replace("\n", "\r"))
    obj("nul_bytes", QUAD + "f 1 2\0 3\n")


if __name__ == "__main__":
    os.makedirs(OUT, exist_ok=True)
    for make in (make_exr, make_nan, make_png, make_tiff, make_jpeg_hdr, make_cut_images, make_json, make_obj):
        make()
    with open(os.path.join(OUT, "MANIFEST"), "w") as f:
        f.write("".join(n + "\n" for n in sorted(made)))
