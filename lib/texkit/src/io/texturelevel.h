// Private to texturewriter.cpp and cascadewriters.cpp: a tiled texture's
// level spec and the choice of TIFF writer (texturewriter.cpp).
#pragma once

#include "texkit/core/rows.h"
#include "texkit/core/spec.h"
#include "texkit/io/imageio.h"

#include <string>

namespace texkit::imageio {

// The spec of one level of a tiled texture, as OpenImageIO's writers want it.
ImageSpec texture_level_spec(const RowSource& img, const TextureWriteOptions& opts,
                             const std::string& format, bool first_level);

// TEXKIT_TIFF_WRITER=oiio writes tiled TIFF through OpenImageIO's own writer,
// one tile at a time: the reference the parallel writer is tested against.
bool oiio_tiff_forced();

}  // namespace texkit::imageio
