// Which codec opens a file: texkit's own for the formats it reads itself
// (PNG and TIFF; codec.h), OpenImageIO's plugin for the rest (oiioplugin.h).
#pragma once

#include "texkit/io/codec.h"

#include <cstddef>
#include <memory>
#include <string>

namespace texkit {

// What texkit reads and writes itself, for --version -v: "png (libspng;
// texkit's writer), ...".
std::string native_codecs();

// Opens path for reading. unassociated: keep alpha as the file stores it
// (OpenImageIO's "oiio:UnassociatedAlpha" hint; the spec then says so).
// Throws Error(path, "cannot read: ...") when no codec can open it.
std::unique_ptr<ImageInput> open_image_input(const std::string& path, bool unassociated);

// A writer for a file name (its extension) or a format name, through the
// plugin. Throws UsageError(final_path, ...) when there is none.
std::unique_ptr<ImageOutput> create_image_output(const std::string& name, const std::string& final_path);

// The OpenImageIO format name that a file name's extension says ("png",
// "openexr", "tiff", "jpeg", "hdr", "targa", ...), "" for one it does not know.
std::string format_for_name(const std::string& name);

// n values of type `from` into type `to`, as OpenImageIO converts them:
// the same type is copied, integer codes to float are code * (1 / max),
// half to float exactly. False for other pairs.
bool convert_values(TypeDesc from, const void* src, TypeDesc to, void* dst, size_t n);

// Channels [chbegin, chend) of npixels packed pixels of nchannels values of
// type `from`, as type `to`, packed (convert_values' rules).
bool convert_pixels(TypeDesc from, const void* src, int nchannels, int chbegin, int chend, TypeDesc to,
                    void* dst, size_t npixels);

}  // namespace texkit
