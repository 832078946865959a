// The codec interface: a file opened for reading (ImageInput) or writing
// (ImageOutput), by one of texkit's own codecs or by the OpenImageIO plugin
// (oiioplugin.h). The calls and their meaning are OpenImageIO's, so that
// imageio.cpp reads every format the same way: seek_subimage() chooses a
// subimage and MIP level, reads convert to the asked type as OpenImageIO
// converts (integers to float as code * (1/max)), and a false return
// leaves the reason in geterror().
#pragma once

#include "texkit/core/spec.h"

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace texkit {

class ImageInput {
public:
    virtual ~ImageInput() = default;
    // OpenImageIO's name of the format: "png", "tiff", "openexr", "jpeg", ...
    virtual const char* format_name() const = 0;
    // The spec of the current subimage and MIP level.
    virtual const ImageSpec& spec() const = 0;
    // Moves to (subimage, miplevel); false if the file has no such image.
    virtual bool seek_subimage(int subimage, int miplevel) = 0;
    // Scanlines [ybegin, yend) (counted from spec().y), channels
    // [chbegin, chend), as `format`, packed.
    virtual bool read_scanlines(int subimage, int miplevel, int ybegin, int yend, int chbegin,
                                int chend, TypeDesc format, void* data) = 0;
    // The whole image, channels [chbegin, chend), as `format`, packed.
    virtual bool read_image(int subimage, int miplevel, int chbegin, int chend, TypeDesc format,
                            void* data) = 0;
    // The reason for the last failure (and clears it).
    virtual std::string geterror() = 0;
};

// What texkit's own codecs share: the last failure, kept for geterror().
class CodecInput : public ImageInput {
public:
    std::string geterror() override {
        std::string e;
        e.swap(error_);
        return e;
    }

protected:
    bool fail(const std::string& e) {
        error_ = e;
        return false;
    }

private:
    std::string error_;
};

// A file of one image without MIP levels (PNG, JPEG, HDR): the whole image
// is every scanline.
class SingleImageInput : public CodecInput {
public:
    bool seek_subimage(int subimage, int miplevel) override { return subimage == 0 && miplevel == 0; }
    bool read_image(int subimage, int miplevel, int chbegin, int chend, TypeDesc format, void* data) override {
        return read_scanlines(subimage, miplevel, spec().y, spec().y + spec().height, chbegin, chend, format, data);
    }
};

class ImageOutput {
public:
    enum OpenMode { Create, AppendSubimage, AppendMIPLevel };
    virtual ~ImageOutput() = default;
    virtual const char* format_name() const = 0;
    // OpenImageIO's feature words: "tiles", "mipmap", "multiimage", ...
    virtual bool supports(const std::string& feature) const = 0;
    virtual bool open(const std::string& path, const ImageSpec& spec, OpenMode mode = Create) = 0;
    virtual bool open(const std::string& path, int subimages, const ImageSpec* specs) = 0;
    virtual const ImageSpec& spec() const = 0;
    virtual bool write_image(TypeDesc format, const void* data) = 0;
    virtual bool write_tile(int x, int y, int z, TypeDesc format, const void* data) = 0;
    virtual bool write_tiles(int xbegin, int xend, int ybegin, int yend, int zbegin, int zend,
                             TypeDesc format, const void* data) = 0;
    virtual bool close() = 0;
    virtual std::string geterror() = 0;
};

}  // namespace texkit
