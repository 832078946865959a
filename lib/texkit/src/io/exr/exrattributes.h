// Private to exrheader.cpp and exrattributes.cpp: OpenImageIO 2.4's
// put_parameter (src/openexr.imageio/exroutput.cpp), which puts one
// attribute of a spec into an OpenEXR header (exrattributes.cpp).
#pragma once

#include "texkit/core/spec.h"

#include <OpenEXR/ImfHeader.h>

#include <string>

namespace texkit::exrheader {

// put_parameter: the attribute under OpenEXR's name, or not at all (false:
// not written).
bool put_parameter(const std::string& name, TypeDesc type, const void* data, Imf::Header& header);

}  // namespace texkit::exrheader
