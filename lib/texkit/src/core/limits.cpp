#include "texkit/core/limits.h"

#include <charconv>

namespace texkit {

namespace {

struct LimitKey {
    const char* key;
    int64_t Limits::*field;
    int64_t unit;  // the value given times this
};

const LimitKey kKeys[] = {{"channels", &Limits::max_channels, 1},
                          {"pixels-per-byte", &Limits::max_pixels_per_byte, 1},
                          {"json-depth", &Limits::max_json_depth, 1},
                          {"scene-mib", &Limits::max_scene_bytes, int64_t(1) << 20},
                          {"face-vertices", &Limits::max_face_vertices, 1},
                          {"line-mib", &Limits::max_line_bytes, int64_t(1) << 20}};

}  // namespace

const char* limit_keys() {
    return "channels (1024), pixels-per-byte (10000), json-depth (128), scene-mib (64), face-vertices (65536), "
           "line-mib (1)";
}

std::string parse_limit(const std::string& key_value, Limits& limits) {
    const size_t eq = key_value.find('=');
    const std::string key = key_value.substr(0, eq);
    for (const LimitKey& k : kKeys) {
        if (key != k.key)
            continue;
        if (eq == std::string::npos)
            return "give " + key + "=N";
        const char* b = key_value.data() + eq + 1;
        const char* e = key_value.data() + key_value.size();
        int64_t n = 0;
        const auto r = std::from_chars(b, e, n);
        const int64_t most = (int64_t(1) << 40) / k.unit;
        if (r.ec != std::errc() || r.ptr != e || n < 1 || n > most)
            return "'" + key_value + "': " + key + " must be a whole number from 1 to " + std::to_string(most);
        limits.*k.field = n * k.unit;
        return "";
    }
    return "'" + key + "' is not a limit; the limits are " + limit_keys();
}

}  // namespace texkit
