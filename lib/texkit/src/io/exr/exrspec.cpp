// An OpenEXR part's header as OpenImageIO 2.4's OpenEXR reader (exrinput.cpp,
// on OpenEXR's C++ library) describes it; the rules are its own, checked
// against it by tests/unit/test_exrread.cpp.
#include "exrspec.h"

#include "texkit/core/strutil.h"

#include <algorithm>
#include <cstring>
#include <numeric>
#include <string_view>

namespace texkit {

namespace {

// OpenImageIO's names for OpenEXR's attributes: "" skips one (it is read
// otherwise, or not at all); a name not here keeps its own.
const char* oiio_name(const char* name) {
    static const std::pair<const char*, const char*> kNames[] = {
        {"cameraTransform", "worldtocamera"}, {"capDate", "DateTime"},
        {"comments", "ImageDescription"}, {"owner", "Copyright"},
        {"pixelAspectRatio", "PixelAspectRatio"}, {"xDensity", "XResolution"},
        {"expTime", "ExposureTime"}, {"aperture", "FNumber"},
        {"chunkCount", "openexr:chunkCount"}, {"maxSamplesPerPixel", "openexr:maxSamplesPerPixel"},
        {"dwaCompressionLevel", "openexr:dwaCompressionLevel"}, {"channels", ""}, {"compression", ""},
        {"dataWindow", ""}, {"displayWindow", ""}, {"envmap", ""}, {"tiledesc", ""}, {"tiles", ""},
        {"openexr:lineOrder", ""}, {"type", ""}};
    for (const auto& [exr, oiio] : kNames)
        if (std::strcmp(name, exr) == 0)
            return oiio;
    return name;
}

// OpenEXR's C++ library refuses a keycode out of these ranges (ImfKeyCode).
bool valid_keycode(const exr_attr_keycode_t& k) {
    return k.film_mfc_code >= 0 && k.film_mfc_code <= 99 && k.film_type >= 0 && k.film_type <= 99 &&
           k.prefix >= 0 && k.prefix <= 999999 && k.count >= 0 && k.count <= 9999 && k.perf_offset >= 0 &&
           k.perf_offset <= 119 && k.perfs_per_frame >= 1 && k.perfs_per_frame <= 15 &&
           k.perfs_per_count >= 20 && k.perfs_per_count <= 120;
}

// The attributes of the simple types: numbers, vectors, matrices, boxes.
// False for a type that is not one of them.
bool add_numeric(ImageSpec& spec, const std::string& n, const exr_attribute_t& a) {
    using T = TypeDesc;
    switch (a.type) {
    case EXR_ATTR_INT: spec.attribute(n, int(a.i)); return true;
    case EXR_ATTR_FLOAT: spec.attribute(n, a.f); return true;
    case EXR_ATTR_DOUBLE: spec.attribute(n, T(T::DOUBLE), &a.d); return true;
    case EXR_ATTR_M33F: spec.attribute(n, TypeMatrix33, a.m33f->m); return true;
    case EXR_ATTR_M44F: spec.attribute(n, TypeMatrix44, a.m44f->m); return true;
    case EXR_ATTR_M33D: spec.attribute(n, T(T::DOUBLE, T::MATRIX33), a.m33d->m); return true;
    case EXR_ATTR_M44D: spec.attribute(n, T(T::DOUBLE, T::MATRIX44), a.m44d->m); return true;
    case EXR_ATTR_V2I: spec.attribute(n, T(T::INT32, T::VEC2), a.v2i->arr); return true;
    case EXR_ATTR_V2F: spec.attribute(n, T(T::FLOAT, T::VEC2), a.v2f->arr); return true;
    case EXR_ATTR_V2D: spec.attribute(n, T(T::DOUBLE, T::VEC2), a.v2d->arr); return true;
    case EXR_ATTR_V3I: spec.attribute(n, T(T::INT32, T::VEC3, T::VECTOR), a.v3i->arr); return true;
    case EXR_ATTR_V3F: spec.attribute(n, TypeVector, a.v3f->arr); return true;
    case EXR_ATTR_V3D: spec.attribute(n, T(T::DOUBLE, T::VEC3, T::VECTOR), a.v3d->arr); return true;
    case EXR_ATTR_BOX2I: {
        const int32_t v[4] = {a.box2i->min.x, a.box2i->min.y, a.box2i->max.x, a.box2i->max.y};
        spec.attribute(n, T(T::INT32, T::VEC2, 2), v);
        return true;
    }
    case EXR_ATTR_BOX2F: {
        const float v[4] = {a.box2f->min.x, a.box2f->min.y, a.box2f->max.x, a.box2f->max.y};
        spec.attribute(n, T(T::FLOAT, T::VEC2, 2), v);
        return true;
    }
    case EXR_ATTR_CHROMATICITIES: spec.attribute(n, T(T::FLOAT, 8), &a.chromaticities->red_x); return true;
    default: return false;
    }
}

// One header attribute under OpenImageIO's name and type, or none (the
// types it skips: lineOrder, compression, envmap, preview, opaque ...).
// False, with why, for a value it would read otherwise than the core does.
bool add_attribute(ImageSpec& spec, const exr_attribute_t& a, std::string& why) {
    std::string n = oiio_name(a.name);
    if (n.empty() || add_numeric(spec, n, a))
        return true;
    switch (a.type) {
    case EXR_ATTR_STRING:  // (OpenImageIO keeps what comes before a NUL)
        if (a.string->length > 0)
            spec.attribute(n, std::string(a.string->str, strnlen(a.string->str, size_t(a.string->length))));
        return true;
    case EXR_ATTR_STRING_VECTOR: {
        const exr_attr_string_vector_t& sv = *a.stringvector;
        if (sv.n_strings <= 0)
            return (why = std::string("an empty string vector '") + a.name + "'"), false;
        std::vector<std::string> s;
        for (int i = 0; i < sv.n_strings; ++i)
            s.emplace_back(sv.strings[i].str, size_t(sv.strings[i].length));
        std::vector<const char*> p;
        for (const std::string& v : s)
            p.push_back(v.c_str());
        spec.attribute(n, TypeDesc(TypeDesc::STRING, sv.n_strings), p.data());
        return true;
    }
    case EXR_ATTR_FLOAT_VECTOR:
        if (a.floatvector->length <= 0)
            return (why = std::string("an empty float vector '") + a.name + "'"), false;
        spec.attribute(n, TypeDesc(TypeDesc::FLOAT, a.floatvector->length), a.floatvector->arr);
        return true;
    case EXR_ATTR_TIMECODE: {
        const uint32_t v[2] = {a.timecode->time_and_flags, a.timecode->user_data};
        spec.attribute(n == "timeCode" ? std::string("smpte:TimeCode") : n, TypeTimeCode, v);
        return true;
    }
    case EXR_ATTR_KEYCODE:
        if (!valid_keycode(*a.keycode))
            return (why = std::string("keycode '") + a.name + "' out of range"), false;
        spec.attribute(n == "keyCode" ? std::string("smpte:KeyCode") : n, TypeKeyCode, &a.keycode->film_mfc_code);
        return true;
    case EXR_ATTR_RATIONAL: {
        // A denominator OpenImageIO's int cannot hold is reduced, or dropped.
        int64_t num = a.rational->num, den = a.rational->denom;
        if (den >= (int64_t(1) << 31)) {
            const int64_t f = std::gcd(num, den);
            if (f <= 1)
                return true;
            num /= f;
            den /= f;
        }
        const int32_t v[2] = {int32_t(num), int32_t(den)};
        spec.attribute(n, TypeRational, v);
        return true;
    }
    default: return true;
    }
}

// The header's attributes in OpenEXR's C++ order (sorted by name), then
// what OpenImageIO derives from them.
bool add_header_attributes(exr_const_context_t c, int part, ImageSpec& spec, std::string& why) {
    int32_t count = 0;
    if (exr_get_attribute_count(c, part, &count) != EXR_ERR_SUCCESS)
        return (why = "no attribute list"), false;
    std::vector<const exr_attribute_t*> attrs(size_t(std::max(count, 0)));
    for (int32_t i = 0; i < count; ++i)
        if (exr_get_attribute_by_index(c, part, EXR_ATTR_LIST_FILE_ORDER, i, &attrs[size_t(i)]) !=
            EXR_ERR_SUCCESS)
            return (why = "an unreadable attribute"), false;
    std::sort(attrs.begin(), attrs.end(),
              [](const exr_attribute_t* a, const exr_attribute_t* b) { return std::strcmp(a->name, b->name) < 0; });
    for (size_t i = 0; i + 1 < attrs.size(); ++i)
        if (std::strcmp(attrs[i]->name, attrs[i + 1]->name) == 0)
            return (why = std::string("two attributes named '") + attrs[i]->name + "'"), false;
    for (const exr_attribute_t* a : attrs)
        if (!add_attribute(spec, *a, why))
            return false;
    return true;
}

// OpenImageIO's order of a layer's channels: these names first, in this
// order (ignoring case), then the others by name.
int special_index(std::string_view suffix, bool xyz) {
    static const char* const kUsual[] = {"R", "Red", "G", "Green", "B", "Blue", "Y", "real", "imag", "A",
                                         "Alpha", "AR", "RA", "AG", "GA", "AB", "BA", "Z", "Depth", "Zback"};
    static const char* const kXyz[] = {"R", "Red", "G", "Green", "B", "Blue", "X", "Y", "Z", "real", "imag",
                                       "A", "Alpha", "AR", "RA", "AG", "GA", "AB", "BA", "Depth", "Zback"};
    const char* const* names = xyz ? kXyz : kUsual;
    const int n = xyz ? int(std::size(kXyz)) : int(std::size(kUsual));
    for (int i = 0; i < n; ++i)
        if (iequals(suffix, names[i]))
            return i;
    return 10000;
}

struct ChannelName {
    std::string_view full, layer, suffix;  // layer keeps its '.'
    int core = 0;                          // index in the core's list
    int special = 10000;
    TypeDesc type;
};

TypeDesc pixel_type(exr_pixel_type_t t) {
    return t == EXR_PIXEL_UINT ? TypeUInt : t == EXR_PIXEL_HALF ? TypeHalf : TypeFloat;
}

// TypeDesc::basetype_merge of OpenImageIO for these three types.
TypeDesc merged(TypeDesc a, TypeDesc b) {
    return a.is_unknown() || a == b ? b : TypeFloat;
}

bool any_suffix(const std::vector<ChannelName>& v, size_t b, size_t e, const char* s) {
    for (size_t i = b; i < e; ++i)
        if (iequals(v[i].suffix, s))
            return true;
    return false;
}

// The channels in OpenImageIO's order, their formats, alpha and z.
bool sort_channels(const exr_attr_chlist_t& list, ExrPart& out, std::string& why) {
    std::vector<ChannelName> ch;
    for (int i = 0; i < list.num_channels; ++i) {
        const exr_attr_chlist_entry_t& e = list.entries[i];
        if (e.x_sampling != 1 || e.y_sampling != 1)
            return (why = "subsampled channels"), false;
        ChannelName n;
        n.full = std::string_view(e.name.str, size_t(e.name.length));
        const size_t dot = n.full.rfind('.');
        n.layer = dot == std::string_view::npos ? std::string_view() : n.full.substr(0, dot + 1);
        n.suffix = dot == std::string_view::npos ? n.full : n.full.substr(dot + 1);
        n.core = i;
        n.type = pixel_type(e.pixel_type);
        ch.push_back(n);
    }
    if (ch.empty())
        return (why = "no channels"), false;
    std::stable_sort(ch.begin(), ch.end(), [](const ChannelName& a, const ChannelName& b) { return a.layer < b.layer; });
    for (size_t b = 0, e; b < ch.size(); b = e) {
        for (e = b + 1; e < ch.size() && ch[e].layer == ch[b].layer;)
            ++e;
        const bool xyz = any_suffix(ch, b, e, "X") && (any_suffix(ch, b, e, "Y") || any_suffix(ch, b, e, "Z"));
        for (size_t i = b; i < e; ++i)
            ch[i].special = special_index(ch[i].suffix, xyz);
        std::sort(ch.begin() + long(b), ch.begin() + long(e), [](const ChannelName& x, const ChannelName& y) {
            return x.special != y.special ? x.special < y.special : x.suffix < y.suffix;
        });
    }
    ImageSpec& s = out.spec;
    s.nchannels = int(ch.size());
    bool one_format = true;
    for (size_t c = 0; c < ch.size(); ++c) {
        s.channelnames.emplace_back(ch[c].full);
        s.channelformats.push_back(ch[c].type);
        s.format = merged(s.format, ch[c].type);
        one_format &= ch[c].type == ch[0].type;
        out.core_channel.push_back(ch[c].core);
        if (s.alpha_channel < 0 && (iequals(ch[c].suffix, "A") || iequals(ch[c].suffix, "Alpha")))
            s.alpha_channel = int(c);
        if (s.z_channel < 0 && (iequals(ch[c].suffix, "Z") || iequals(ch[c].suffix, "Depth")))
            s.z_channel = int(c);
    }
    if (one_format)
        s.channelformats.clear();
    return true;
}

const char* compression_word(exr_compression_t c) {
    static const char* const kWords[] = {"none", "rle", "zips", "zip", "piz", "pxr24", "b44", "b44a", "dwaa", "dwab"};
    return c < EXR_COMPRESSION_LAST_TYPE ? kWords[c] : nullptr;
}

// Sizes, windows, tiles and levels; false for what is declined.
bool describe_layout(exr_const_context_t c, int part, ExrPart& out, std::string& why) {
    ImageSpec& s = out.spec;
    if (exr_get_storage(c, part, &out.storage) || exr_get_data_window(c, part, &out.data_window) ||
        exr_get_display_window(c, part, &out.display_window))
        return (why = "no data or display window"), false;
    if (out.storage != EXR_STORAGE_SCANLINE && out.storage != EXR_STORAGE_TILED)
        return (why = "deep data"), false;
    const exr_attr_box2i_t& dw = out.data_window;
    const exr_attr_box2i_t& vw = out.display_window;
    s.x = dw.min.x;
    s.y = dw.min.y;
    s.width = int(int64_t(dw.max.x) - dw.min.x + 1);
    s.height = int(int64_t(dw.max.y) - dw.min.y + 1);
    s.full_x = vw.min.x;
    s.full_y = vw.min.y;
    s.full_width = int(int64_t(vw.max.x) - vw.min.x + 1);
    s.full_height = int(int64_t(vw.max.y) - vw.min.y + 1);
    s.full_depth = 1;
    if (out.storage == EXR_STORAGE_SCANLINE) {
        int32_t lines = 1;
        if (exr_get_scanlines_per_chunk(c, part, &lines) || lines < 1)
            return (why = "no scanlines per chunk"), false;
        out.chunk_rows = lines;
        return true;
    }
    uint32_t tw = 0, th = 0;
    exr_tile_level_mode_t mode;
    exr_tile_round_mode_t round;
    if (exr_get_tile_descriptor(c, part, &tw, &th, &mode, &round) || tw < 1 || th < 1 || tw > (1u << 30) ||
        th > (1u << 30))
        return (why = "no tile description"), false;
    if (mode != EXR_TILE_ONE_LEVEL && mode != EXR_TILE_MIPMAP_LEVELS)
        return (why = "RIPMAP levels"), false;
    s.tile_width = int(tw);
    s.tile_height = int(th);
    out.chunk_rows = int(th);
    out.mipmapped = mode == EXR_TILE_MIPMAP_LEVELS;
    out.round_up = round == EXR_TILE_ROUND_UP;
    if (out.mipmapped)
        for (int w = std::max(s.width, s.height); w > 1; ++out.nlevels)
            w = out.round_up ? (w + 1) / 2 : w / 2;
    int32_t nx = 0, ny = 0;
    if (exr_get_tile_levels(c, part, &nx, &ny) || nx != out.nlevels || ny != out.nlevels)
        return (why = "other MIP levels than OpenImageIO's"), false;
    for (int l = 0; l < out.nlevels; ++l) {
        int32_t w = 0, h = 0;
        const ImageSpec ls = exr_level_spec(out, l);
        if (exr_get_level_sizes(c, part, l, l, &w, &h) || w != ls.width || h != ls.height)
            return (why = "other MIP level sizes than OpenImageIO's"), false;
    }
    return true;
}

// What OpenImageIO says of textures: colour space, levels, environment.
void add_texture_attributes(exr_const_context_t c, int part, ExrPart& out) {
    ImageSpec& s = out.spec;
    s.attribute("oiio:ColorSpace", "Linear");
    if (out.mipmapped)
        s.attribute("openexr:roundingmode", out.round_up ? 1 : 0);
    const exr_attribute_t* env = nullptr;
    if (exr_get_attribute_by_name(c, part, "envmap", &env) == EXR_ERR_SUCCESS && env->type == EXR_ATTR_ENVMAP) {
        out.cubeface = env->uc == EXR_ENVMAP_CUBE;
        s.attribute("textureformat", out.cubeface ? "CubeFace Environment" : "LatLong Environment");
        if (!out.cubeface)
            s.attribute("oiio:updirection", "y");
        s.attribute("oiio:sampleborder", 1);
    } else if (s.tile_width && out.mipmapped) {
        s.attribute("textureformat", "Plain Texture");
    }
    if (exr_get_compression(c, part, &out.compression) == EXR_ERR_SUCCESS && compression_word(out.compression))
        s.attribute("compression", compression_word(out.compression));
}

// What OpenImageIO adds after the header's own attributes.
void finish_attributes(exr_const_context_t c, int part, int nparts, ImageSpec& s) {
    const float aspect = s.get_float_attribute("PixelAspectRatio", 0.0f);
    const float xdensity = s.get_float_attribute("XResolution", 0.0f);
    if (xdensity != 0.0f) {
        s.attribute("YResolution", xdensity * (aspect != 0.0f ? aspect : 1.0f));
        s.attribute("ResolutionUnit", "in");
    }
    const exr_attribute_t* name = nullptr;
    if (exr_get_attribute_by_name(c, part, "name", &name) == EXR_ERR_SUCCESS && name->type == EXR_ATTR_STRING)
        s.attribute("oiio:subimagename", std::string(name->string->str, strnlen(name->string->str, size_t(name->string->length))));
    s.attribute("oiio:subimages", nparts);
    // Only maketx's textures keep these (OpenImageIO's metadata sanity check).
    const std::string software = s.get_string_attribute("Software");
    if (s.get_string_attribute("textureformat").empty() || s.tile_width == 0 ||
        (!istarts_with(software, "OpenImageIO") && !istarts_with(software, "maketx"))) {
        s.erase_attribute("oiio::ConstantColor");
        s.erase_attribute("oiio::AverageColor");
        s.erase_attribute("oiio:SHA-1");
    }
}

}  // namespace

bool describe_exr_part(exr_const_context_t c, int part, int nparts, ExrPart& out, std::string& why) {
    out = ExrPart();
    static const char* const kRequired[] = {"channels", "compression", "dataWindow", "displayWindow", "lineOrder",
                                            "pixelAspectRatio", "screenWindowCenter", "screenWindowWidth"};
    const exr_attribute_t* a = nullptr;
    for (const char* r : kRequired)
        if (exr_get_attribute_by_name(c, part, r, &a) != EXR_ERR_SUCCESS)
            return (why = std::string("no '") + r + "' attribute"), false;
    const exr_attr_chlist_t* list = nullptr;
    if (!describe_layout(c, part, out, why) || exr_get_channels(c, part, &list) || !list ||
        !sort_channels(*list, out, why))
        return why.empty() ? (why = "no channel list", false) : false;
    if (out.storage == EXR_STORAGE_TILED && exr_get_attribute_by_name(c, part, "tiles", &a) != EXR_ERR_SUCCESS)
        return (why = "no 'tiles' attribute"), false;
    add_texture_attributes(c, part, out);
    if (!add_header_attributes(c, part, out.spec, why))
        return false;
    finish_attributes(c, part, nparts, out.spec);
    return true;
}

bool exr_parts_agree(exr_const_context_t c, int nparts, std::string& why) {
    static const char* const kShared[] = {"displayWindow", "pixelAspectRatio", "chromaticities", "timecode",
                                          "timeCode"};
    for (const char* name : kShared) {
        const exr_attribute_t* first = nullptr;
        const bool in_first = exr_get_attribute_by_name(c, 0, name, &first) == EXR_ERR_SUCCESS;
        for (int p = 1; p < nparts; ++p) {
            const exr_attribute_t* a = nullptr;
            const bool here = exr_get_attribute_by_name(c, p, name, &a) == EXR_ERR_SUCCESS;
            bool same = here == in_first;
            if (same && here) {
                same = a->type == first->type;
                if (same && a->type == EXR_ATTR_BOX2I)
                    same = std::memcmp(a->box2i, first->box2i, sizeof *a->box2i) == 0;
                else if (same && a->type == EXR_ATTR_CHROMATICITIES)
                    same = std::memcmp(a->chromaticities, first->chromaticities, sizeof *a->chromaticities) == 0;
                else if (same && a->type == EXR_ATTR_TIMECODE)
                    same = std::memcmp(a->timecode, first->timecode, sizeof *a->timecode) == 0;
                else if (same && a->type == EXR_ATTR_FLOAT)
                    same = std::memcmp(&a->f, &first->f, sizeof a->f) == 0;
                else
                    same = false;
            }
            if (!same)
                return (why = std::string("parts with other '") + name + "' attributes"), false;
        }
    }
    return true;
}

ImageSpec exr_level_spec(const ExrPart& part, int level) {
    ImageSpec s = part.spec;
    if (!part.mipmapped)
        return s;
    int w = s.width, h = s.height;
    for (int m = level; m > 0; --m) {
        w = std::max(1, part.round_up ? (w + 1) / 2 : w / 2);
        h = std::max(1, part.round_up ? (h + 1) / 2 : h / 2);
    }
    s.width = w;
    s.height = h;
    if (level > 0) {  // OpenEXR keeps one display window: level 0's
        s.full_x = s.x;
        s.full_y = s.y;
        s.full_width = w;
        s.full_height = h;
    }
    if (part.cubeface)
        s.full_width = s.full_height = w;
    return s;
}

}  // namespace texkit
