// Private to the readers (imageio.cpp, sourcecodes.cpp, decoder.cpp,
// inputs.cpp): a file opened for reading, its header read and checked, its
// colour decided (imageio.cpp).
#pragma once

#include "texkit/io/codec.h"
#include "texkit/io/imageio.h"

#include <memory>
#include <string>

namespace texkit::imageio {

// What read_image() and SourceCodes::read() decide from the header.
struct OpenedInput {
    std::unique_ptr<ImageInput> in;
    ImageSpec spec;
    std::string from;        // the file's colour space ("" for data)
    bool convert = false;    // from != linear
    bool unassociated = false;
};

// Opens subimage opts.subimage of path (checked first, inputcheck.h), its
// header checked against opts.limits, and decides its colour: opts'
// colour space, else the file's (file_colorspace()); none for data. Throws
// Error(path, ...), or UsageError("--colorspace", ...) for a name the
// config does not know.
OpenedInput open_input(const std::string& path, const ColorConfig& config, const ReadOptions& opts);

// texkit attributes that a TIFF carries in its ImageDescription, one
// "name=value" a line, made attributes again (what read_spec() gives).
void merge_description_attributes(ImageSpec& spec);

// What the file said about itself into *info (nothing when info is null);
// counts its MIP levels.
void fill_info(OpenedInput& r, SourceInfo* info);

}  // namespace texkit::imageio
