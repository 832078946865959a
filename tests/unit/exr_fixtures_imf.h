// OpenEXR files written by OpenEXR's C++ library for test_exrread.cpp: what
// OpenImageIO's writer does not make (header attributes of every type,
// layers, parts with views, rounding up, line orders, windows), and the
// variants texkit's reader declines (RIPMAP levels, deep data, subsampled
// and luminance-chroma channels).
#pragma once

#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfCompressionAttribute.h>
#include <OpenEXR/ImfDoubleAttribute.h>
#include <OpenEXR/ImfFloatVectorAttribute.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfLineOrderAttribute.h>
#include <OpenEXR/ImfDeepFrameBuffer.h>
#include <OpenEXR/ImfDeepScanLineOutputFile.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfMultiPartOutputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfOutputPart.h>
#include <OpenEXR/ImfPartType.h>
#include <OpenEXR/ImfRgbaFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStringVectorAttribute.h>
#include <OpenEXR/ImfTiledOutputFile.h>
#include <OpenEXR/ImfTiledOutputPart.h>

#include <cstring>
#include <random>
#include <string>
#include <vector>

namespace texkit_test {

// Pixels for every channel of h's data window (each its own type), kept
// alive with the frame buffer that points into them.
struct ImfPixels {
    std::vector<std::vector<unsigned char>> planes;
    Imf::FrameBuffer fb;
    ImfPixels(const Imf::Header& h, int w, int ht, int x0, int y0, unsigned seed) {
        std::mt19937 rng(seed);
        for (auto it = h.channels().begin(); it != h.channels().end(); ++it) {
            const size_t bytes = it.channel().type == Imf::HALF ? 2 : 4;
            planes.emplace_back(bytes * size_t(w) * size_t(ht));
            auto& p = planes.back();
            for (size_t i = 0; i < p.size(); i += bytes) {
                const float f = float(rng() % 100000) / 1000.0f - 20.0f;
                if (it.channel().type == Imf::HALF) {
                    const Imath::half v(f);
                    std::memcpy(&p[i], &v, 2);
                } else if (it.channel().type == Imf::FLOAT) {
                    std::memcpy(&p[i], &f, 4);
                } else {
                    const uint32_t u = uint32_t(rng());
                    std::memcpy(&p[i], &u, 4);
                }
            }
            char* base = reinterpret_cast<char*>(p.data()) - (ptrdiff_t(x0) + ptrdiff_t(y0) * w) * ptrdiff_t(bytes);
            fb.insert(it.name(), Imf::Slice(it.channel().type, base, bytes, bytes * size_t(w)));
        }
    }
};

inline void imf_scanline(const std::string& path, const Imf::Header& h, unsigned seed) {
    const Imath::Box2i dw = h.dataWindow();
    const int w = dw.max.x - dw.min.x + 1, ht = dw.max.y - dw.min.y + 1;
    Imf::OutputFile f(path.c_str(), h);
    ImfPixels px(h, w, ht, dw.min.x, dw.min.y, seed);
    f.setFrameBuffer(px.fb);
    f.writePixels(ht);
}

// Every level (both kinds of level for RIPMAP files), new pixels each.
inline void imf_tiled(const std::string& path, const Imf::Header& h, unsigned seed) {
    Imf::TiledOutputFile f(path.c_str(), h);
    for (int ly = 0; ly < f.numYLevels(); ++ly)
        for (int lx = 0; lx < f.numXLevels(); ++lx) {
            if (f.levelMode() != Imf::RIPMAP_LEVELS && lx != ly)
                continue;
            const Imath::Box2i dw = f.dataWindowForLevel(lx, ly);
            ImfPixels px(h, dw.max.x - dw.min.x + 1, dw.max.y - dw.min.y + 1, dw.min.x, dw.min.y, seed + unsigned(lx * 64 + ly));
            f.setFrameBuffer(px.fb);
            f.writeTiles(0, f.numXTiles(lx) - 1, 0, f.numYTiles(ly) - 1, lx, ly);
        }
}

// A header of every attribute type OpenEXR has, with the names
// OpenImageIO renames, skips or reads specially.
inline void add_every_attribute(Imf::Header& h) {
    using namespace Imf;
    const Imath::M44f m44(1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16);
    h.insert("envmap", EnvmapAttribute(ENVMAP_LATLONG));
    h.insert("worldToCamera", M44fAttribute(m44));
    h.insert("worldToNDC", M44fAttribute(m44 * 2.0f));
    h.insert("worldtoscreen", M44fAttribute(m44 * 3.0f));
    h.insert("capDate", StringAttribute("2020:01:02 03:04:05"));
    h.insert("comments", StringAttribute("hello"));
    h.insert("owner", StringAttribute("me"));
    h.insert("xDensity", FloatAttribute(72));
    h.insert("expTime", FloatAttribute(0.5));
    h.insert("aperture", FloatAttribute(2.8f));
    h.insert("wrapmodes", StringAttribute("periodic,clamp"));
    h.insert("texkit:tool", StringAttribute("test_exrread"));
    h.insert("empty", StringAttribute(""));
    h.insert("nul", StringAttribute(std::string("ab\0cd", 5)));
    h.insert("anint", IntAttribute(-3));
    h.insert("adouble", DoubleAttribute(3.25));
    h.insert("m33", M33fAttribute(Imath::M33f(1, 2, 3, 4, 5, 6, 7, 8, 9)));
    h.insert("m33d", M33dAttribute(Imath::M33d(1, 2, 3, 4, 5, 6, 7, 8, 9)));
    h.insert("m44d", M44dAttribute(Imath::M44d(m44)));
    h.insert("v2i", V2iAttribute(Imath::V2i(1, -2)));
    h.insert("v2f", V2fAttribute(Imath::V2f(1.5f, 2)));
    h.insert("v2d", V2dAttribute(Imath::V2d(1, 2.5)));
    h.insert("v3i", V3iAttribute(Imath::V3i(1, 2, 3)));
    h.insert("v3f", V3fAttribute(Imath::V3f(1, 2, 3.5f)));
    h.insert("v3d", V3dAttribute(Imath::V3d(1, 2, 3)));
    h.insert("b2i", Box2iAttribute(Imath::Box2i(Imath::V2i(1, 2), Imath::V2i(3, 4))));
    h.insert("b2f", Box2fAttribute(Imath::Box2f(Imath::V2f(1, 2), Imath::V2f(3, 4))));
    h.insert("sv", StringVectorAttribute({"a", "bc", ""}));
    h.insert("fv", FloatVectorAttribute({1.5f, 2.5f}));
    h.insert("rat", RationalAttribute(Rational(24000, 1001)));
    h.insert("bigrat", RationalAttribute(Rational(6, 4294967294u)));
    h.insert("oddrat", RationalAttribute(Rational(7, 4294967295u)));
    h.insert("timeCode", TimeCodeAttribute(TimeCode(1, 2, 3, 4)));
    h.insert("tc2", TimeCodeAttribute(TimeCode(5, 6, 7, 8)));
    h.insert("keyCode", KeyCodeAttribute(KeyCode(1, 2, 3, 4, 5, 4, 64)));
    addChromaticities(h, Chromaticities());
    h.insert("dwaCompressionLevel", FloatAttribute(45));
    h.insert("maxSamplesPerPixel", IntAttribute(5));
    h.insert("cameraTransform", M44fAttribute(m44));
    h.insert("openexr:lineOrder", StringAttribute("skipped"));
    h.insert("myorder", LineOrderAttribute(DECREASING_Y));
    h.insert("mycomp", CompressionAttribute(PIZ_COMPRESSION));
    h.insert("oiio:SHA-1", StringAttribute("abc"));
    h.insert("oiio::ConstantColor", StringAttribute("1"));
    h.insert("name", StringAttribute("solo"));
    h.insert("adoptedNeutral", V2fAttribute(Imath::V2f(0.3f, 0.3f)));
    h.insert("utcOffset", FloatAttribute(3600));
    h.insert("multiView", StringVectorAttribute({"left", "right"}));
    h.insert("textureformat", StringAttribute("Shadow"));
}

inline Imf::Header imf_header(int w, int h, const std::vector<std::pair<const char*, Imf::PixelType>>& ch,
                              Imf::Compression comp) {
    Imf::Header hd(w, h);
    hd.compression() = comp;
    for (const auto& [name, type] : ch)
        hd.channels().insert(name, Imf::Channel(type));
    return hd;
}

// Attributes of every type, layers and their order, parts with views,
// rounding up, line orders, cube faces, windows.
inline std::vector<std::string> imf_written_set(const std::string& dir) {
    using namespace Imf;
    std::vector<std::string> files;
    auto path = [&](const char* n) { return files.emplace_back(dir + "/" + n + ".exr"); };
    Header a = imf_header(7, 5, {{"Z", FLOAT}, {"A", HALF}, {"B", HALF}, {"G", HALF}, {"R", HALF}, {"diffuse.R", HALF},
                                 {"diffuse.A", HALF}, {"X", HALF}, {"Y", HALF}, {"foo", UINT}, {"alpha", HALF}},
                          ZIP_COMPRESSION);
    add_every_attribute(a);
    a.lineOrder() = DECREASING_Y;
    imf_scanline(path("attributes"), a, 1);
    Header l = imf_header(9, 4, {{"diffuse.A", FLOAT}, {"x", FLOAT}, {"y", HALF}, {"B", HALF}, {"real", HALF},
                                 {"AR", HALF}, {"Depth", UINT}, {"l.Z", FLOAT}, {"a.b.c", HALF}, {"n.X", HALF},
                                 {"n.Z", HALF}, {"Red", HALF}, {"green", HALF}},
                          PIZ_COMPRESSION);
    imf_scanline(path("layers"), l, 2);
    Header t = imf_header(37, 21, {{"R", HALF}, {"G", HALF}, {"B", HALF}}, ZIPS_COMPRESSION);
    t.setTileDescription(TileDescription(8, 4, MIPMAP_LEVELS, ROUND_UP));
    t.lineOrder() = RANDOM_Y;
    imf_tiled(path("round_up"), t, 3);
    Header c = imf_header(8, 48, {{"R", FLOAT}, {"Y", UINT}}, RLE_COMPRESSION);
    c.setTileDescription(TileDescription(4, 4, MIPMAP_LEVELS, ROUND_DOWN));
    c.insert("envmap", EnvmapAttribute(ENVMAP_CUBE));
    imf_tiled(path("cube_mip"), c, 4);
    Header w = imf_header(10, 10, {{"G", FLOAT}, {"B", FLOAT}}, PXR24_COMPRESSION);
    w.displayWindow() = Imath::Box2i(Imath::V2i(0, 0), Imath::V2i(9, 9));
    w.dataWindow() = Imath::Box2i(Imath::V2i(-3, 2), Imath::V2i(4, 35));
    imf_scanline(path("windows"), w, 5);
    Header tw = w;
    tw.setTileDescription(TileDescription(3, 5, MIPMAP_LEVELS, ROUND_DOWN));
    tw.compression() = B44A_COMPRESSION;
    imf_tiled(path("tiled_windows"), tw, 6);
    std::vector<Header> parts;
    for (int p = 0; p < 3; ++p) {
        parts.push_back(imf_header(5, 4, {{p == 0 ? "R" : "Y", p == 2 ? FLOAT : HALF}},
                                   p == 1 ? PIZ_COMPRESSION : ZIP_COMPRESSION));
        parts.back().dataWindow() = p == 2 ? Imath::Box2i(Imath::V2i(-2, 3), Imath::V2i(4, 9))
                                           : Imath::Box2i(Imath::V2i(0, 0), Imath::V2i(4 + p, 3));
        parts.back().setName("part" + std::to_string(p));
        parts.back().setType(SCANLINEIMAGE);
        if (p == 1)
            parts.back().setView("left");
    }
    {
        MultiPartOutputFile f(path("views").c_str(), parts.data(), int(parts.size()));
        for (int p = 0; p < 3; ++p) {
            const Imath::Box2i dw = parts[size_t(p)].dataWindow();
            const int pw = dw.max.x - dw.min.x + 1, ph = dw.max.y - dw.min.y + 1;
            ImfPixels px(parts[size_t(p)], pw, ph, dw.min.x, dw.min.y, unsigned(7 + p));
            OutputPart op(f, p);
            op.setFrameBuffer(px.fb);
            op.writePixels(ph);
        }
    }
    return files;
}

// What texkit's reader leaves to OpenImageIO: RIPMAP levels first, then
// deep data, subsampled channels and a luminance-chroma image.
inline std::vector<std::string> declined_set(const std::string& dir) {
    using namespace Imf;
    std::vector<std::string> files;
    Header r = imf_header(13, 7, {{"R", HALF}, {"Y", UINT}}, ZIP_COMPRESSION);
    r.setTileDescription(TileDescription(4, 4, RIPMAP_LEVELS, ROUND_DOWN));
    imf_tiled(files.emplace_back(dir + "/ripmap.exr"), r, 1);
    {
        Header d = imf_header(6, 4, {{"Z", FLOAT}}, ZIPS_COMPRESSION);
        d.setType(DEEPSCANLINE);
        DeepScanLineOutputFile f(files.emplace_back(dir + "/deep.exr").c_str(), d);
        std::vector<unsigned> counts(24, 1);
        std::vector<float> z(24, 2.0f);
        std::vector<float*> zp(24);
        for (size_t i = 0; i < 24; ++i)
            zp[i] = &z[i];
        DeepFrameBuffer fb;
        fb.insertSampleCountSlice(Slice(UINT, reinterpret_cast<char*>(counts.data()), 4, 24));
        fb.insert("Z", DeepSlice(FLOAT, reinterpret_cast<char*>(zp.data()), sizeof(float*), 6 * sizeof(float*), 4));
        f.setFrameBuffer(fb);
        f.writePixels(4);
    }
    Header v = imf_header(4, 3, {{"R", HALF}}, ZIP_COMPRESSION);
    v.insert("version", IntAttribute(7));  // names the core reserves
    v.insert("chunkCount", IntAttribute(7));
    imf_scanline(files.emplace_back(dir + "/reserved_names.exr"), v, 2);
    Header s = imf_header(8, 6, {{"R", HALF}}, NO_COMPRESSION);
    s.channels().insert("S", Channel(HALF, 2, 2));
    {
        OutputFile f(files.emplace_back(dir + "/subsampled.exr").c_str(), s);
        std::vector<Imath::half> a(48), b(12);
        FrameBuffer fb;
        fb.insert("R", Slice(HALF, reinterpret_cast<char*>(a.data()), 2, 16));
        fb.insert("S", Slice(HALF, reinterpret_cast<char*>(b.data()), 2, 8, 2, 2));
        f.setFrameBuffer(fb);
        f.writePixels(6);
    }
    {
        RgbaOutputFile f(files.emplace_back(dir + "/luminance_chroma.exr").c_str(), 8, 6, WRITE_YCA);
        std::vector<Rgba> px(48, Rgba(0.5f, 0.25f, 0.125f, 1.0f));
        f.setFrameBuffer(px.data(), 1, 8);
        f.writePixels(6);
    }
    return files;
}

}  // namespace texkit_test
