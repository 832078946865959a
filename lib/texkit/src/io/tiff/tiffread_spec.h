// Private to tiffread.cpp, tiffread_spec.cpp and tiffsupport.cpp: a libtiff
// handle that keeps its errors, which TIFF directories texkit reads itself
// (tiffsupport.cpp), and the spec of a directory as OpenImageIO 2.4's TIFF
// reader makes it (its readspec()).
#pragma once

#include "texkit/core/spec.h"

#include <tiffio.h>

#include <memory>
#include <string>

namespace texkit::tiffread {

// A libtiff handle opened for reading ("rm", as OpenImageIO opens it: the
// same strip chopping, no memory map), libtiff's first error kept instead
// of printed. Not thread-safe: one thread uses a handle at a time.
class Handle {
public:
    // Null when libtiff cannot open the file.
    static std::unique_ptr<Handle> open(const std::string& path);
    ~Handle();
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;

    TIFF* get() const { return tif_; }
    // Makes directory dir current (nothing to do when it is already).
    bool set_directory(int dir);
    // After a call that moved libtiff elsewhere (an EXIF directory).
    void forget_directory() { dir_ = -1; }
    // libtiff's first error since the last take, or "" (and clears it).
    std::string take_error();
    void note_error(const std::string& e) {
        if (error_.empty())
            error_ = e;
    }

private:
    Handle() = default;
    TIFF* tif_ = nullptr;
    int dir_ = -1;
    std::string error_;
};

// "" when the current directory (number dir) of h is a variant TiffInput
// reproduces exactly, else why not. May read the directory's EXIF
// directory; dir is current again on return.
std::string unsupported_reason(Handle& h, int dir);

// What OpenImageIO's TIFFInput learns from a directory besides the spec.
struct SpecFlags {
    bool emulate_mipmap = false;  // "textureformat": directories are MIP levels
    bool convert_alpha = false;   // unassociated alpha to premultiply on read
};

// OpenImageIO 2.4's readspec(read_meta) of directory dir (current in h):
// with read_meta, spec is made anew; without (a MIP level after the first),
// only what may differ between levels is updated in place.
// keep_unassociated: the "oiio:UnassociatedAlpha" hint.
void read_directory_spec(Handle& h, int dir, bool read_meta, bool keep_unassociated, ImageSpec& spec,
                         SpecFlags& flags);

}  // namespace texkit::tiffread
