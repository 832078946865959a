#include "texkit/core/parse.h"

#include "texkit/core/error.h"

#include <cmath>
#include <sstream>

namespace texkit {

Imath::V3d parse_vec3(const std::string& text, const std::string& option, const std::string& expected) {
    double v[3];
    char c1 = 0, c2 = 0, extra = 0;
    std::istringstream in(text);
    in >> v[0] >> c1 >> v[1] >> c2 >> v[2];
    if (!in || c1 != ',' || c2 != ',' || (in >> extra) || !std::isfinite(v[0]) ||
        !std::isfinite(v[1]) || !std::isfinite(v[2]))
        throw UsageError(option, "'" + text + "' is not " + expected);
    return {v[0], v[1], v[2]};
}

}  // namespace texkit
