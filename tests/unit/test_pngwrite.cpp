#include "helpers.h"
#include "texkit/core/error.h"
#include "texkit/io/pngwrite.h"

#include <OpenImageIO/imageio.h>
#include "texkit/io/oiioconvert.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <random>
#include <utility>

using namespace texkit;

namespace {

using Bytes = std::vector<unsigned char>;

uint32_t be32(const unsigned char* p) {
    return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | p[3];
}

struct Chunk {
    std::string type;
    Bytes data;
};

// The chunks of a PNG file, each checked against its CRC.
std::vector<Chunk> read_chunks(const std::string& path) {
    const Bytes b = texkit_test::file_octets(path);
    std::vector<Chunk> chunks;
    EXPECT_GE(b.size(), 8u) << path;
    size_t p = 8;
    while (p + 12 <= b.size()) {
        const uint32_t n = be32(&b[p]);
        EXPECT_LE(p + 12 + n, b.size()) << path;
        if (p + 12 + n > b.size())
            break;
        Chunk c{std::string(b.begin() + long(p) + 4, b.begin() + long(p) + 8),
                Bytes(b.begin() + long(p) + 8, b.begin() + long(p) + 8 + n)};
        EXPECT_EQ(be32(&b[p + 8 + n]), uint32_t(crc32(0L, &b[p + 4], uInt(n + 4))))
            << path << ": bad CRC in " << c.type;
        chunks.push_back(std::move(c));
        p += 12 + n;
    }
    EXPECT_EQ(p, b.size()) << path;
    return chunks;
}

// The chunks other than IDAT, in order.
std::vector<Chunk> header_chunks(const std::string& path) {
    std::vector<Chunk> out;
    for (auto& c : read_chunks(path))
        if (c.type != "IDAT")
            out.push_back(c);
    return out;
}

// The IDAT data inflated: the filtered rows (zlib checks the adler32).
Bytes filtered_stream(const std::string& path, size_t expected) {
    Bytes z;
    for (auto& c : read_chunks(path))
        if (c.type == "IDAT")
            z.insert(z.end(), c.data.begin(), c.data.end());
    Bytes out(expected + 1);
    uLongf n = uLongf(out.size());
    EXPECT_EQ(uncompress(out.data(), &n, z.data(), uLong(z.size())), Z_OK) << path;
    out.resize(n);
    return out;
}

texkit::ImageSpec png_spec(int w, int h, int nc, texkit::TypeDesc t) {
    texkit::ImageSpec spec(w, h, nc, t);
    if (nc == 2 || nc == 4) {
        spec.alpha_channel = nc - 1;
        spec.attribute("oiio:UnassociatedAlpha", 1);  // the codes are PNG's own
    }
    return spec;
}

void write_with_oiio(const std::string& path, const texkit::ImageSpec& spec, const void* codes) {
    auto out = OIIO::ImageOutput::create(path);
    ASSERT_TRUE(out);
    ASSERT_TRUE(out->open(path, texkit::to_oiio(spec))) << out->geterror();
    ASSERT_TRUE(out->write_image(texkit::to_oiio(spec.format), codes)) << out->geterror();
    ASSERT_TRUE(out->close()) << out->geterror();
}

// Codes with smooth parts, edges and noise, so that every filter wins some
// rows; bytes, whatever the type.
Bytes test_codes(const texkit::ImageSpec& spec, unsigned seed) {
    Bytes b(spec.image_bytes());
    std::mt19937 rng(seed);
    const size_t row = spec.scanline_bytes();
    for (int y = 0; y < spec.height; ++y)
        for (size_t i = 0; i < row; ++i) {
            unsigned v;
            switch ((y / 3 + int(i / 40)) % 4) {
            case 0: v = unsigned(i * 3 + size_t(y)); break;                   // ramps
            case 1: v = rng() & 0xff; break;                                  // noise
            case 2: v = unsigned(128 + 60 * std::sin(0.05 * double(i + size_t(y)))); break;
            default: v = (i / 17 + size_t(y) / 5) % 2 ? 200 : 30; break;      // edges
            }
            b[size_t(y) * row + i] = (unsigned char)v;
        }
    return b;
}

// A photo-like RGB8 image: smooth fBm shapes, hard edges, sensor noise.
Bytes photo_like(int w, int h) {
    std::mt19937 rng(7);
    std::normal_distribution<float> noise(0.0f, 1.5f);
    Bytes b(size_t(w) * size_t(h) * 3);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 3; ++c) {
                double v = 0, amp = 60, f = 0.01;
                for (int o = 0; o < 5; ++o, amp *= 0.5, f *= 2.1)
                    v += amp * std::sin(f * x + 1.3 * c + o) * std::cos(f * 0.8 * y - 0.7 * c + 2 * o);
                if ((x - w / 3) * (x - w / 3) + (y - h / 2) * (y - h / 2) < h * h / 16)
                    v += 50;  // a disc with a hard edge
                v += 110 + 20 * c + noise(rng);
                b[(size_t(y) * size_t(w) + size_t(x)) * 3 + size_t(c)] =
                    (unsigned char)std::clamp(std::lround(v), 0L, 255L);
            }
    return b;
}

std::string mine(const std::string& dir, const std::string& name, const texkit::ImageSpec& spec,
                 const Bytes& codes, PngWriteOptions opts = {}) {
    const std::string path = dir + "/" + name;
    write_png(path, path, spec, codes.data(), opts);
    return path;
}

struct Case {
    int w, h, nc;
    texkit::TypeDesc type;
};

// Every channel count and depth; a single pixel, one row, one column, an
// image smaller than a band, and several bands.
std::vector<Case> cases() {
    std::vector<Case> v;
    for (texkit::TypeDesc t : {texkit::TypeDesc::UINT8, texkit::TypeDesc::UINT16})
        for (int nc = 1; nc <= 4; ++nc)
            for (auto wh : {std::pair<int, int>{1, 1}, {37, 1}, {1, 29}, {13, 9}, {301, 67}})
                v.push_back({wh.first, wh.second, nc, t});
    return v;
}

std::string describe(const Case& c) {
    return std::to_string(c.w) + "x" + std::to_string(c.h) + "x" + std::to_string(c.nc) + " " +
           c.type.c_str();
}

}  // namespace

TEST(PngWrite, FilteredRowsAreThoseOfLibpng) {
    const std::string dir = texkit_test::scratch("pngwrite_filters");
    for (const Case& c : cases()) {
        const texkit::ImageSpec spec = png_spec(c.w, c.h, c.nc, c.type);
        const Bytes codes = test_codes(spec, unsigned(c.w * 7 + c.nc));
        write_with_oiio(dir + "/oiio.png", spec, codes.data());
        PngWriteOptions small_bands;
        small_bands.band_rows = 4;  // many bands, each with a dictionary
        mine(dir, "ours.png", spec, codes, small_bands);
        const size_t n = spec.image_bytes() + size_t(c.h);
        EXPECT_EQ(filtered_stream(dir + "/ours.png", n), filtered_stream(dir + "/oiio.png", n))
            << describe(c);
    }
}

TEST(PngWrite, OpenImageIOReadsBackTheCodes) {
    const std::string dir = texkit_test::scratch("pngwrite_readback");
    for (const Case& c : cases()) {
        const texkit::ImageSpec spec = png_spec(c.w, c.h, c.nc, c.type);
        const Bytes codes = test_codes(spec, unsigned(c.h * 5 + c.nc));
        for (int band_rows : {0, 1, 5}) {
            PngWriteOptions opts;
            opts.band_rows = band_rows;
            const std::string path = mine(dir, "a.png", spec, codes, opts);
            OIIO::ImageSpec keep;  // PNG's own unassociated codes, as written
            keep.attribute("oiio:UnassociatedAlpha", 1);
            auto in = OIIO::ImageInput::open(path, &keep);
            ASSERT_TRUE(in) << describe(c) << ": " << OIIO::geterror();
            EXPECT_EQ(in->spec().width, c.w);
            EXPECT_EQ(in->spec().height, c.h);
            EXPECT_EQ(in->spec().nchannels, c.nc);
            EXPECT_EQ(texkit::from_oiio(in->spec().format), c.type);
            Bytes back(spec.image_bytes());
            ASSERT_TRUE(in->read_image(0, 0, 0, c.nc, texkit::to_oiio(c.type), back.data())) << in->geterror();
            EXPECT_EQ(back, codes) << describe(c) << ", bands of " << band_rows;
        }
    }
}

TEST(PngWrite, SameBytesWhateverTheThreadCount) {
    const std::string dir = texkit_test::scratch("pngwrite_threads");
    // 150 bands of two rows: several batches at every thread count.
    const texkit::ImageSpec spec = png_spec(211, 300, 4, texkit::TypeDesc::UINT8);
    const Bytes codes = test_codes(spec, 3);
    PngWriteOptions opts;
    opts.band_rows = 2;
    opts.threads = 1;
    const Bytes one = texkit_test::file_octets(mine(dir, "t1.png", spec, codes, opts));
    for (int threads : {2, 7, 0}) {
        opts.threads = threads;
        EXPECT_EQ(texkit_test::file_octets(mine(dir, "tn.png", spec, codes, opts)), one) << threads << " threads";
    }
}

TEST(PngWrite, RowsGivenInAnyCountGiveTheSameBytes) {
    const std::string dir = texkit_test::scratch("pngwrite_calls");
    const texkit::ImageSpec spec = png_spec(97, 250, 3, texkit::TypeDesc::UINT16);
    const Bytes codes = test_codes(spec, 4);
    PngWriteOptions opts;
    opts.band_rows = 3;
    const Bytes whole = texkit_test::file_octets(mine(dir, "whole.png", spec, codes, opts));
    const std::string path = dir + "/parts.png";
    PngWriter w(path, path, spec, opts);
    int y = 0;
    for (int n : {1, 7, 13, 2, 100, 40}) {
        w.write_rows(n, codes.data() + size_t(y) * spec.scanline_bytes());
        y += n;
    }
    w.write_rows(spec.height - y, codes.data() + size_t(y) * spec.scanline_bytes());
    w.finish();
    EXPECT_EQ(texkit_test::file_octets(path), whole);
}

TEST(PngWrite, HeaderChunksAreThoseOfOpenImageIO) {
    const std::string dir = texkit_test::scratch("pngwrite_header");
    std::vector<std::vector<std::pair<std::string, std::string>>> sets = {
        {{"texkit:tool", "bumpnormal"}, {"DateTime", "2000:01:01 00:00:00"},
         {"textureformat", "Plain Texture"}, {"wrapmodes", "periodic,periodic"},
         {"oiio:ColorSpace", "raw"}, {"compression", "zip"}},
        {{"oiio:ColorSpace", "sRGB"}, {"Software", "texkit"}, {"ImageDescription", "a\nb"}},
        {{"oiio:ColorSpace", "linear"}, {"Artist", "me"}, {"DocumentName", "doc"}},
        {{"oiio:ColorSpace", "Gamma2.2"}, {"DateTime", "not a date"}, {"  odd   key  ", "x"}},
        {{"oiio:ColorSpace", "GammaCorrected1.8"}, {"DateTime", "2024:13:01 00:00:00"}},
        {{"oiio:ColorSpace", "Gammafoo"}, {"description", ""}, {"name", "n"}},
        {{"oiio:ColorSpace", "lin_srgb"}, {std::string(100, 'k'), "long keyword"}},
    };
    const Bytes codes(5 * 3 * 3, 77);
    for (size_t i = 0; i < sets.size(); ++i) {
        texkit::ImageSpec spec = png_spec(5, 3, 3, texkit::TypeDesc::UINT8);
        for (const auto& kv : sets[i])
            spec.attribute(kv.first, kv.second);
        spec.attribute("someint", 3);   // not strings: written by neither
        spec.attribute("somefloat", 0.5f);
        ASSERT_TRUE(png_spec_supported(spec)) << i;
        write_with_oiio(dir + "/oiio.png", spec, codes.data());
        mine(dir, "ours.png", spec, codes);
        const auto a = header_chunks(dir + "/oiio.png"), b = header_chunks(dir + "/ours.png");
        ASSERT_EQ(a.size(), b.size()) << "attribute set " << i;
        for (size_t k = 0; k < a.size(); ++k) {
            EXPECT_EQ(a[k].type, b[k].type) << "attribute set " << i << ", chunk " << k;
            EXPECT_EQ(a[k].data, b[k].data) << "attribute set " << i << ", " << a[k].type;
        }
    }
}

TEST(PngWrite, RefusesWhatItDoesNotReproduce) {
    texkit::ImageSpec spec = png_spec(4, 4, 3, texkit::TypeDesc::UINT8);
    EXPECT_TRUE(png_spec_supported(spec));
    spec.attribute("XResolution", 72.0f);
    EXPECT_FALSE(png_spec_supported(spec));
    EXPECT_FALSE(png_spec_supported(png_spec(4, 4, 5, texkit::TypeDesc::UINT8)));
    EXPECT_FALSE(png_spec_supported(png_spec(4, 4, 3, texkit::TypeDesc::FLOAT)));
    texkit::ImageSpec bad = png_spec(4, 4, 3, texkit::TypeDesc::UINT8);
    bad.attribute("   ", "a keyword libpng refuses");
    EXPECT_FALSE(png_spec_supported(bad));
}

TEST(PngWrite, PhotoLikeImageWithinTwoPercentOfOpenImageIO) {
    const std::string dir = texkit_test::scratch("pngwrite_size");
    const texkit::ImageSpec spec = png_spec(1024, 768, 3, texkit::TypeDesc::UINT8);
    const Bytes codes = photo_like(spec.width, spec.height);
    write_with_oiio(dir + "/oiio.png", spec, codes.data());
    const size_t theirs = texkit_test::file_octets(dir + "/oiio.png").size();
    const size_t ours = texkit_test::file_octets(mine(dir, "ours.png", spec, codes)).size();
    EXPECT_LE(double(ours), 1.02 * double(theirs)) << ours << " bytes against " << theirs;
    // Not a trivially compressible image: the test means something.
    EXPECT_GT(double(theirs), 0.2 * double(spec.image_bytes()));
}

TEST(PngWrite, FullDiskIsOneErrorNamingTheFile) {
    if (!std::ifstream("/dev/full"))
        GTEST_SKIP() << "no /dev/full";
    const texkit::ImageSpec spec = png_spec(300, 200, 3, texkit::TypeDesc::UINT8);
    const Bytes codes = test_codes(spec, 5);
    try {
        write_png("/dev/full", "out/final.png", spec, codes.data());
        FAIL() << "writing to a full disk did not throw";
    } catch (const Error& e) {
        EXPECT_EQ(e.subject(), "out/final.png");
        EXPECT_EQ(e.message().find('\n'), std::string::npos) << e.message();
        EXPECT_NE(std::string(e.what()).find("No space"), std::string::npos) << e.message();
    }
}

TEST(PngWrite, TooFewRowsIsAnError) {
    const std::string dir = texkit_test::scratch("pngwrite_short");
    const texkit::ImageSpec spec = png_spec(8, 8, 1, texkit::TypeDesc::UINT8);
    const Bytes codes(64, 1);
    PngWriter w(dir + "/a.png", "final.png", spec);
    w.write_rows(5, codes.data());
    EXPECT_THROW(w.finish(), Error);
    EXPECT_THROW(w.write_rows(4, codes.data()), Error);  // more than the image holds
}
