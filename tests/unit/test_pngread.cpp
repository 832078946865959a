#include "helpers.h"
#include "texkit/core/error.h"
#include "texkit/io/pngread.h"
#include "texkit/io/pngwrite.h"
#include "differential.h"

#include <OpenImageIO/imageio.h>
#include "texkit/io/oiioconvert.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>

using namespace texkit;

namespace {

using Bytes = std::vector<unsigned char>;

void put32(Bytes& b, uint32_t v) {
    for (int s = 24; s >= 0; s -= 8)
        b.push_back((unsigned char)(v >> s));
}

void chunk(Bytes& out, const char* type, const Bytes& data) {
    put32(out, uint32_t(data.size()));
    Bytes td(type, type + 4);
    td.insert(td.end(), data.begin(), data.end());
    out.insert(out.end(), td.begin(), td.end());
    put32(out, uint32_t(crc32(0L, td.data(), uInt(td.size()))));
}

// A PNG made here, independently of texkit's writer: rows of packed samples
// (bits bits each, nsamples a pixel), filter None, optionally Adam7
// interlaced, with extra chunks before IDAT.
struct RawPng {
    int w, h, bits, color_type, nsamples;
    bool adam7 = false;
    std::vector<std::pair<std::string, Bytes>> extra;
};

uint32_t sample(const RawPng& p, const Bytes& px, int x, int y, int s) {
    const size_t i = (size_t(y) * size_t(p.w) + size_t(x)) * size_t(p.nsamples) + size_t(s);
    return p.bits == 16 ? uint32_t(px[2 * i]) << 8 | px[2 * i + 1] : px[i] & ((1u << p.bits) - 1);
}

// The scanlines (filter byte 0) of the pixels in columns x0, x0+dx, ... of
// rows y0, y0+dy, ...: one Adam7 pass, or the whole image.
void add_rows(const RawPng& p, const Bytes& px, int x0, int dx, int y0, int dy, Bytes& raw) {
    for (int y = y0; y < p.h; y += dy) {
        if (x0 >= p.w)
            return;
        raw.push_back(0);
        uint32_t acc = 0;
        int nbits = 0;
        for (int x = x0; x < p.w; x += dx)
            for (int s = 0; s < p.nsamples; ++s) {
                acc = acc << p.bits | sample(p, px, x, y, s);
                for (nbits += p.bits; nbits >= 8; nbits -= 8)
                    raw.push_back((unsigned char)(acc >> (nbits - 8)));
            }
        if (nbits)
            raw.push_back((unsigned char)(acc << (8 - nbits)));
    }
}

// px: one byte a sample (two, big-endian, at 16 bits).
std::string write_raw_png(const std::string& path, const RawPng& p, const Bytes& px) {
    Bytes out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'}, ihdr;
    put32(ihdr, uint32_t(p.w));
    put32(ihdr, uint32_t(p.h));
    ihdr.insert(ihdr.end(), {(unsigned char)p.bits, (unsigned char)p.color_type, 0, 0,
                             (unsigned char)(p.adam7 ? 1 : 0)});
    chunk(out, "IHDR", ihdr);
    for (const auto& e : p.extra)
        chunk(out, e.first.c_str(), e.second);
    Bytes raw;
    if (p.adam7) {
        const int passes[7][4] = {{0, 8, 0, 8}, {4, 8, 0, 8}, {0, 4, 4, 8}, {2, 4, 0, 4},
                                  {0, 2, 2, 4}, {1, 2, 0, 2}, {0, 1, 1, 2}};
        for (const auto& q : passes)
            add_rows(p, px, q[0], q[1], q[2], q[3], raw);
    } else {
        add_rows(p, px, 0, 1, 0, 1, raw);
    }
    Bytes z(compressBound(uLong(raw.size())));
    uLongf zn = uLongf(z.size());
    compress(z.data(), &zn, raw.data(), uLong(raw.size()));
    z.resize(zn);
    chunk(out, "IDAT", z);
    chunk(out, "IEND", {});
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(out.data()),
                                                std::streamsize(out.size()));
    return path;
}

Bytes random_bytes(size_t n, unsigned seed) {
    std::mt19937 rng(seed);
    Bytes b(n);
    for (auto& v : b)
        v = (unsigned char)rng();
    return b;
}

// What OpenImageIO reads, in the file's own codes, alpha unassociated.
Bytes oiio_codes(const std::string& path, texkit::ImageSpec* spec = nullptr) {
    OIIO::ImageSpec keep;
    keep.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path, &keep);
    EXPECT_TRUE(in) << path << ": " << OIIO::geterror();
    if (!in)
        return {};
    const texkit::ImageSpec s = texkit::from_oiio(in->spec());
    Bytes b(s.image_bytes());
    EXPECT_TRUE(in->read_image(0, 0, 0, s.nchannels, texkit::to_oiio(s.format), b.data())) << in->geterror();
    if (spec)
        *spec = s;
    return b;
}

// Everything through PngRowReader, in bands of band rows.
Bytes spng_codes(const std::string& path, int band) {
    auto r = PngRowReader::open(path);
    const size_t row = size_t(r->width()) * size_t(r->nchannels()) * r->type().size();
    Bytes b(row * size_t(r->height()));
    for (int y = 0; y < r->height(); y += band)
        r->read_rows(y, std::min(r->height(), y + band), b.data() + size_t(y) * row);
    return b;
}

void expect_same_as_oiio(const std::string& path) {
    texkit::ImageSpec theirs;
    const Bytes want = oiio_codes(path, &theirs);
    for (int band : {1, 7, 1000})
        EXPECT_EQ(spng_codes(path, band), want) << path << ", bands of " << band;
    auto r = PngRowReader::open(path);
    EXPECT_EQ(r->nchannels(), theirs.nchannels) << path;
    EXPECT_EQ(r->type(), theirs.format) << path;
    EXPECT_EQ(r->spec().channelnames, theirs.channelnames) << path;
    EXPECT_EQ(r->spec().alpha_channel, theirs.alpha_channel) << path;
}

std::string texkit_png(const std::string& path, int w, int h, int nc, texkit::TypeDesc t,
                       const std::string& cs) {
    texkit::ImageSpec spec(w, h, nc, t);
    if (!cs.empty())
        spec.attribute("oiio:ColorSpace", cs);
    spec.attribute("texkit:tool", "test");
    spec.attribute("DateTime", "2001:02:03 04:05:06");
    const Bytes codes = random_bytes(spec.image_bytes(), unsigned(w + nc));
    write_png(path, path, spec, codes.data());
    return path;
}

}  // namespace

TEST(PngRead, RowsAreThoseOpenImageIOReads) {
    const std::string dir = texkit_test::scratch("pngread_rows");
    for (texkit::TypeDesc t : {texkit::TypeDesc::UINT8, texkit::TypeDesc::UINT16})
        for (int nc = 1; nc <= 4; ++nc)
            expect_same_as_oiio(texkit_png(dir + "/a.png", 123, 45, nc, t, ""));
}

TEST(PngRead, PalettesLowBitGreyAndTransparencyExpandAsOpenImageIODoes) {
    const std::string dir = texkit_test::scratch("pngread_expand");
    Bytes plte, trns = {0, 128, 255};
    for (int i = 0; i < 16; ++i)
        plte.insert(plte.end(), {(unsigned char)(i * 16), (unsigned char)(255 - i * 9), 7});
    Bytes idx = random_bytes(37 * 11, 2);
    for (auto& v : idx)
        v &= 15;
    write_raw_png(dir + "/pal.png", {37, 11, 4, 3, 1, false, {{"PLTE", plte}}}, idx);
    expect_same_as_oiio(dir + "/pal.png");
    write_raw_png(dir + "/palt.png", {37, 11, 8, 3, 1, false, {{"PLTE", plte}, {"tRNS", trns}}}, idx);
    expect_same_as_oiio(dir + "/palt.png");
    write_raw_png(dir + "/grey2.png", {37, 11, 2, 0, 1, false, {}}, random_bytes(37 * 11, 3));
    expect_same_as_oiio(dir + "/grey2.png");
    write_raw_png(dir + "/rgbt.png", {9, 5, 8, 2, 3, false, {{"tRNS", {0, 7, 0, 7, 0, 7}}}},
                  random_bytes(9 * 5 * 3, 4));
    expect_same_as_oiio(dir + "/rgbt.png");
}

TEST(PngRead, InterlacedFilesAreDecoded) {
    const std::string dir = texkit_test::scratch("pngread_adam7");
    const RawPng rgba16{29, 19, 16, 6, 4, true, {}}, grey1{13, 3, 1, 0, 1, true, {}};
    write_raw_png(dir + "/i16.png", rgba16, random_bytes(29 * 19 * 8, 5));
    expect_same_as_oiio(dir + "/i16.png");
    write_raw_png(dir + "/i1.png", grey1, random_bytes(13 * 3, 6));
    expect_same_as_oiio(dir + "/i1.png");
    EXPECT_TRUE(PngRowReader::open(dir + "/i16.png")->header().interlaced);
}

TEST(PngRead, ColourFactsAreThoseOpenImageIOSees) {
    const std::string dir = texkit_test::scratch("pngread_colour");
    for (const char* cs : {"sRGB", "linear", "Gamma2.2", "raw", ""}) {
        const std::string path = texkit_png(dir + "/c.png", 8, 8, 3,
                                            *cs ? texkit::TypeDesc::UINT8 : texkit::TypeDesc::UINT16, cs);
        texkit::ImageSpec theirs;
        oiio_codes(path, &theirs);
        auto r = PngRowReader::open(path);
        for (const char* name : {"oiio:ColorSpace", "texkit:tool", "DateTime"})
            EXPECT_EQ(r->spec().get_string_attribute(name), theirs.get_string_attribute(name))
                << cs << ": " << name;
        EXPECT_EQ(r->header().has_srgb, std::string(cs) == "sRGB") << cs;
    }
    // gAMA alone (no text saying the colour space): OpenImageIO's name for it.
    Bytes gama;
    put32(gama, 45455);
    for (const auto& g : {std::make_pair(std::string("g22"), gama), {"g10", Bytes{0, 1, 0x86, 0xa0}}}) {
        const std::string path = dir + "/" + g.first + ".png";
        write_raw_png(path, {4, 4, 8, 0, 1, false, {{"gAMA", g.second}}}, Bytes(16, 9));
        texkit::ImageSpec theirs;
        oiio_codes(path, &theirs);
        auto r = PngRowReader::open(path);
        EXPECT_TRUE(r->header().has_gama);
        EXPECT_EQ(r->spec().get_string_attribute("oiio:ColorSpace"),
                  theirs.get_string_attribute("oiio:ColorSpace")) << g.first;
        EXPECT_FLOAT_EQ(r->spec().get_float_attribute("oiio:Gamma"),
                        theirs.get_float_attribute("oiio:Gamma")) << g.first;
    }
}

TEST(PngRead, TruncatedFileIsOneErrorNamingIt) {
    const std::string dir = texkit_test::scratch("pngread_truncated");
    const std::string path = texkit_png(dir + "/a.png", 200, 100, 3, texkit::TypeDesc::UINT8, "");
    std::ifstream f(path, std::ios::binary);
    const Bytes b((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    const std::string cut = dir + "/cut.png", stub = dir + "/stub.png";
    std::ofstream(cut, std::ios::binary).write(reinterpret_cast<const char*>(b.data()),
                                               std::streamsize(b.size() / 2));
    std::ofstream(stub, std::ios::binary).write(reinterpret_cast<const char*>(b.data()), 20);
    try {
        spng_codes(cut, 16);
        FAIL() << "a truncated file read without error";
    } catch (const Error& e) {
        EXPECT_EQ(e.subject(), cut);
        EXPECT_EQ(e.message().find('\n'), std::string::npos) << e.message();
    }
    EXPECT_THROW(PngRowReader::open(stub), Error);
    EXPECT_THROW(PngRowReader::open(dir + "/missing.png"), Error);
}

// texkit's own decoding of the plain layouts (io/png/pngfast.h) checks what
// libspng checked: an IDAT's CRC, a scanline's filter type, the adler32.
TEST(PngRead, CorruptImageDataIsOneErrorNamingIt) {
    const std::string dir = texkit_test::scratch("pngread_corrupt");
    const std::string path = texkit_png(dir + "/a.png", 64, 32, 3, texkit::TypeDesc::UINT8, "");
    std::ifstream f(path, std::ios::binary);
    const Bytes b((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    size_t idat = 8;  // the first IDAT's data
    while (std::memcmp(&b[idat + 4], "IDAT", 4) != 0)
        idat += 12 + (size_t(b[idat]) << 24 | size_t(b[idat + 1]) << 16 | size_t(b[idat + 2]) << 8 | b[idat + 3]);
    for (const char* what : {"data", "crc"}) {
        Bytes c = b;
        const std::string bad = dir + "/" + what + ".png";
        const size_t len = size_t(c[idat]) << 24 | size_t(c[idat + 1]) << 16 | size_t(c[idat + 2]) << 8 | c[idat + 3];
        c[std::string(what) == "data" ? idat + 8 + len / 2 : idat + 8 + len] ^= 0x5a;
        std::ofstream(bad, std::ios::binary).write(reinterpret_cast<const char*>(c.data()), std::streamsize(c.size()));
        try {
            spng_codes(bad, 8);
            FAIL() << what << ": a corrupt file read without error";
        } catch (const Error& e) {
            EXPECT_EQ(e.subject(), bad);
            // (A byte of data changed fails the adler32 or the CRC, whichever comes first.)
            EXPECT_TRUE(e.message().find("CRC") != std::string::npos ||
                        e.message().find("adler32") != std::string::npos) << e.message();
            EXPECT_EQ(e.message().find('\n'), std::string::npos) << e.message();
        }
        OIIO::ImageSpec keep;
        auto in = OIIO::ImageInput::open(bad, &keep);
        std::vector<unsigned char> px(64 * 32 * 3);
        EXPECT_FALSE(in && in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, px.data())) << what << ": OpenImageIO reads it";
    }
}

// Sizes whose last fill of the inflated-row buffer (pngfast.cpp: 32 KiB of
// window and a quarter MiB of rows) ends a byte or two before the image
// data: ISA-L has then taken all of its input and still holds the last bytes
// (8192x4096 RGBA is another). The reader took that for a truncated file.
TEST(PngRead, AStreamWhoseLastBytesWaitInTheInflaterIsRead) {
    const std::string dir = texkit_test::scratch("pngread_held");
    struct Size { int w, h, nc; };
    for (const Size& z : {Size{910, 80, 4}, Size{248, 296, 4}, Size{330, 890, 1}}) {
        texkit::ImageSpec spec(z.w, z.h, z.nc, texkit::TypeDesc::UINT8);
        Bytes codes(spec.image_bytes());
        std::mt19937 rng(7);
        for (size_t i = 0; i < codes.size(); ++i)  // a ramp with noise: deflate's codes, not stored blocks
            codes[i] = (unsigned char)((i / size_t(z.nc)) % size_t(z.w) * 200 / size_t(z.w) + rng() % 9);
        const std::string path = dir + "/" + std::to_string(z.w) + ".png";
        write_png(path, path, spec, codes.data());
        expect_same_as_oiio(path);
    }
}

TEST(PngRead, RowsAreReadInOrder) {
    const std::string dir = texkit_test::scratch("pngread_order");
    auto r = PngRowReader::open(texkit_png(dir + "/a.png", 4, 9, 1, texkit::TypeDesc::UINT8, ""));
    Bytes row(4 * 9);
    EXPECT_THROW(r->read_rows(3, 4, row.data()), Error);
    r->read_rows(0, 2, row.data());
    EXPECT_THROW(r->read_rows(0, 2, row.data()), Error);
    r->read_rows(2, 9, row.data());
}

// The differential oracle (differential.h): every PNG variant above, and
// every PNG of the test tree, read by texkit's own codec and by OpenImageIO.
TEST(PngRead, TexkitsCodecReadsEveryPngAsOpenImageIODoes) {
    const std::string dir = texkit_test::scratch("pngread_differential");
    std::vector<std::string> files;
    for (texkit::TypeDesc t : {texkit::TypeDesc::UINT8, texkit::TypeDesc::UINT16})
        for (int nc = 1; nc <= 4; ++nc)
            for (const char* cs : {"sRGB", "linear", "Gamma2.2", ""})
                files.push_back(texkit_png(dir + "/t" + std::to_string(files.size()) + ".png", 31, 17, nc, t, cs));
    Bytes plte;
    for (int i = 0; i < 16; ++i)
        plte.insert(plte.end(), {(unsigned char)(i * 16), (unsigned char)(255 - i * 9), 7});
    Bytes idx = random_bytes(37 * 11, 2);
    for (auto& v : idx)
        v &= 15;
    files.push_back(write_raw_png(dir + "/pal.png", {37, 11, 4, 3, 1, false, {{"PLTE", plte}, {"tRNS", {0, 128}}}}, idx));
    files.push_back(write_raw_png(dir + "/grey2.png", {37, 11, 2, 0, 1, false, {}}, random_bytes(37 * 11, 3)));
    files.push_back(write_raw_png(dir + "/i16.png", {29, 19, 16, 6, 4, true, {}}, random_bytes(29 * 19 * 8, 5)));
    files.push_back(write_raw_png(dir + "/rgbt.png", {9, 5, 8, 2, 3, false, {{"tRNS", {0, 7, 0, 7, 0, 7}}}},
                                  random_bytes(9 * 5 * 3, 4)));
    for (const char* tree : {"/tests", "/samples"})
        for (const auto& e : std::filesystem::recursive_directory_iterator(std::string(TEXKIT_SOURCE_DIR) + tree))
            if (e.is_regular_file() && e.path().extension() == ".png")
                files.push_back(e.path().string());
    int images = 0;
    for (const std::string& f : files)
        images += texkit_test::expect_reads_as_oiio(f, "png");
    EXPECT_GE(images, 40);
}
