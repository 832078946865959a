// A TIFF directory's tags as OpenImageIO 2.4's TIFF reader reads them
// (src/tiff.imageio/tiffinput.cpp: find_tag(), safe_tiffgetfield(),
// tiff_get_string_field()).
#include "tifftags.h"

#include <cstring>
#include <string>

namespace texkit::tiffread {

namespace {

const TIFFField* any_field(TIFF* tif, uint32_t tag) { return TIFFFindField(tif, tag, TIFF_ANY); }

// A field TIFFGetField hands back without a count (OpenImageIO's
// safe_tiffgetfield() condition).
bool plain_field(const TIFFField* f) { return f && !TIFFFieldPassCount(f) && TIFFFieldReadCount(f) > 0; }

// tiff_get_string_field(): whether the tag is set, and its text.
bool get_string(TIFF* tif, uint32_t tag, std::string& out) {
    const TIFFField* f = any_field(tif, tag);
    if (!f)
        return false;
    const TIFFDataType dt = TIFFFieldDataType(f);
    const int pass = TIFFFieldPassCount(f), rc = TIFFFieldReadCount(f);
    char* s = nullptr;
    uint32_t count = 0;
    int ok = 0;
    if (dt == TIFF_ASCII && pass && rc == TIFF_VARIABLE) {
        uint16_t shortcount = 0;
        ok = TIFFGetField(tif, tag, &shortcount, &s);
        count = shortcount;
    } else if (dt == TIFF_ASCII && pass && rc == TIFF_VARIABLE2) {
        ok = TIFFGetField(tif, tag, &count, &s);
    } else if (rc > 0) {
        ok = TIFFGetField(tif, tag, &s);
        count = uint32_t(rc);
    } else if (dt == TIFF_ASCII) {
        ok = TIFFGetField(tif, tag, &s);
        if (ok && s && *s)
            count = uint32_t(std::strlen(s));
    }
    out.clear();
    if (ok && s && *s) {
        out.assign(s, count);
        while (!out.empty() && out.back() == '\0')
            out.pop_back();
    }
    return ok != 0;
}

void get_short_attribute(TIFF* tif, ImageSpec& spec, const char* name, uint32_t tag) {
    const TIFFField* f = any_field(tif, tag);
    // Only a single SHORT is taken (OpenImageIO checks the type first).
    if (!plain_field(f) || TIFFFieldDataType(f) != TIFF_SHORT || TIFFFieldReadCount(f) != 1)
        return;
    uint16_t s[2] = {0, 0};
    if (TIFFGetField(tif, tag, s))
        spec.attribute(name, int(s[0]));
}

void get_float_attribute(TIFF* tif, ImageSpec& spec, const char* name, uint32_t tag) {
    float f[16] = {0};
    if (plain_field(any_field(tif, tag)) && TIFFGetField(tif, tag, f))
        spec.attribute(name, f[0]);
}

}  // namespace

void get_int_attribute(TIFF* tif, ImageSpec& spec, const char* name, uint32_t tag) {
    int i = 0;
    if (plain_field(any_field(tif, tag)) && TIFFGetField(tif, tag, &i))
        spec.attribute(name, i);
}

void get_matrix_attribute(TIFF* tif, ImageSpec& spec, const char* name, uint32_t tag) {
    float* f = nullptr;
    if (plain_field(any_field(tif, tag)) && TIFFGetField(tif, tag, &f) && f)
        spec.attribute(name, TypeMatrix, f);
}

// OpenImageIO's find_tag(): the tag as the table's type says, if libtiff
// describes it with that type.
void find_tag(TIFF* tif, ImageSpec& spec, const TagInfo& t) {
    if (!TIFFFindField(tif, t.tag, t.type))
        return;
    if (t.type == TIFF_ASCII) {
        std::string s;
        if (get_string(tif, t.tag, s) && !s.empty())  // (an empty text is no attribute)
            spec.attribute(t.name, s);
    } else if (t.type == TIFF_SHORT) {
        get_short_attribute(tif, spec, t.name, t.tag);
    } else if (t.type == TIFF_LONG) {
        get_int_attribute(tif, spec, t.name, t.tag);
    } else if (t.type == TIFF_RATIONAL || t.type == TIFF_SRATIONAL || t.type == TIFF_FLOAT ||
               t.type == TIFF_DOUBLE) {
        get_float_attribute(tif, spec, t.name, t.tag);
    }
}

TypeDesc pixel_type(int bits, int sampleformat) {
    if (sampleformat == SAMPLEFORMAT_UINT)
        return bits == 8 ? TypeUInt8 : bits == 16 ? TypeUInt16 : bits == 32 ? TypeUInt : TypeUnknown;
    if (sampleformat == SAMPLEFORMAT_IEEEFP)
        return bits == 16 ? TypeHalf : bits == 32 ? TypeFloat : TypeUnknown;
    return TypeUnknown;
}

}  // namespace texkit::tiffread
