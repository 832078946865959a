// Private to imageio.cpp and inputcheck.cpp: what is checked of an input
// before a codec opens it and once its header is read (inputcheck.cpp).
#pragma once

#include "texkit/core/limits.h"
#include "texkit/core/spec.h"

#include <string>

namespace texkit::imageio {

// Stat-level checks first, so the messages are plain: a FIFO or a device
// is refused before anything opens it (it would block, or never end). A
// GIF's canvas is checked against the limits before OpenImageIO 2.4 opens
// it: its reader allocates the canvas first, and a hostile screen size ends
// in an uncaught std::length_error inside it (found by fuzzing).
void check_input_file(const std::string& path, const Limits& lim = Limits{});

// Throws Error(path, ...) unless the header's image is within the limits
// (each message names its override) and is a flat 2-D image.
void check_limits(const std::string& path, const ImageSpec& spec, const Limits& lim);

}  // namespace texkit::imageio
