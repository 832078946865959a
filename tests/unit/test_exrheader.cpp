// exrheader.h: the header texkit makes for an OpenEXR file must be, byte
// for byte, the one OpenImageIO 2.4's writer makes for the same specs (as
// the plugin's exr_header asks it: one part into memory, several into a
// file): for the specs every tool writes, for a generated set across
// parts, tiles, levels, types, channels and compressions, and for every
// attribute type and name rule of exroutput.cpp.
#include "texkit/io/exrheader.h"

#include "helpers.h"
#include "texkit/io/oiioconvert.h"

#include <Imath/ImathMatrix.h>
#include <Imath/half.h>
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <OpenImageIO/strutil.h>

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <random>

using namespace texkit;

namespace {

using Bytes = std::vector<unsigned char>;

// OpenImageIO's header for these parts, made as plugin/oiio.cpp's
// exr_header makes it; empty when OpenImageIO fails.
Bytes oiio_header(const std::vector<ImageSpec>& parts, const std::string& scratch) {
    try {
        auto out = OIIO::ImageOutput::create("openexr");
        std::vector<unsigned char> bytes;
        OIIO::Filesystem::IOVecOutput proxy(bytes);
        std::vector<OIIO::ImageSpec> specs;
        for (const ImageSpec& p : parts)
            specs.push_back(to_oiio(p));
        if (specs.size() == 1) {
            void* proxy_ptr = &proxy;
            specs[0].attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy_ptr);
            if (!out->open(scratch, specs[0]))
                return {};
            Bytes header = bytes;
            out.reset();
            return header;
        }
        std::remove(scratch.c_str());
        if (!out->open(scratch, int(specs.size()), specs.data()))
            return {};
        out.reset();
        std::ifstream f(scratch, std::ios::binary);
        return Bytes(std::istreambuf_iterator<char>(f), {});
    } catch (const std::exception&) {  // an exception out of open()
        return {};
    }
}

// A folder of the test's own: ctest runs the tests as processes side by
// side, and scratch() empties its folder first.
std::string scratch_file() {
    static const std::string dir = texkit_test::scratch(
        std::string("exrheader_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    return dir + "/parts.exr";
}

// The two headers of these parts, equal (or both empty).
::testing::AssertionResult same_header(const std::vector<ImageSpec>& parts, bool expect_made = true) {
    Bytes ours = native_exr_header(parts), theirs = oiio_header(parts, scratch_file());
    if (ours != theirs) {  // a header without a date has the clock's: the second may turn
        ours = native_exr_header(parts);
        theirs = oiio_header(parts, scratch_file());
    }
    if (ours != theirs) {
        static int failures = 0;  // both kept for exrheader(1)
        const std::string stem = scratch_file() + ".failed" + std::to_string(++failures);
        std::ofstream(stem + ".native.exr", std::ios::binary).write((const char*)ours.data(), std::streamsize(ours.size()));
        std::ofstream(stem + ".oiio.exr", std::ios::binary).write((const char*)theirs.data(), std::streamsize(theirs.size()));
        size_t at = 0;
        while (at < ours.size() && at < theirs.size() && ours[at] == theirs[at])
            ++at;
        return ::testing::AssertionFailure() << "native " << ours.size() << " bytes, OpenImageIO's "
                                             << theirs.size() << ", first difference at " << at << " (" << stem << ".*.exr)";
    }
    if (expect_made && ours.empty())
        return ::testing::AssertionFailure() << "no header made";
    return ::testing::AssertionSuccess() << ours.size() << " bytes";
}

::testing::AssertionResult same_header(const ImageSpec& spec, bool expect_made = true) {
    return same_header(std::vector<ImageSpec>{spec}, expect_made);
}

const Imath::M44f kWorldToCamera(1, 0, 0, 0, 0, 0.8f, -0.6f, 0, 0, 0.6f, 0.8f, 0, 0.5f, -2, -7.25f, 1);
const Imath::M44f kWorldToScreen(1.7f, 0, 0, 0, 0, 1.7f, 0, 0, 0, 0, -1.01f, -1, 0, 0, -0.2f, 0);

void add_provenance(ImageSpec& s, const char* tool) {
    s.attribute("texkit:tool", tool);
    s.attribute("texkit:version", "0.9.0");
    s.attribute("texkit:options", "filter=lanczos3 wrap=periodic size=256x256");
    s.attribute("texkit:sourcehash", "0123456789abcdef");
    s.attribute("DateTime", "2023:11:14 22:13:20");
}

// What mipgen's texture_level_spec gives ExrChunkWriter.
ImageSpec mipgen_spec(const std::string& compression, TypeDesc type, int nc, bool shadow_source) {
    ImageSpec s(256, 128, nc, type);
    s.tile_width = s.tile_height = 64;
    s.attribute("compression", compression);
    s.attribute("textureformat", "Plain Texture");
    s.attribute("openexr:levelmode", 1);
    s.attribute("openexr:roundingmode", 0);
    add_provenance(s, "mipgen");
    s.attribute("wrapmodes", "periodic,clamp");
    s.attribute("oiio:ColorSpace", "raw");
    s.attribute("texkit:colorspace", "raw");
    s.attribute("texkit:filter", "lanczos3");
    s.attribute("texkit:mipsource", "previous");
    s.attribute("texkit:normalmap", 1);
    s.attribute("texkit:clamp", "zero");
    if (shadow_source) {
        s.attribute("worldtocamera", TypeMatrix, &kWorldToCamera);
        s.attribute("worldtoscreen", TypeMatrix, &kWorldToScreen);
        s.attribute("texkit:shadow", "evsm");
        s.attribute("texkit:light", "spot 0");
        s.attribute("texkit:object", "floor");
    }
    return s;
}

// A one-level image as write_flat and write_data_subimages give it.
ImageSpec flat_spec(int w, int h, int nc, TypeDesc type) {
    ImageSpec s(w, h, nc, type);
    add_provenance(s, "test");
    return s;
}

}  // namespace

TEST(ExrHeader, MipgenTextures) {
    for (const char* c : {"zip", "zips", "none", "piz", "dwaa"})
        for (TypeDesc t : {TypeHalf, TypeFloat})
            for (int nc : {1, 3, 4})
                for (bool shadow : {false, true})
                    EXPECT_TRUE(same_header(mipgen_spec(c, t, nc, shadow))) << c << " " << nc;
}

TEST(ExrHeader, BumpnormalOutputs) {
    for (const char* kind : {"normal", "height", "slopes"}) {
        const bool slopes = std::string(kind) == "slopes";
        ImageSpec s = flat_spec(512, 512, slopes ? 6 : 3, TypeHalf);
        if (slopes)
            s.channelnames = {"b0_h", "b1_dhds", "b2_dhdt", "b3_d2hds2", "b4_d2hdt2", "b5_d2hdsdt"};
        s.attribute("textureformat", "Plain Texture");
        s.attribute("wrapmodes", "periodic,periodic");
        s.attribute("oiio:ColorSpace", "raw");
        s.attribute("texkit:colorspace", "raw");
        s.attribute("texkit:kind", kind);
        s.attribute("texkit:kernel", "sobel");
        s.attribute("texkit:normalmap", "opengl");
        s.attribute("compression", "zips");
        EXPECT_TRUE(same_header(s)) << kind;
        s.tile_width = s.tile_height = 64;  // --mip: a texture through mipgen's writer
        s.attribute("openexr:levelmode", 1);
        s.attribute("openexr:roundingmode", 0);
        EXPECT_TRUE(same_header(s)) << kind << " tiled";
    }
}

TEST(ExrHeader, EnvironmentMaps) {
    const char* formats[] = {"LatLong Environment", "CubeFace Environment", "Plain Texture"};
    for (const char* tf : formats) {
        ImageSpec s = flat_spec(256, std::string(tf)[0] == 'C' ? 1536 : 128, 4, TypeHalf);
        s.attribute("textureformat", tf);
        s.attribute("texkit:envmap", "latlong");
        s.attribute("texkit:view", "0 0 -1 0 1 0");
        s.attribute("wrapmodes", "periodic,clamp");
        s.attribute("texkit:colorspace", "lin_rec709");
        s.attribute("oiio:ColorSpace", "lin_rec709");
        EXPECT_TRUE(same_header(s)) << tf;
        s.tile_width = s.tile_height = 32;
        EXPECT_TRUE(same_header(s)) << tf << " tiled";
    }
    // A cube as six parts (envinput: one face a part).
    std::vector<ImageSpec> faces;
    const char* names[] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};
    for (const char* f : names) {
        ImageSpec s = flat_spec(64, 64, 3, TypeFloat);
        s.attribute("wrapmodes", "clamp,clamp");
        s.attribute("texkit:envmap", "cube");
        s.attribute("textureformat", "Plain Texture");
        s.attribute("texkit:face", f);
        faces.push_back(s);
    }
    EXPECT_TRUE(same_header(faces));
}

TEST(ExrHeader, ShadowMapsAndRenders) {
    ImageSpec s = flat_spec(512, 512, 1, TypeFloat);
    s.channelnames = {"Z"};
    s.attribute("worldtocamera", TypeMatrix, &kWorldToCamera);
    s.attribute("worldtoscreen", TypeMatrix, &kWorldToScreen);
    s.attribute("textureformat", "Shadow");
    s.attribute("texkit:light", "point 1");
    s.attribute("wrapmodes", "clamp,clamp");
    EXPECT_TRUE(same_header(s));
    std::vector<ImageSpec> cube;  // a point light: six parts, each its matrices
    for (int f = 0; f < 6; ++f) {
        ImageSpec p = s;
        const Imath::M44f m = kWorldToCamera * Imath::M44f().setAxisAngle(Imath::V3f(0, 1, 0), float(f));
        p.attribute("worldtocamera", TypeMatrix, &m);
        p.attribute("texkit:face", std::to_string(f));
        cube.push_back(p);
    }
    EXPECT_TRUE(same_header(cube));
    ImageSpec baked = flat_spec(256, 256, 1, TypeHalf);  // a shadow texture
    baked.attribute("textureformat", "Plain Texture");
    baked.attribute("texkit:object", "floor");
    baked.attribute("texkit:shadow", "/tmp/x/light.json");
    baked.attribute("wrapmodes", "periodic,clamp");
    EXPECT_TRUE(same_header(baked));
    ImageSpec render = flat_spec(320, 200, 4, TypeHalf);  // texrender's EXR
    render.attribute("texkit:aov", "depth");
    render.attribute("textureformat", "Shadow");
    EXPECT_TRUE(same_header(render));
}

TEST(ExrHeader, EveryCompressionWord) {
    for (const char* c : {"none", "rle", "zip", "zips", "piz", "pxr24", "b44", "b44a", "dwaa", "dwab",
                          "deflate", "ZIP", "bogus", "dwaa:45", "dwab:300", "dwaa:0", "zip:9", "piz:3"})
        for (int tile : {0, 8, 16, 48, 64})
            for (int nc : {1, 3}) {
                ImageSpec s = flat_spec(100, 90, nc, TypeHalf);
                s.tile_width = s.tile_height = tile;
                s.attribute("compression", c);
                EXPECT_TRUE(same_header(s)) << c << " tile " << tile << " nc " << nc;
            }
    ImageSpec s = flat_spec(64, 64, 3, TypeHalf);  // a quality of its own
    s.attribute("compression", "dwaa");
    s.attribute("CompressionQuality", 80);
    EXPECT_TRUE(same_header(s));
    for (int q : {0, -3}) {
        s.attribute("CompressionQuality", q);
        EXPECT_TRUE(same_header(s)) << q;
    }
    s.erase_attribute("CompressionQuality");
    s.attribute("openexr:dwaCompressionLevel", 60.0f);  // a level of the caller's
    EXPECT_TRUE(same_header(s));
    s.attribute("compression", "zip");  // a dwa level that zip keeps
    EXPECT_TRUE(same_header(s));
    s.attribute("compression", 3);  // not a word: zip
    EXPECT_TRUE(same_header(s));
    s.erase_attribute("compression");  // none given: zip
    EXPECT_TRUE(same_header(s));
    s.attribute("compression", "");  // left to OpenImageIO
    EXPECT_TRUE(native_exr_header({s}).empty());
}

TEST(ExrHeader, LevelModesLineOrdersAndWindows) {
    for (int level : {0, 1, 2, 3})
        for (int round : {0, 1, 2})
            for (const char* tf : {"Plain Texture", "Shadow", "LatLong Environment", "Other"}) {
                ImageSpec s = flat_spec(97, 61, 3, TypeHalf);
                s.tile_width = 32;
                s.tile_height = 16;
                s.attribute("textureformat", tf);
                s.attribute("openexr:levelmode", level);
                s.attribute("openexr:roundingmode", round);
                const bool valid = level <= 2 && round <= 1;
                EXPECT_TRUE(same_header(s, false)) << level << " " << round << " " << tf;
                if (valid) {
                    EXPECT_FALSE(native_exr_header({s}).empty()) << level << " " << round << " " << tf;
                }
            }
    for (const char* order : {"increasingY", "decreasingY", "randomY", "sideways"})
        for (int tile : {0, 32}) {
            ImageSpec s = flat_spec(64, 48, 4, TypeFloat);
            s.tile_width = s.tile_height = tile;
            s.attribute("openexr:lineOrder", order);
            EXPECT_TRUE(same_header(s)) << order << " " << tile;
        }
    ImageSpec s = flat_spec(64, 48, 3, TypeHalf);
    s.x = -5, s.y = 7;  // a data window off the origin and a display window of its own
    s.full_x = 2, s.full_y = -3, s.full_width = 100, s.full_height = 40;
    EXPECT_TRUE(same_header(s));
    s.attribute("PixelAspectRatio", 2);  // an int where OpenEXR wants a float
    s.attribute("screenWindowWidth", 1.5f);
    const Imath::V2f centre(0.25f, -0.5f);
    s.attribute("screenWindowCenter", TypeFloat2, &centre);
    EXPECT_TRUE(same_header(s));
    s.erase_attribute("PixelAspectRatio");  // aspect from the densities, in inches
    s.attribute("XResolution", 300.0f);
    s.attribute("YResolution", 150.0f);
    s.attribute("ResolutionUnit", "cm");
    EXPECT_TRUE(same_header(s));
}

TEST(ExrHeader, ChannelsTypesAndNames) {
    for (TypeDesc t : {TypeHalf, TypeFloat, TypeUInt, TypeUInt8, TypeUInt16, TypeInt,
                       TypeDesc(TypeDesc::DOUBLE)})
        for (int nc = 1; nc <= 7; ++nc)
            EXPECT_TRUE(same_header(flat_spec(16, 16, nc, t))) << t.c_str() << " " << nc;
    ImageSpec s = flat_spec(16, 16, 5, TypeHalf);
    s.channelformats = {TypeHalf, TypeFloat, TypeUInt, TypeFloat, TypeHalf};
    s.channelnames = {"R", "G", "B", "A", "Z"};
    EXPECT_TRUE(same_header(s));
    s.channelformats = {TypeFloat};  // fewer than the channels: the rest take format
    EXPECT_TRUE(same_header(s));
    s.channelnames = {"", "G", "G", "", "diffuse.R"};  // missing and repeated names
    EXPECT_TRUE(same_header(s));
    s.channelnames = {"R"};  // too few
    EXPECT_TRUE(same_header(s));
    s.nchannels = 0;
    s.channelformats.clear();
    EXPECT_TRUE(same_header(s, false));
    std::vector<ImageSpec> parts(2, flat_spec(16, 16, 6, TypeHalf));  // no renaming in parts
    parts[0].channelnames = {"", "", "", "", "", "X"};
    parts[1].channelnames = {"a", "a", "b", "", "c", "c"};
    EXPECT_TRUE(same_header(parts));
}

namespace {

// One attribute of every type and shape put_parameter knows (and a few
// it drops), under a name of its own.
void add_typed_attributes(ImageSpec& s) {
    const int i2[2] = {3, -4}, i3[3] = {1, 2, 3}, box[4] = {0, 1, 10, 20}, rat[2] = {-30000, 1001};
    const unsigned tc[2] = {0x01020304u, 0xdeadbeefu};
    const int kc[7] = {1, 2, 3, 4, 5, 6, 7};
    const float f3[3] = {0.5f, 1.5f, -2}, f8[8] = {0.64f, 0.33f, 0.3f, 0.6f, 0.15f, 0.06f, 0.3127f, 0.329f};
    const float f5[5] = {1, 2, 3, 4, 5}, f4[4] = {1, 2, 3, 4}, box_f[4] = {-1, -1, 1, 1};
    const double d2[2] = {0.1, 0.2}, d3[3] = {1e-3, 2e-3, 3e-3}, one = 0.125;
    const Imath::M33f m33(1, 2, 3, 4, 5, 6, 7, 8, 9);
    const Imath::M33d m33d(1, 2, 3, 4, 5, 6, 7, 8, 9.5);
    const Imath::M44d m44d(kWorldToScreen);
    const Imath::half h(0.333f);
    const short i16 = -7;
    const unsigned short u16 = 65000;
    const unsigned char u8 = 200;
    const char* strs[3] = {"one", "two", "three"};
    s.attribute("a_int", 42);
    s.attribute("a_uint", TypeUInt, &tc[1]);
    s.attribute("a_int16", TypeDesc(TypeDesc::INT16), &i16);
    s.attribute("a_uint16", TypeDesc(TypeDesc::UINT16), &u16);
    s.attribute("a_uint8", TypeUInt8, &u8);  // dropped
    s.attribute("a_half", TypeHalf, &h);
    s.attribute("a_float", 0.75f);
    s.attribute("a_double", TypeDesc(TypeDesc::DOUBLE), &one);
    s.attribute("a_string", "text with spaces");
    s.attribute("a_v2i", TypeDesc(TypeDesc::INT32, TypeDesc::VEC2), i2);
    s.attribute("a_v2f", TypeFloat2, f3);
    s.attribute("a_v2d", TypeDesc(TypeDesc::DOUBLE, TypeDesc::VEC2), d2);
    s.attribute("a_v2s", TypeDesc(TypeDesc::STRING, TypeDesc::VEC2), strs);
    s.attribute("a_rational", TypeRational, rat);
    s.attribute("a_v3i", TypeDesc(TypeDesc::INT32, TypeDesc::VEC3), i3);
    s.attribute("a_v3f", TypeVector, f3);
    s.attribute("a_color", TypeColor, f3);
    s.attribute("a_v3d", TypeDesc(TypeDesc::DOUBLE, TypeDesc::VEC3), d3);
    s.attribute("a_v3s", TypeDesc(TypeDesc::STRING, TypeDesc::VEC3), strs);
    s.attribute("a_float4", TypeFloat4, f4);  // dropped
    s.attribute("a_m33f", TypeMatrix33, &m33);
    s.attribute("a_m33d", TypeDesc(TypeDesc::DOUBLE, TypeDesc::MATRIX33), &m33d);
    s.attribute("a_m44f", TypeMatrix, &kWorldToCamera);
    s.attribute("a_m44d", TypeDesc(TypeDesc::DOUBLE, TypeDesc::MATRIX44), &m44d);
    s.attribute("smpte:TimeCode", TypeTimeCode, tc);
    s.attribute("a_keycode", TypeKeyCode, kc);
    s.attribute("a_box2i", TypeBox2i, box);
    s.attribute("a_box2f", TypeBox2, box_f);
    s.attribute("a_int2", TypeDesc(TypeDesc::INT32, 2), i2);
    s.attribute("a_float3", TypeDesc(TypeDesc::FLOAT, 3), f3);
    s.attribute("a_double2", TypeDesc(TypeDesc::DOUBLE, 2), d2);
    s.attribute("a_double3", TypeDesc(TypeDesc::DOUBLE, 3), d3);
    s.attribute("a_float9", TypeDesc(TypeDesc::FLOAT, 9), &m33);
    s.attribute("a_double16", TypeDesc(TypeDesc::DOUBLE, 16), &m44d);
    s.attribute("chromaticities", TypeDesc(TypeDesc::FLOAT, 8), f8);
    s.attribute("a_strings", TypeDesc(TypeDesc::STRING, 3), strs);
    s.attribute("a_floats", TypeDesc(TypeDesc::FLOAT, 5), f5);
    s.attribute("a_ints", TypeDesc(TypeDesc::INT32, 7), kc);  // dropped
    s.attribute("an_attribute_name_longer_than_31_characters", "long names set a version bit");
}

}  // namespace

TEST(ExrHeader, EveryAttributeType) {
    ImageSpec s = flat_spec(32, 32, 3, TypeHalf);
    add_typed_attributes(s);
    EXPECT_TRUE(same_header(s));
    s.tile_width = s.tile_height = 16;
    EXPECT_TRUE(same_header(s));
    std::vector<ImageSpec> parts{s, s};
    parts[1].tile_width = 0;
    EXPECT_TRUE(same_header(parts));
}

TEST(ExrHeader, AttributeNamesOpenImageIOTranslatesOrDrops) {
    ImageSpec s = flat_spec(32, 32, 3, TypeHalf);
    const float f16[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 2, 3, 4, 1};
    s.attribute("worldtoNDC", TypeDesc(TypeDesc::FLOAT, 16), f16);  // float[16] as a matrix
    s.attribute("WorldToScreen", TypeMatrix, &kWorldToScreen);       // names ignore case
    s.attribute("ImageDescription", "a description");
    s.attribute("Copyright", "someone");
    s.attribute("ExposureTime", 0.01f);
    s.attribute("FNumber", 8);  // an int for a float
    s.attribute("expTime", "not a float");  // the wrong type: dropped
    for (const char* dropped : {"YResolution", "planarconfig", "type", "tiles", "chunkCount",
                                "maxSamplesPerPixel", "oiio:ColorSpace", "oiio:UnassociatedAlpha",
                                "oiio:Gamma", "tiff:bigtiff", "png:compressionLevel", "JPEG:quality",
                                "ICCProfile:version", "openexr:roundingmode"})
        s.attribute(dropped, "dropped");
    for (const char* kept : {"oiio:SHA-1", "oiio:ConstantColor", "oiio:AverageColor", "openexr:custom",
                             "texkit:anything", "studio:shot", "capDate2", "ICCProfileName"})
        s.attribute(kept, "kept");
    const unsigned char icc[6] = {1, 2, 3, 4, 5, 6};
    s.attribute("ICCProfile", TypeDesc(TypeDesc::UINT8, 6), icc);
    EXPECT_TRUE(same_header(s));
    s.attribute("description", "another");  // also comments: the later wins
    s.attribute("textureformat", "CubeFace Environment");
    s.attribute("envmap", "not an envmap");  // the wrong type for envmap: dropped
    EXPECT_TRUE(same_header(s));
    s.erase_attribute("DateTime");  // the local time, now
    EXPECT_TRUE(same_header(s));
    // Every format OpenImageIO knows: its attributes are dropped.
    std::string formats;
    OIIO::getattribute("format_list", formats);
    ImageSpec f = flat_spec(8, 8, 1, TypeHalf);
    for (const std::string& name : OIIO::Strutil::splits(formats, ","))
        f.attribute(name + ":x", 1);
    EXPECT_TRUE(same_header(f)) << formats;
}

TEST(ExrHeader, PartsNamesAndTypes) {
    std::mt19937 rng(20);
    for (int n = 2; n <= 6; ++n) {
        std::vector<ImageSpec> parts;
        for (int p = 0; p < n; ++p) {
            ImageSpec s = flat_spec(40 + 8 * p, 30, 1 + p % 4, p % 2 ? TypeFloat : TypeHalf);
            s.full_width = 64, s.full_height = 64;  // parts share the display window
            s.tile_width = (rng() % 2) ? 16 : 0;
            s.tile_height = 16;
            s.attribute("compression", p % 3 ? "zip" : "none");
            if (p == 1)
                s.attribute("oiio:subimagename", "named");
            parts.push_back(s);
        }
        EXPECT_TRUE(same_header(parts)) << n;
    }
    std::vector<ImageSpec> parts(2, flat_spec(16, 16, 1, TypeHalf));
    parts[1].full_width = 20;  // display windows that differ: OpenEXR refuses
    EXPECT_TRUE(same_header(parts, false));
    parts[1] = parts[0];
    parts[0].attribute("oiio:subimagename", "same");
    parts[1].attribute("oiio:subimagename", "same");  // two parts of one name
    EXPECT_TRUE(same_header(parts, false));
    parts[0].attribute("name", 3);  // a name that is not a string
    EXPECT_TRUE(same_header(parts, false));
    parts.assign(1, flat_spec(16, 16, 1, TypeHalf));
    parts[0].deep = true;  // deep files: left to OpenImageIO
    EXPECT_TRUE(native_exr_header(parts).empty());
}

namespace {

// One spec of the generated set: sizes, tiles and levels, types, channel
// counts and names, compressions and the tools' attributes, drawn from rng.
ImageSpec generated_spec(std::mt19937& rng, int w, int h) {
    auto pick = [&](int n) { return int(rng() % unsigned(n)); };
    const TypeDesc types[] = {TypeHalf, TypeFloat, TypeUInt};
    const int nc = 1 + pick(6);
    ImageSpec s = flat_spec(w, h, nc, types[pick(3)]);
    if (pick(3) == 0) {
        s.channelformats.clear();
        for (int c = 0; c < nc; ++c)
            s.channelformats.push_back(types[pick(3)]);
    }
    if (pick(3) == 0)
        for (int c = 0; c < nc; ++c)
            s.channelnames[size_t(c)] = "layer" + std::to_string(pick(3)) + "." + "RGBAZ"[c % 5];
    const char* comps[] = {"none", "rle", "zip", "zips", "piz", "pxr24", "b44", "b44a", "dwaa", "dwab"};
    s.attribute("compression", comps[pick(10)]);
    const int tiles[] = {0, 0, 16, 32, 64, 13};
    s.tile_width = tiles[pick(6)];
    s.tile_height = s.tile_width ? tiles[2 + pick(4)] : 0;
    const char* formats[] = {"Plain Texture", "Shadow", "CubeFace Environment", "LatLong Environment", ""};
    if (const char* tf = formats[pick(5)]; *tf)
        s.attribute("textureformat", tf);
    if (pick(2)) {
        s.attribute("openexr:levelmode", pick(2));
        s.attribute("openexr:roundingmode", pick(2));
    }
    if (pick(2)) {
        s.attribute("worldtocamera", TypeMatrix, &kWorldToCamera);
        s.attribute("worldtoscreen", TypeMatrix, &kWorldToScreen);
    }
    s.attribute("wrapmodes", pick(2) ? "periodic,clamp" : "clamp,clamp");
    s.attribute("oiio:ColorSpace", pick(2) ? "sRGB" : "raw");
    s.attribute("texkit:colorspace", "raw");
    s.attribute("texkit:normalmap", pick(2));
    return s;
}

}  // namespace

TEST(ExrHeader, GeneratedSet) {
    std::mt19937 rng(1700000000);
    int made = 0;
    for (int i = 0; i < 400; ++i) {
        const int nparts = i % 4 == 0 ? 2 + int(rng() % 5) : 1;
        const int w = 1 + int(rng() % 300), h = 1 + int(rng() % 200);
        std::vector<ImageSpec> parts;
        for (int p = 0; p < nparts; ++p)
            parts.push_back(generated_spec(rng, w, h));
        EXPECT_TRUE(same_header(parts, false)) << "spec " << i;
        made += !native_exr_header(parts).empty();
    }
    EXPECT_EQ(made, 400);  // every one natively, none left to the plugin
}
