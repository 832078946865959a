#include "texkit/core/spec.h"

#include <cstdio>
#include <cstring>
#include <mutex>
#include <set>
#include <strings.h>

#include <Imath/half.h>

namespace texkit {

// ---- TypeDesc ----

size_t TypeDesc::basesize() const {
    static const unsigned char sizes[LASTBASE] = {0, 0, 1, 1, 2, 2, 4, 4, 8, 8, 2, 4, 8,
                                                  sizeof(char*), sizeof(void*)};
    return basetype < LASTBASE ? sizes[basetype] : 0;
}

bool TypeDesc::is_signed() const {
    return basetype == INT8 || basetype == INT16 || basetype == INT32 || basetype == INT64 ||
           is_floating_point();
}

namespace {

const char* const kBaseNames[TypeDesc::LASTBASE] = {
    "unknown", "void", "uint8", "int8", "uint16", "int16", "uint", "int",
    "uint64", "int64", "half", "float", "double", "string", "pointer"};
const char* const kBaseCodes[TypeDesc::LASTBASE] = {"unknown", "void", "uc", "c", "us", "s", "ui", "i",
                                                    "ull", "ll", "h", "f", "d", "str", "ptr"};

// The words of compound types, made once each and kept for the process.
const char* intern(const std::string& s) {
    static std::mutex mutex;
    static std::set<std::string> words;
    std::lock_guard<std::mutex> lock(mutex);
    return words.insert(s).first->c_str();
}

// OpenImageIO 2.4's words (test_spec checks them against its c_str()):
// float2, float3i, matrixd, color, colorh, point2, rational2i, box2i, ...
std::string compound_name(const TypeDesc& t) {
    const int base = t.basetype < TypeDesc::LASTBASE ? t.basetype : 0;
    const std::string code = t.basetype == TypeDesc::FLOAT ? "" : kBaseCodes[base];
    if (t.aggregate == TypeDesc::SCALAR)
        return kBaseNames[base];
    if (t.vecsemantics == TypeDesc::NOSEMANTICS) {
        switch (t.aggregate) {
        case TypeDesc::VEC2: return "float2" + code;
        case TypeDesc::VEC3: return "float3" + code;
        case TypeDesc::VEC4: return "float4" + code;
        case TypeDesc::MATRIX33: return "matrix33" + code;
        case TypeDesc::MATRIX44: return "matrix" + code;
        default: return kBaseNames[base];
        }
    }
    static const char* const sem[] = {"", "color", "point", "vector", "normal",
                                      "timecode", "keycode", "rational", "box"};
    std::string r = t.vecsemantics <= TypeDesc::BOX ? sem[t.vecsemantics] : "";
    if (t.aggregate == TypeDesc::VEC2)
        r += "2";
    else if (t.aggregate == TypeDesc::VEC4)
        r += "4";
    else if (t.aggregate == TypeDesc::VEC3 && t.vecsemantics == TypeDesc::BOX)
        r += "3";
    return r + code;
}

}  // namespace

const char* TypeDesc::c_str() const {
    if (arraylen == 0 && aggregate == SCALAR && basetype < LASTBASE)
        return kBaseNames[basetype];
    if (*this == TypeTimeCode)
        return "timecode";
    if (*this == TypeKeyCode)
        return "keycode";
    std::string s = compound_name(*this);
    if (vecsemantics == BOX && arraylen == 2)
        return intern(s);
    if (arraylen > 0)
        s += "[" + std::to_string(arraylen) + "]";
    else if (arraylen < 0)
        s += "[]";
    return intern(s);
}

// ---- ParamValue ----

ParamValue::ParamValue(std::string name, TypeDesc type, int nvalues, const void* data)
    : name_(std::move(name)), type_(type), nvalues_(nvalues) {
    if (type_.basetype == TypeDesc::STRING) {
        const size_t n = type_.basevalues() * size_t(nvalues_);
        const char* const* s = static_cast<const char* const*>(data);
        for (size_t i = 0; i < n; ++i)
            strings_.emplace_back(s && s[i] ? s[i] : "");
        refresh_pointers();
        return;
    }
    bytes_.resize(datasize());
    if (data && !bytes_.empty())
        std::memcpy(bytes_.data(), data, bytes_.size());
}

ParamValue::ParamValue(std::string name, int value) : ParamValue(std::move(name), TypeInt, 1, &value) {}
ParamValue::ParamValue(std::string name, float value) : ParamValue(std::move(name), TypeFloat, 1, &value) {}
ParamValue::ParamValue(std::string name, const std::string& value)
    : name_(std::move(name)), type_(TypeString), nvalues_(1), strings_{value} {
    refresh_pointers();
}

ParamValue::ParamValue(const ParamValue& o)
    : name_(o.name_), type_(o.type_), nvalues_(o.nvalues_), bytes_(o.bytes_), strings_(o.strings_) {
    refresh_pointers();
}
ParamValue& ParamValue::operator=(const ParamValue& o) {
    if (this != &o) {
        name_ = o.name_;
        type_ = o.type_;
        nvalues_ = o.nvalues_;
        bytes_ = o.bytes_;
        strings_ = o.strings_;
        refresh_pointers();
    }
    return *this;
}
ParamValue::ParamValue(ParamValue&& o) noexcept
    : name_(std::move(o.name_)), type_(o.type_), nvalues_(o.nvalues_), bytes_(std::move(o.bytes_)),
      strings_(std::move(o.strings_)), pointers_(std::move(o.pointers_)) {}
ParamValue& ParamValue::operator=(ParamValue&& o) noexcept {
    name_ = std::move(o.name_);
    type_ = o.type_;
    nvalues_ = o.nvalues_;
    bytes_ = std::move(o.bytes_);
    strings_ = std::move(o.strings_);
    pointers_ = std::move(o.pointers_);
    return *this;
}

void ParamValue::refresh_pointers() {
    pointers_.clear();
    for (const std::string& s : strings_)
        pointers_.push_back(s.c_str());
}

const void* ParamValue::data() const {
    return type_.basetype == TypeDesc::STRING ? static_cast<const void*>(pointers_.data())
                                              : static_cast<const void*>(bytes_.data());
}

namespace {

// Value i of a numeric parameter as a double (false for strings and pointers).
bool numeric_value(TypeDesc t, const unsigned char* p, size_t i, double& v) {
    switch (t.basetype) {
    case TypeDesc::UINT8: v = p[i]; return true;
    case TypeDesc::INT8: v = reinterpret_cast<const int8_t*>(p)[i]; return true;
    case TypeDesc::UINT16: v = reinterpret_cast<const uint16_t*>(p)[i]; return true;
    case TypeDesc::INT16: v = reinterpret_cast<const int16_t*>(p)[i]; return true;
    case TypeDesc::UINT32: v = reinterpret_cast<const uint32_t*>(p)[i]; return true;
    case TypeDesc::INT32: v = reinterpret_cast<const int32_t*>(p)[i]; return true;
    case TypeDesc::UINT64: v = double(reinterpret_cast<const uint64_t*>(p)[i]); return true;
    case TypeDesc::INT64: v = double(reinterpret_cast<const int64_t*>(p)[i]); return true;
    case TypeDesc::HALF: v = float(reinterpret_cast<const Imath::half*>(p)[i]); return true;
    case TypeDesc::FLOAT: v = reinterpret_cast<const float*>(p)[i]; return true;
    case TypeDesc::DOUBLE: v = reinterpret_cast<const double*>(p)[i]; return true;
    default: return false;
    }
}

}  // namespace

std::string ParamValue::get_string(int maxsize) const {
    if (type_.basetype == TypeDesc::STRING && strings_.size() == 1)
        return strings_[0];
    const size_t n = std::min(type_.basevalues() * size_t(nvalues_), size_t(maxsize));
    std::string out;
    for (size_t i = 0; i < n; ++i) {
        if (i)
            out += ", ";
        double v = 0;
        if (type_.basetype == TypeDesc::STRING) {
            out += strings_[i];
        } else if (numeric_value(type_, bytes_.data(), i, v)) {
            char buf[64];
            if (type_.is_floating_point())
                std::snprintf(buf, sizeof buf, "%g", v);
            else
                std::snprintf(buf, sizeof buf, "%lld", static_cast<long long>(v));
            out += buf;
        }
    }
    return out;
}

int ParamValue::get_int(int defaultval) const {
    double v = 0;
    if (nvalues_ > 0 && !type_.is_floating_point() && numeric_value(type_, bytes_.data(), 0, v))
        return int(v);
    if (type_.basetype == TypeDesc::STRING && !strings_.empty()) {
        const std::string& s = strings_[0];
        char* end = nullptr;
        const long r = std::strtol(s.c_str(), &end, 10);
        if (!s.empty() && end && *end == '\0')
            return int(r);
    }
    return defaultval;
}

float ParamValue::get_float(float defaultval) const {
    double v = 0;
    if (nvalues_ > 0 && numeric_value(type_, bytes_.data(), 0, v))
        return float(v);
    if (type_.basetype == TypeDesc::STRING && !strings_.empty()) {
        const std::string& s = strings_[0];
        char* end = nullptr;
        const float r = std::strtof(s.c_str(), &end);
        if (!s.empty() && end && *end == '\0')
            return r;
    }
    return defaultval;
}

// ---- ParamValueList ----

namespace {

bool same_name(const std::string& a, const std::string& b, bool casesensitive) {
    return casesensitive ? a == b : (a.size() == b.size() && ::strcasecmp(a.c_str(), b.c_str()) == 0);
}

}  // namespace

ParamValueList::iterator ParamValueList::find(const std::string& name, TypeDesc type, bool casesensitive) {
    for (auto it = begin(); it != end(); ++it)
        if (same_name(it->name(), name, casesensitive) && (type.is_unknown() || type == it->type()))
            return it;
    return end();
}

ParamValueList::const_iterator ParamValueList::find(const std::string& name, TypeDesc type,
                                                    bool casesensitive) const {
    for (auto it = begin(); it != end(); ++it)
        if (same_name(it->name(), name, casesensitive) && (type.is_unknown() || type == it->type()))
            return it;
    return end();
}

void ParamValueList::remove(const std::string& name, TypeDesc type, bool casesensitive) {
    auto it = find(name, type, casesensitive);
    if (it != end())
        erase(it);
}

void ParamValueList::add_or_replace(const ParamValue& p, bool casesensitive) {
    auto it = find(p.name(), TypeUnknown, casesensitive);
    if (it != end())
        *it = p;
    else
        push_back(p);
}

std::string ParamValueList::get_string(const std::string& name, const std::string& defaultval,
                                       bool casesensitive) const {
    auto it = find(name, TypeUnknown, casesensitive);
    return it != end() ? it->get_string() : defaultval;
}

int ParamValueList::get_int(const std::string& name, int defaultval, bool casesensitive) const {
    auto it = find(name, TypeUnknown, casesensitive);
    return it != end() ? it->get_int(defaultval) : defaultval;
}

float ParamValueList::get_float(const std::string& name, float defaultval, bool casesensitive) const {
    auto it = find(name, TypeUnknown, casesensitive);
    return it != end() ? it->get_float(defaultval) : defaultval;
}

// ---- ImageSpec ----

ImageSpec::ImageSpec(int w, int h, int n, TypeDesc fmt)
    : width(w), height(h), full_width(w), full_height(h), full_depth(1), nchannels(n), format(fmt) {
    default_channel_names();
}

void ImageSpec::default_channel_names() {
    channelnames.clear();
    alpha_channel = -1;
    z_channel = -1;
    if (nchannels == 1) {
        channelnames = {"Y"};
        return;
    }
    static const char* const rgba[] = {"R", "G", "B", "A"};
    for (int c = 0; c < nchannels; ++c)
        channelnames.push_back(c < 4 ? std::string(rgba[c]) : "channel" + std::to_string(c));
    if (nchannels >= 4)
        alpha_channel = 3;
}

size_t ImageSpec::pixel_bytes(bool native) const {
    if (!native || channelformats.empty())
        return format.size() * size_t(nchannels);
    size_t n = 0;
    for (const TypeDesc& t : channelformats)
        n += t.size();
    return n;
}

const ParamValue* ImageSpec::find_attribute(const std::string& name, TypeDesc type, bool casesensitive) const {
    auto it = extra_attribs.find(name, type, casesensitive);
    return it != extra_attribs.end() ? &*it : nullptr;
}

std::string ImageSpec::get_string_attribute(const std::string& name, const std::string& defaultval) const {
    const ParamValue* p = find_attribute(name, TypeString);
    return p ? p->get_ustring() : defaultval;
}

int ImageSpec::get_int_attribute(const std::string& name, int defaultval) const {
    const ParamValue* p = find_attribute(name);
    return p ? p->get_int(defaultval) : defaultval;
}

// (OpenImageIO's: only a single floating-point value, never an integer.)
float ImageSpec::get_float_attribute(const std::string& name, float defaultval) const {
    const ParamValue* p = find_attribute(name);
    if (!p || !p->type().is_floating_point() || p->type().aggregate != TypeDesc::SCALAR)
        return defaultval;
    return p->get_float(defaultval);
}

}  // namespace texkit
