// The OpenEXR files test_exrread.cpp reads both ways: written here by
// OpenImageIO (its writer is what texkit's files came from before issue 20),
// by OpenEXR's C++ library (header attributes of every type, layers, parts
// with views, rounding modes, line orders), by texkit's own writers, and
// damaged copies of them.
#pragma once

#include "exr_fixtures_imf.h"
#include "helpers.h"
#include "texkit/imaging/color.h"
#include "texkit/io/imageio.h"
#include "texkit/io/oiioconvert.h"
#include "texkit/ops/spheremap.h"

#include <Imath/ImathMatrix.h>
#include <OpenImageIO/imageio.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace texkit_test {

// n values for the pixels: mostly in [0, 1), with the hard cases among
// them (NaN, infinities, -0, denormals, beyond half's range, negative).
inline std::vector<float> exr_test_values(size_t n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    const float special[] = {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                             -std::numeric_limits<float>::infinity(), -0.0f, 1e-7f, 7e4f, -3.5f, 65504.0f, 1.0f};
    std::vector<float> v(n);
    for (size_t i = 0; i < n; ++i)
        v[i] = rng() % 17 == 0 ? special[rng() % std::size(special)] : u(rng);
    return v;
}

// Writes the specs as parts of one file; levels[i] MIP levels in part i
// (each half the last, at least 1). False if OpenImageIO refuses.
inline bool write_oiio_exr(const std::string& path, std::vector<OIIO::ImageSpec> parts,
                           const std::vector<int>& levels, unsigned seed) {
    for (size_t p = 0; p < parts.size(); ++p)
        if (levels[p] > 1) {  // (OpenImageIO stores levels only for a texture)
            parts[p].attribute("openexr:levelmode", 1);  // MIPMAP_LEVELS
            if (parts[p].get_string_attribute("textureformat").empty())
                parts[p].attribute("textureformat", "Plain Texture");
        }
    auto out = OIIO::ImageOutput::create(path);
    const bool one = parts.size() == 1;
    if (!out || !(one ? out->open(path, parts[0]) : out->open(path, int(parts.size()), parts.data())))
        return false;
    for (size_t p = 0; p < parts.size(); ++p) {
        OIIO::ImageSpec s = parts[p];
        const int up = s.get_int_attribute("openexr:roundingmode");
        for (int m = 0; m < levels[p]; ++m) {
            if (m > 0) {
                s.width = std::max(1, (s.width + up) / 2);
                s.height = std::max(1, (s.height + up) / 2);
                s.full_width = s.width;
                s.full_height = s.height;
            }
            const auto mode = m > 0 ? OIIO::ImageOutput::AppendMIPLevel
                                    : p > 0 ? OIIO::ImageOutput::AppendSubimage : OIIO::ImageOutput::Create;
            if ((p > 0 || m > 0) && !out->open(path, s, mode)) {
                ADD_FAILURE() << path << ": " << out->geterror();
                return false;
            }
            const std::vector<float> px = exr_test_values(s.image_pixels() * size_t(s.nchannels), seed + unsigned(p * 16 + m));
            if (!out->write_image(OIIO::TypeFloat, px.data()))
                return false;
        }
    }
    return out->close();
}

inline int mip_levels(int w, int h) {
    int n = 1;
    for (int s = std::max(w, h); s > 1; s /= 2)
        ++n;
    return n;
}

// The channel sets of the generated files.
inline const std::vector<std::vector<std::string>>& exr_channel_sets() {
    static const std::vector<std::vector<std::string>> sets = {
        {"Y"},
        {"R", "G", "B"},
        {"R", "G", "B", "A"},
        {"Z"},
        {"Y", "A"},
        {"b0_h", "b1_dhds", "b2_dhdt", "b3_dhds2", "b4_dhdt2", "b5_dh2dsdt"},
        {"A", "B", "G", "R", "Z", "diffuse.R", "diffuse.G", "spec.A", "X", "Y"},
        {"foo", "bar", "baz", "qux", "quux", "corge", "grault"},
        {"R", "G", "B", "A", "Z", "N.X", "N.Y", "N.Z"},
    };
    return sets;
}

// One part: a channel set, pixel types (0 half, 1 float, 2 uint, 3 mixed),
// compression, layout (0 scanlines, 1 tiles, 2 tiled MIP levels), size and
// data window.
inline OIIO::ImageSpec exr_part_spec(int set, int type, const std::string& comp, int layout, int w, int h,
                                     bool window) {
    const std::vector<std::string>& names = exr_channel_sets()[size_t(set)];
    static const OIIO::TypeDesc kTypes[] = {OIIO::TypeHalf, OIIO::TypeFloat, OIIO::TypeUInt};
    OIIO::ImageSpec s(w, h, int(names.size()), type < 3 ? kTypes[type] : OIIO::TypeHalf);
    s.channelnames = names;
    s.alpha_channel = -1;
    if (type == 3)
        for (size_t c = 0; c < names.size(); ++c)
            s.channelformats.push_back(kTypes[c % 3]);
    if (layout > 0) {
        s.tile_width = 16 >> (w % 2);
        s.tile_height = 16;
    }
    if (window && layout != 2) {
        s.x = -5;
        s.y = 7;
        s.full_x = -2;
        s.full_y = 3;
        s.full_width = w + 9;
        s.full_height = h + 1;
    }
    s.attribute("compression", comp);
    s.attribute("texkit:case", "set" + std::to_string(set) + " type" + std::to_string(type) + " " + comp);
    return s;
}

inline const std::vector<std::string>& exr_compressions() {
    static const std::vector<std::string> c = {"none", "rle", "zip", "zips", "piz",
                                               "pxr24", "b44", "b44a", "dwaa", "dwab"};
    return c;
}

// Every compression x layout x channel set, the types, sizes and windows
// turning through theirs.
inline std::vector<std::string> oiio_written_set(const std::string& dir) {
    static const int kSizes[][2] = {{37, 23}, {1, 1}, {64, 1}, {1, 50}, {130, 67}, {16, 16}, {33, 65}};
    std::vector<std::string> files;
    int i = 0;
    for (const std::string& comp : exr_compressions())
        for (int layout = 0; layout < 3; ++layout)
            for (int set = 0; set < int(exr_channel_sets().size()); ++set, ++i) {
                const int w = kSizes[i % 7][0], h = kSizes[i % 7][1];
                const OIIO::ImageSpec s = exr_part_spec(set, i % 4, comp, layout, w, h, i % 3 == 0);
                const std::string path = dir + "/g" + std::to_string(i) + ".exr";
                EXPECT_TRUE(write_oiio_exr(path, {s}, {layout == 2 ? mip_levels(w, h) : 1}, unsigned(i)))
                    << path << ": " << OIIO::geterror();
                files.push_back(path);
            }
    return files;
}

inline OIIO::ImageSpec shadow_face(int f, int n) {
    OIIO::ImageSpec s(n, n, 1, OIIO::TypeFloat);
    s.channelnames = {"Z"};
    const Imath::M44f cam(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, float(f), 2, 3, 1);
    const Imath::M44f scr(2, 0, 0, 0, 0, 2, 0, 0, 0, 0, -1, -1, 0, 0, float(-f), 0);
    s.attribute("worldtocamera", OIIO::TypeMatrix, &cam);
    s.attribute("worldtoscreen", OIIO::TypeMatrix, &scr);
    s.attribute("textureformat", "Shadow");
    s.attribute("texkit:shadow", "depth");
    s.attribute("texkit:light", "light" + std::to_string(f));
    s.attribute("oiio:subimagename", "face" + std::to_string(f));
    s.attribute("compression", "zip");
    return s;
}

// Parts: a point light's six shadow faces, parts of different layouts,
// types and compressions in one file, lat-long and cube face maps.
inline std::vector<std::string> oiio_written_parts(const std::string& dir) {
    std::filesystem::create_directories(dir);
    std::vector<std::string> files;
    auto add = [&](const std::string& name, const std::vector<OIIO::ImageSpec>& parts, const std::vector<int>& levels) {
        const std::string path = dir + "/" + name + ".exr";
        EXPECT_TRUE(write_oiio_exr(path, parts, levels, unsigned(files.size() + 100))) << path << ": " << OIIO::geterror();
        files.push_back(path);
    };
    std::vector<OIIO::ImageSpec> faces;
    for (int f = 0; f < 6; ++f)
        faces.push_back(shadow_face(f, 24));
    add("point_shadow", faces, std::vector<int>(6, 1));
    add("mixed_parts", {exr_part_spec(2, 0, "zip", 1, 40, 30, false), exr_part_spec(6, 3, "piz", 1, 40, 30, false),
                        exr_part_spec(3, 1, "none", 1, 40, 30, false), exr_part_spec(5, 2, "rle", 1, 40, 30, false),
                        exr_part_spec(8, 0, "pxr24", 1, 40, 30, false)},
        {1, 1, 1, 1, 1});
    add("two_rgba", {exr_part_spec(2, 1, "dwaa", 0, 17, 9, false), exr_part_spec(2, 0, "b44", 0, 17, 9, false)}, {1, 1});
    OIIO::ImageSpec latlong = exr_part_spec(1, 0, "zip", 1, 64, 32, false);
    latlong.attribute("textureformat", "LatLong Environment");
    latlong.attribute("wrapmodes", "periodic,clamp");
    add("latlong", {latlong}, {mip_levels(64, 32)});
    OIIO::ImageSpec cube = exr_part_spec(2, 0, "zip", 1, 16, 96, false);
    cube.attribute("textureformat", "CubeFace Environment");
    add("cube", {cube}, {mip_levels(16, 96)});
    OIIO::ImageSpec flatcube = exr_part_spec(1, 1, "zips", 0, 8, 48, false);
    flatcube.attribute("textureformat", "CubeFace Environment");
    add("cube_flat", {flatcube}, {1});
    OIIO::ImageSpec tx = exr_part_spec(2, 0, "zip", 2, 100, 70, false);
    tx.attribute("textureformat", "Plain Texture");
    tx.attribute("wrapmodes", "black,mirror");
    tx.attribute("ImageDescription", "a description\nof two lines");
    tx.attribute("DateTime", "2024:01:02 03:04:05");
    tx.attribute("Software", "OpenImageIO 2.4.7");
    tx.attribute("oiio:SHA-1", "0123");
    tx.attribute("openexr:roundingmode", 1);
    add("texture_round_up", {tx}, {8});
    return files;
}

// texkit's writers: write_texture pyramids, write_flat, six data
// subimages, and spheremap's lat-long and cube maps.
inline std::vector<std::string> texkit_written_set(const std::string& dir) {
    using namespace texkit;
    ColorConfig config;
    std::vector<std::string> files;
    std::vector<Image> levels{noise_image(70, 45, 4, 3)};
    levels[0].alpha_channel = 3;
    while (levels.back().width > 1 || levels.back().height > 1)
        levels.push_back(noise_image(std::max(1, levels.back().width / 2), std::max(1, levels.back().height / 2), 4,
                                     unsigned(levels.size())));
    for (TypeDesc t : {TypeHalf, TypeFloat})
        for (const char* comp : {"zip", "zips", "none", "piz"}) {
            TextureWriteOptions o;
            o.type = t;
            o.tile_w = o.tile_h = 32;
            o.compression = comp;
            o.attributes.attribute("textureformat", "Plain Texture");
            o.attributes.attribute("wrapmodes", "periodic,clamp");
            o.attributes.attribute("texkit:tool", "test_exrread");
            files.push_back(dir + "/tx_" + t.c_str() + "_" + comp + ".exr");
            write_texture(files.back(), files.back(), levels, config, o);
            ParamValueList attrs;
            attrs.attribute("texkit:filter", "kaiser");
            files.push_back(dir + "/flat_" + t.c_str() + "_" + comp + ".exr");
            write_flat(files.back(), files.back(), levels[0], config, t, "", true, attrs);
        }
    std::vector<Image> faces;
    std::vector<const Image*> ptrs;
    std::vector<ParamValueList> attrs(6);
    for (int f = 0; f < 6; ++f) {
        faces.push_back(noise_image(20, 20, 1, unsigned(f + 9)));
        faces.back().channelnames = {"Z"};
        const Imath::M44f m(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, float(f), 0, 0, 1);
        attrs[size_t(f)].attribute("worldtocamera", TypeMatrix, &m);
        attrs[size_t(f)].attribute("worldtoscreen", TypeMatrix, &m);
        attrs[size_t(f)].attribute("textureformat", "Shadow");
    }
    for (const Image& f : faces)
        ptrs.push_back(&f);
    files.push_back(dir + "/faces.exr");
    write_data_subimages(files.back(), files.back(), ptrs, attrs, TypeFloat);
    const std::string sky = dir + "/sky_latlong.exr";
    write_flat(sky, sky, smooth_latlong(64, 32), config, TypeHalf, "", false);
    for (EnvLayout layout : {EnvLayout::LatLong, EnvLayout::Cube}) {
        SpheremapOptions o;
        o.input = sky;
        o.layout = layout;
        o.size = 16;
        o.output = dir + (layout == EnvLayout::Cube ? "/cube.exr" : "/latlong.exr");
        run_spheremap(o, Log("spheremap", true, false));
        files.push_back(o.output);
    }
    files.push_back(sky);
    return files;
}

inline void put_bytes(const std::string& path, const std::vector<unsigned char>& b, size_t n) {
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(b.data()), std::streamsize(n));
}

// Copies of each file cut short at 8 places, and with one byte changed at
// 16 (the header's and the offsets' bytes more often than the pixels').
inline std::vector<std::string> damaged_set(const std::string& dir, const std::vector<std::string>& sources) {
    std::vector<std::string> files;
    std::mt19937 rng(11);
    for (size_t s = 0; s < sources.size(); ++s) {
        const std::vector<unsigned char> b = file_octets(sources[s]);
        const std::string stem = dir + "/d" + std::to_string(s);
        for (int k = 0; k < 8; ++k) {
            files.push_back(stem + "_cut" + std::to_string(k) + ".exr");
            put_bytes(files.back(), b, k == 0 ? b.size() - 1 : size_t(rng() % b.size()));
        }
        for (int k = 0; k < 16; ++k) {
            std::vector<unsigned char> c = b;
            const size_t at = k % 3 == 2 ? rng() % c.size() : rng() % std::min<size_t>(c.size(), 600);
            c[at] = k % 2 ? static_cast<unsigned char>(c[at] ^ (1u << (rng() % 8))) : static_cast<unsigned char>(rng());
            files.push_back(stem + "_byte" + std::to_string(k) + ".exr");
            put_bytes(files.back(), c, c.size());
        }
    }
    return files;
}

}  // namespace texkit_test
