// OpenImageIO as a plugin: everything that needs libOpenImageIO lives in
// texkit-oiio.so (src/plugin/oiio.cpp), loaded with dlopen the first time a
// file needs it: a format texkit's own codecs do not read or write, or a
// variant they decline. The tools themselves link no OpenImageIO, so they
// start in milliseconds.
//
// The plugin is looked for at one fixed place relative to the executable
// (TEXKIT_PLUGIN_RELDIR, the install's relative path from bin to
// lib/texkit; the build tree has the same layout). Never the current
// folder, never a path an environment variable could point elsewhere.
#pragma once

#include "texkit/io/codec.h"

#include <memory>
#include <string>
#include <vector>

namespace texkit {

// What the plugin gives: a table of functions, texkit's types both ways.
// No exception crosses it; failures come back as null and an error.
struct OiioPlugin {
    static constexpr int kAbi = 1;
    int abi = kAbi;
    const char* (*version)();  // OpenImageIO's version string
    // The file opened by OpenImageIO's reader for it (hints: OpenImageIO's
    // configuration hints, or null); null and error set on failure.
    std::unique_ptr<ImageInput> (*open_input)(const std::string& path, const ImageSpec* hints,
                                              std::string& error);
    // A writer for a file name (by its extension) or a format name; null
    // and error set when OpenImageIO has none.
    std::unique_ptr<ImageOutput> (*create_output)(const std::string& name, std::string& error);
    // The bytes OpenImageIO's OpenEXR writer puts before the first chunk
    // for these parts; empty on failure. exrwrite.cpp asks for them only
    // for the specs native_exr_header() (exrheader.h) leaves alone.
    std::vector<unsigned char> (*exr_header)(const std::vector<ImageSpec>& parts,
                                             const std::string& scratch_path);
};

// The entry point the plugin exports.
extern "C" typedef const OiioPlugin* (*OiioPluginEntry)();
#define TEXKIT_OIIO_PLUGIN_ENTRY "texkit_oiio_plugin"

// Where the plugin is looked for.
std::string oiio_plugin_path();
// The plugin, loaded on first use; null when it is missing or broken
// (oiio_plugin_error() says why).
const OiioPlugin* oiio_plugin();
std::string oiio_plugin_error();
// The plugin, or throws Error(file, "is WHAT, which texkit reads through
// OpenImageIO's plugin: not found at PATH ...").
const OiioPlugin& require_oiio_plugin(const std::string& file, const std::string& what);

}  // namespace texkit
