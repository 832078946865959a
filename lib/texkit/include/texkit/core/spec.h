// What an image file says about itself: its size, channels, pixel type,
// tiles and named attributes. texkit's own, with the fields, the attribute
// names and the lookup rules of OpenImageIO's ImageSpec and ParamValueList,
// so that every codec (texkit's and the OpenImageIO plugin's) describes a
// file the same way and nothing downstream depends on which one read it.
//
// An attribute is a name, a TypeDesc and its values. ImageSpec finds its
// attributes by name ignoring case, as OpenImageIO does; ParamValueList by
// the exact name unless told otherwise.
#pragma once

#include "texkit/core/typedesc.h"

#include <cstdint>
#include <string>
#include <vector>

namespace texkit {

class ParamValue {
public:
    ParamValue() = default;
    // Copies nvalues values of type from data. For STRING, data points at
    // nvalues `const char*` (OpenImageIO's layout), or is a std::string via
    // the overload below.
    ParamValue(std::string name, TypeDesc type, int nvalues, const void* data);
    ParamValue(std::string name, int value);
    ParamValue(std::string name, float value);
    ParamValue(std::string name, const std::string& value);

    ParamValue(const ParamValue& o);
    ParamValue& operator=(const ParamValue& o);
    ParamValue(ParamValue&&) noexcept;
    ParamValue& operator=(ParamValue&&) noexcept;

    const std::string& name() const { return name_; }
    TypeDesc type() const { return type_; }
    int nvalues() const { return nvalues_; }
    // The values: for STRING an array of `const char*`, as OpenImageIO gives it.
    const void* data() const;
    size_t datasize() const { return type_.size() * size_t(nvalues_); }

    // The value as text: a string itself, numbers as OpenImageIO prints
    // them ("%d", "%g", separated by ", "), up to maxsize values.
    std::string get_string(int maxsize = 64) const;
    // The first value converted, else defaultval.
    int get_int(int defaultval = 0) const;
    float get_float(float defaultval = 0.0f) const;
    // The i-th string of a STRING value.
    const std::string& get_ustring(int i = 0) const { return strings_[size_t(i)]; }

private:
    void refresh_pointers();
    std::string name_;
    TypeDesc type_;
    int nvalues_ = 0;
    std::vector<unsigned char> bytes_;     // the values, but strings
    std::vector<std::string> strings_;     // a STRING's values
    std::vector<const char*> pointers_;    // into strings_, for data()
};

class ParamValueList : public std::vector<ParamValue> {
public:
    iterator find(const std::string& name, TypeDesc type = TypeUnknown, bool casesensitive = true);
    const_iterator find(const std::string& name, TypeDesc type = TypeUnknown,
                        bool casesensitive = true) const;
    bool contains(const std::string& name, TypeDesc type = TypeUnknown, bool casesensitive = true) const {
        return find(name, type, casesensitive) != end();
    }
    void remove(const std::string& name, TypeDesc type = TypeUnknown, bool casesensitive = true);
    // Adds p, or replaces the attribute of the same name (and any type).
    void add_or_replace(const ParamValue& p, bool casesensitive = true);

    void attribute(const std::string& name, TypeDesc type, int nvalues, const void* value) {
        add_or_replace(ParamValue(name, type, nvalues, value));
    }
    void attribute(const std::string& name, TypeDesc type, const void* value) {
        attribute(name, type, 1, value);
    }
    void attribute(const std::string& name, int value) { add_or_replace(ParamValue(name, value)); }
    void attribute(const std::string& name, unsigned int value) { attribute(name, int(value)); }
    void attribute(const std::string& name, float value) { add_or_replace(ParamValue(name, value)); }
    void attribute(const std::string& name, const std::string& value) {
        add_or_replace(ParamValue(name, value));
    }
    void attribute(const std::string& name, const char* value) { attribute(name, std::string(value)); }

    std::string get_string(const std::string& name, const std::string& defaultval = {},
                           bool casesensitive = false) const;
    int get_int(const std::string& name, int defaultval = 0, bool casesensitive = false) const;
    float get_float(const std::string& name, float defaultval = 0.0f, bool casesensitive = false) const;
};

class ImageSpec {
public:
    int x = 0, y = 0, z = 0;                    // the data window's origin
    int width = 0, height = 0, depth = 1;       // its size
    int full_x = 0, full_y = 0, full_z = 0;     // the display window
    int full_width = 0, full_height = 0, full_depth = 0;
    int tile_width = 0, tile_height = 0, tile_depth = 1;  // 0: scanlines
    int nchannels = 0;
    TypeDesc format;                        // the pixel type (of every channel,
    std::vector<TypeDesc> channelformats;   //  unless these differ)
    std::vector<std::string> channelnames;
    int alpha_channel = -1;
    int z_channel = -1;
    bool deep = false;
    ParamValueList extra_attribs;

    ImageSpec() = default;
    explicit ImageSpec(TypeDesc format) : format(format) {}
    // A width x height image of nchannels of fmt, its channels named as
    // OpenImageIO names them (default_channel_names()).
    ImageSpec(int width, int height, int nchannels, TypeDesc fmt = TypeUInt8);

    // Y; R G; R G B; R G B A (alpha 3); then channel4, channel5, ...
    void default_channel_names();
    void set_format(TypeDesc fmt) {
        format = fmt;
        channelformats.clear();
    }
    TypeDesc channelformat(int c) const {
        return channelformats.empty() ? format : channelformats[size_t(c)];
    }

    size_t channel_bytes() const { return format.size(); }
    size_t pixel_bytes(bool native = false) const;
    size_t scanline_bytes(bool native = false) const { return pixel_bytes(native) * size_t(width); }
    size_t tile_pixels() const { return size_t(tile_width) * size_t(tile_height) * size_t(tile_depth); }
    size_t tile_bytes(bool native = false) const { return pixel_bytes(native) * tile_pixels(); }
    size_t image_pixels() const { return size_t(width) * size_t(height) * size_t(depth); }
    size_t image_bytes(bool native = false) const { return pixel_bytes(native) * image_pixels(); }

    // Attributes, by name ignoring case; setting one replaces any of that name.
    void attribute(const std::string& name, TypeDesc type, const void* value) {
        extra_attribs.add_or_replace(ParamValue(name, type, 1, value), false);
    }
    void attribute(const std::string& name, TypeDesc type, int nvalues, const void* value) {
        extra_attribs.add_or_replace(ParamValue(name, type, nvalues, value), false);
    }
    void attribute(const std::string& name, int value) { extra_attribs.add_or_replace(ParamValue(name, value), false); }
    void attribute(const std::string& name, unsigned int value) { attribute(name, int(value)); }
    void attribute(const std::string& name, float value) { extra_attribs.add_or_replace(ParamValue(name, value), false); }
    void attribute(const std::string& name, const std::string& value) {
        extra_attribs.add_or_replace(ParamValue(name, value), false);
    }
    void attribute(const std::string& name, const char* value) { attribute(name, std::string(value)); }
    void erase_attribute(const std::string& name) { extra_attribs.remove(name, TypeUnknown, false); }

    const ParamValue* find_attribute(const std::string& name, TypeDesc type = TypeUnknown,
                                     bool casesensitive = false) const;
    std::string get_string_attribute(const std::string& name, const std::string& defaultval = {}) const;
    int get_int_attribute(const std::string& name, int defaultval = 0) const;
    float get_float_attribute(const std::string& name, float defaultval = 0.0f) const;
};

}  // namespace texkit
