// The chunks of a PNG file before IDAT (IHDR; gAMA, sRGB and cHRM; oFFs;
// tIME; tEXt) as OpenImageIO 2.4 writes them for a spec (through libpng),
// and which specs they reproduce (png_spec_supported(), pngwrite.h).
#include "pngchunks.h"

#include "texkit/core/strutil.h"
#include "texkit/io/pngwrite.h"

#include <zlib.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace texkit {

namespace pngwrite {

void put_u32(Bytes& b, uint32_t v) {
    const unsigned char x[4] = {(unsigned char)(v >> 24), (unsigned char)(v >> 16),
                                (unsigned char)(v >> 8), (unsigned char)v};
    b.insert(b.end(), x, x + 4);
}

// A chunk: length, type, data, CRC of type and data.
void append_chunk(Bytes& out, const char* type, const Bytes& data) {
    put_u32(out, uint32_t(data.size()));
    const size_t at = out.size();
    out.insert(out.end(), type, type + 4);
    out.insert(out.end(), data.begin(), data.end());
    put_u32(out, uint32_t(crc32(0L, out.data() + at, uInt(out.size() - at))));
}

namespace {

void put_u16(Bytes& b, unsigned v) {
    b.push_back((unsigned char)(v >> 8));
    b.push_back((unsigned char)v);
}

int png_color_type(int nchannels) {
    static const int kTypes[4] = {0, 4, 2, 6};  // grey, grey+alpha, RGB, RGBA
    return kTypes[nchannels - 1];
}

void append_ihdr(Bytes& out, const ImageSpec& spec) {
    Bytes d;
    put_u32(d, uint32_t(spec.width));
    put_u32(d, uint32_t(spec.height));
    d.push_back(spec.format == TypeDesc::UINT16 ? 16 : 8);
    d.push_back((unsigned char)png_color_type(spec.nchannels));
    d.push_back(0);  // deflate
    d.push_back(0);  // adaptive filtering
    d.push_back(0);  // not interlaced
    append_chunk(out, "IHDR", d);
}

void append_gama(Bytes& out, float file_gamma) {
    Bytes d;
    put_u32(d, uint32_t(std::floor(100000.0 * double(file_gamma) + 0.5)));  // libpng's png_fixed
    append_chunk(out, "gAMA", d);
}

// The gamma OpenImageIO 2.4 writes for "GammaCorrected<g>" or "Gamma<g>":
// g when it is sane, else the spec's oiio:Gamma.
float named_gamma(const ImageSpec& spec, const std::string& cs) {
    const size_t skip = istarts_with(cs, "GammaCorrected") ? 14 : 5;
    const float g = std::strtof(cs.c_str() + skip, nullptr);
    if (g >= 0.01f && g <= 10.0f)
        return g;
    return spec.get_float_attribute("oiio:Gamma", 1.0f);
}

// gAMA, sRGB and cHRM as OpenImageIO 2.4 derives them from oiio:ColorSpace
// (libpng writes them in that order).
void append_colour_chunks(Bytes& out, const ImageSpec& spec) {
    const std::string cs = spec.get_string_attribute("oiio:ColorSpace");
    if (iequals(cs, "Linear")) {
        append_gama(out, 1.0f);
    } else if (istarts_with(cs, "Gamma")) {
        append_gama(out, 1.0f / named_gamma(spec, cs));
    } else if (iequals(cs, "sRGB")) {
        // png_set_sRGB_gAMA_and_cHRM(..., PNG_sRGB_INTENT_ABSOLUTE)
        append_gama(out, 0.45455f);
        append_chunk(out, "sRGB", Bytes{3});
        Bytes d;
        for (uint32_t v : {31270u, 32900u, 64000u, 33000u, 30000u, 60000u, 15000u, 6000u})
            put_u32(d, v);
        append_chunk(out, "cHRM", d);
    }
}

void append_offs(Bytes& out, const ImageSpec& spec) {
    Bytes d;
    put_u32(d, uint32_t(int32_t(spec.x)));
    put_u32(d, uint32_t(int32_t(spec.y)));
    d.push_back(0);  // in pixels
    append_chunk(out, "oFFs", d);
}

// DateTime "YYYY:MM:DD hh:mm:ss" as tIME; libpng ignores an invalid time.
void append_time(Bytes& out, const std::string& s) {
    int y, mo, d, h, mi, sec;
    if (std::sscanf(s.c_str(), "%4d:%02d:%02d %02d:%02d:%02d", &y, &mo, &d, &h, &mi, &sec) != 6)
        return;
    if (mo < 1 || mo > 12 || d < 1 || d > 31 || h < 0 || h > 23 || mi < 0 || mi > 59 || sec < 0 ||
        sec > 60)
        return;
    Bytes b;
    put_u16(b, unsigned(y));
    for (int v : {mo, d, h, mi, sec})
        b.push_back((unsigned char)v);
    append_chunk(out, "tIME", b);
}

// libpng's png_check_keyword: printable Latin-1 kept, runs of anything else
// one space, no leading or trailing space, at most 79 bytes.
std::string png_keyword(const std::string& key) {
    std::string k;
    bool space = true;  // drops leading spaces
    for (unsigned char ch : key) {
        if (ch == 0 || k.size() >= 79)
            break;
        if ((ch > 32 && ch <= 126) || ch >= 161) {
            k += char(ch);
            space = false;
        } else if (!space) {
            k += ' ';
            space = true;
        }
    }
    if (!k.empty() && space)
        k.pop_back();
    return k;
}

// String attributes that OpenImageIO 2.4 writes as no tEXt (DateTime is tIME).
bool no_text(const std::string& name) {

    return iequals(name, "planarconfig") || iequals(name, "compression") ||
           iequals(name, "ResolutionUnit") || iequals(name, "DateTime");
}

// The tEXt keyword OpenImageIO 2.4 gives a string attribute.
std::string text_keyword(const std::string& name) {

    if (iequals(name, "Artist"))
        return "Author";
    if (iequals(name, "name") || iequals(name, "DocumentName"))
        return "Title";
    if (iequals(name, "description") || iequals(name, "ImageDescription"))
        return "Description";
    return png_keyword(name);
}

void append_texts(Bytes& out, const ImageSpec& spec) {
    for (const auto& p : spec.extra_attribs) {
        if (p.type() != TypeDesc::STRING)
            continue;
        if (no_text(p.name()))
            continue;
        const std::string key = text_keyword(p.name());
        const char* text = *static_cast<const char* const*>(p.data());
        Bytes d(key.begin(), key.end());
        d.push_back(0);
        if (text)
            d.insert(d.end(), text, text + std::strlen(text));
        append_chunk(out, "tEXt", d);
    }
}

bool type_supported(TypeDesc t) {
    return t == TypeDesc::UINT8 || t == TypeDesc::UINT16;
}

}  // namespace

// Signature and every chunk before IDAT, in libpng's order.
Bytes header_bytes(const ImageSpec& spec) {
    Bytes out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    append_ihdr(out, spec);
    append_colour_chunks(out, spec);
    append_offs(out, spec);
    // (The epoch is output_datetime()'s "no date known": PNG needs no
    // stand-in against a clock, and pngcheck refuses a tIME of 1970.)
    const std::string dt = spec.get_string_attribute("DateTime");
    if (!dt.empty() && dt != "1970:01:01 00:00:00")
        append_time(out, dt);
    append_texts(out, spec);
    return out;
}

}  // namespace pngwrite

using pngwrite::no_text;
using pngwrite::text_keyword;
using pngwrite::type_supported;

bool png_spec_supported(const ImageSpec& spec) {
    if (spec.nchannels < 1 || spec.nchannels > 4 || !type_supported(spec.format) ||
        spec.width < 1 || spec.height < 1 || spec.depth > 1)
        return false;
    for (const char* name : {"ICCProfile", "XResolution", "YResolution", "PixelAspectRatio"})
        if (spec.extra_attribs.contains(name))
            return false;
    // libpng refuses a keyword that its rules leave empty.
    for (const auto& p : spec.extra_attribs)
        if (p.type() == TypeDesc::STRING && !no_text(p.name()) &&
            text_keyword(p.name()).empty())
            return false;
    return true;
}

}  // namespace texkit
