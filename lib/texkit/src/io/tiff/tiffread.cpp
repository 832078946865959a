// texkit's TIFF reader (tiffread.h): OpenImageIO 2.4's TIFFInput, its
// subimage and MIP-level state included, with the spec of each directory
// made by tiffread_spec.cpp and the strips or tiles decoded by libtiff on
// texkit's threads, one libtiff handle a thread.
//
//   read_rows(y0, y1) ──► blocks (strips or tiles) that cover the rows
//        ──► parallel chunks: a handle each, TIFFReadEncoded{Strip,Tile}
//        ──► rows converted into the caller's buffer (codecs.h's rules),
//            premultiplied when OpenImageIO would premultiply them
#include "texkit/io/tiffread.h"

#include "texkit/io/codecs.h"
#include "texkit/core/error.h"
#include "texkit/core/parallel.h"
#include "tiffread_spec.h"

#include <Imath/half.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <limits>
#include <mutex>
#include <vector>

namespace texkit {

namespace {

using tiffread::Handle;

bool has_tiff_magic(const std::string& path) {
    unsigned char b[4] = {0};
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f)
        return false;
    const size_t n = std::fread(b, 1, sizeof b, f);
    std::fclose(f);
    return n == 4 && ((b[0] == 'I' && b[1] == 'I' && (b[2] == 42 || b[2] == 43) && b[3] == 0) ||
                      (b[0] == 'M' && b[1] == 'M' && b[2] == 0 && (b[3] == 42 || b[3] == 43)));
}

// The strips or tiles of a directory: blocks of bw x bh pixels, `across`
// to a row of blocks (a strip is the image's width, rows-per-strip high).
struct Layout {
    bool tiled = false;
    int width = 0, height = 0, nchannels = 0;
    TypeDesc type;
    int bw = 0, bh = 0;
    int64_t across = 1, down = 1;
    size_t pixel_bytes = 0;
    size_t block_bytes = 0;  // a whole block, decoded
    int rows_in(int64_t block_row) const { return std::min(bh, height - int(block_row) * bh); }
};

Layout layout_of(TIFF* tif, const ImageSpec& spec) {
    Layout l;
    l.tiled = spec.tile_width > 0;
    l.width = spec.width;
    l.height = spec.height;
    l.nchannels = spec.nchannels;
    l.type = spec.format;
    l.pixel_bytes = spec.format.size() * size_t(spec.nchannels);
    if (l.tiled) {
        l.bw = spec.tile_width;
        l.bh = spec.tile_height;
    } else {
        uint32_t rows = 0;
        TIFFGetFieldDefaulted(tif, TIFFTAG_ROWSPERSTRIP, &rows);
        l.bw = spec.width;
        l.bh = rows == 0 || rows > uint32_t(spec.height) ? spec.height : int(rows);
    }
    l.across = (l.width + l.bw - 1) / l.bw;
    l.down = (l.height + l.bh - 1) / l.bh;
    l.block_bytes = l.pixel_bytes * size_t(l.bw) * size_t(l.bh);
    return l;
}

// OpenImageIO's convert_type between a code and [0, 1] (fmath.h): code *
// (1/max) one way, round half away from zero and clamp the other.
template <class T>
float unit_of(T v) {
    return float(v) * (1.0f / float(std::numeric_limits<T>::max()));
}

template <class T>
T code_of(float f) {
    const float max = float(std::numeric_limits<T>::max());
    float s = f * max;
    s += s < 0 ? -0.5f : 0.5f;
    return T(s >= 0.0f ? (s <= max ? s : max) : 0.0f);
}

// OpenImageIO::premult() of n pixels of type T: every channel but alpha
// times alpha, in float, stored back as T.
template <class T, class ToFloat, class FromFloat>
void premult_as(void* data, size_t n, int nch, int alpha, ToFloat to_float, FromFloat from_float) {
    T* p = static_cast<T*>(data);
    for (size_t i = 0; i < n; ++i, p += nch) {
        const float a = to_float(p[alpha]);
        for (int c = 0; c < nch; ++c)
            if (c != alpha)
                p[c] = from_float(a * to_float(p[c]));
    }
}

void premultiply(TypeDesc type, void* data, size_t n, int nch, int alpha) {
    switch (type.basetype) {
    case TypeDesc::UINT8:
        premult_as<uint8_t>(data, n, nch, alpha, unit_of<uint8_t>, code_of<uint8_t>);
        break;
    case TypeDesc::UINT16:
        premult_as<uint16_t>(data, n, nch, alpha, unit_of<uint16_t>, code_of<uint16_t>);
        break;
    case TypeDesc::HALF:
        premult_as<Imath::half>(data, n, nch, alpha, [](Imath::half h) { return float(h); },
                                [](float f) { return Imath::half(f); });
        break;
    case TypeDesc::FLOAT:
        premult_as<float>(data, n, nch, alpha, [](float f) { return f; }, [](float f) { return f; });
        break;
    default: throw Error({}, std::string("cannot premultiply ") + type.c_str() + " pixels");
    }
}

bool convertible(TypeDesc from, TypeDesc to) {
    return from == to || (to == TypeFloat && (from == TypeUInt8 || from == TypeUInt16 || from == TypeUInt ||
                                              from == TypeHalf));
}

// Where read_rows() puts what it decodes.
struct Target {
    unsigned char* data = nullptr;
    int y0 = 0;
    int chbegin = 0, chend = 0;
    TypeDesc type;
    size_t pixel_bytes = 0;
    int premult_alpha = -1;  // the alpha channel to premultiply by, or -1
    // OpenImageIO's read_image() premultiplies the tiles that cross the
    // image's right or bottom edge twice (its read_tile() and read_tiles()
    // both do); so does this, to give the same pixels.
    bool twice_at_edges = false;
};

// Rows [t.y0, y1) of one decoded block into the target.
void copy_block(const Layout& l, const unsigned char* block, int64_t index, int y1, const Target& t) {
    const int64_t row = index / l.across, col = index % l.across;
    const int bx = int(col) * l.bw, by = int(row) * l.bh;
    const int ncols = std::min(l.bw, l.width - bx);
    const int nch = t.chend - t.chbegin;
    const bool edge = l.tiled && (bx + l.bw > l.width || by + l.bh > l.height);
    const int premults = t.premult_alpha < 0 ? 0 : t.twice_at_edges && edge ? 2 : 1;
    for (int y = std::max(by, t.y0), ye = std::min(by + l.rows_in(row), y1); y < ye; ++y) {
        const unsigned char* src = block + size_t(y - by) * size_t(l.bw) * l.pixel_bytes;
        unsigned char* dst = t.data + (size_t(y - t.y0) * size_t(l.width) + size_t(bx)) * t.pixel_bytes;
        if (!convert_pixels(l.type, src, l.nchannels, t.chbegin, t.chend, t.type, dst, size_t(ncols)))
            throw Error({}, std::string("cannot convert ") + l.type.c_str() + " to " + t.type.c_str());
        for (int i = 0; i < premults; ++i)
            premultiply(t.type, dst, size_t(ncols), nch, t.premult_alpha);
    }
}

// A strip kept from the last read, for one that overlaps the next.
struct CachedBlock {
    int dir = -1;
    int64_t index = -1;
    std::vector<unsigned char> bytes;
};

class TiffInput final : public CodecInput {
public:
    TiffInput(const std::string& path, bool unassociated, std::unique_ptr<Handle> main, int ndirs)
        : path_(path), keep_unassociated_(unassociated), ndirs_(ndirs) {
        free_.push_back(main.get());
        handles_.push_back(std::move(main));
    }
    // The first directory, as OpenImageIO's open() seeks to it.
    bool start() { return seek(0, 0); }

    const char* format_name() const override { return "tiff"; }
    const ImageSpec& spec() const override { return spec_; }
    bool seek_subimage(int subimage, int miplevel) override { return seek(subimage, miplevel); }
    bool read_scanlines(int subimage, int miplevel, int ybegin, int yend, int chbegin, int chend,
                        TypeDesc format, void* data) override {
        if (!seek(subimage, miplevel))
            return false;
        if (ybegin < spec_.y || yend > spec_.y + spec_.height || ybegin > yend)
            return fail("no scanlines " + std::to_string(ybegin) + " to " + std::to_string(yend));
        return read_rows(ybegin - spec_.y, yend - spec_.y, chbegin, chend, format, data, false);
    }
    bool read_image(int subimage, int miplevel, int chbegin, int chend, TypeDesc format, void* data) override {
        if (!seek(subimage, miplevel))
            return false;
        return read_rows(0, spec_.height, chbegin, chend, format, data, true);
    }

private:
    Handle& main() { return *handles_.front(); }
    bool seek(int subimage, int miplevel);
    bool read_rows(int y0, int y1, int chbegin, int chend, TypeDesc format, void* data, bool whole_image);
    void decode_range(const Layout& l, int64_t b0, int64_t b1, int y1, const Target& t, CachedBlock& previous,
                      CachedBlock& next);
    Handle* acquire();
    void release(Handle* h) {
        std::lock_guard<std::mutex> lock(mutex_);
        free_.push_back(h);
    }
    void decode_block(Handle& h, const Layout& l, int64_t index, std::vector<unsigned char>& buf);

    std::string path_;
    bool keep_unassociated_ = false;
    int ndirs_ = 0;
    bool emulate_ = false;
    int cur_ = -1;  // the current directory, -1 after a failed seek (as OpenImageIO)
    ImageSpec spec_;
    tiffread::SpecFlags flags_;
    std::mutex mutex_;
    std::vector<std::unique_ptr<Handle>> handles_;
    std::vector<Handle*> free_;
    CachedBlock cache_;
};

// OpenImageIO's TIFFInput::seek_subimage(): a "textureformat" file is one
// subimage whose MIP levels are its directories; after the first, a level
// keeps the metadata it had and updates its layout only.
bool TiffInput::seek(int subimage, int miplevel) {
    if (subimage < 0)
        return false;
    if (emulate_) {
        if (subimage != 0)
            return false;
        subimage = miplevel;
    } else if (miplevel != 0) {
        return false;
    }
    if (subimage == cur_)
        return true;
    const bool read_meta = !(emulate_ && cur_ >= 0);
    if (subimage >= ndirs_ || !main().set_directory(subimage)) {
        cur_ = -1;
        const std::string e = main().take_error();
        return fail(e.empty() ? path_ + " has no image " + std::to_string(subimage) : e);
    }
    cur_ = subimage;
    tiffread::read_directory_spec(main(), cur_, read_meta, keep_unassociated_, spec_, flags_);
    emulate_ = emulate_ || flags_.emulate_mipmap;
    return true;
}

Handle* TiffInput::acquire() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        if (!free_.empty()) {
            Handle* h = free_.back();
            free_.pop_back();
            return h;
        }
    }
    std::unique_ptr<Handle> h = Handle::open(path_);
    if (!h)
        throw Error({}, "cannot open it again");
    std::lock_guard<std::mutex> lock(mutex_);
    handles_.push_back(std::move(h));
    return handles_.back().get();
}

void TiffInput::decode_block(Handle& h, const Layout& l, int64_t index, std::vector<unsigned char>& buf) {
    const char* what = l.tiled ? "tile " : "strip ";
    if (!h.set_directory(cur_))
        throw Error({}, "cannot read image " + std::to_string(cur_) + ": " + h.take_error());
    const int64_t row = index / l.across;
    const size_t want = l.tiled ? l.block_bytes : l.pixel_bytes * size_t(l.width) * size_t(l.rows_in(row));
    buf.resize(want);
    const tmsize_t got = l.tiled ? TIFFReadEncodedTile(h.get(), uint32_t(index), buf.data(), tmsize_t(want))
                                 : TIFFReadEncodedStrip(h.get(), uint32_t(index), buf.data(), tmsize_t(want));
    if (got != tmsize_t(want)) {
        const std::string e = h.take_error();
        throw Error({}, what + std::to_string(index) + (cur_ ? " of image " + std::to_string(cur_) : "") +
                            " does not decode" + (e.empty() ? "" : ": " + e));
    }
}

// Blocks [b0, b1) of the layout (block rows of whole tile rows, or strips)
// into the target, a chunk of them a task. previous: a strip decoded by
// the last read; next: where the last strip goes when it runs past y1.
void TiffInput::decode_range(const Layout& l, int64_t b0, int64_t b1, int y1, const Target& t,
                             CachedBlock& previous, CachedBlock& next) {
    const int64_t last = b1 - 1;
    const bool keep_last = !l.tiled && (last / l.across + 1) * int64_t(l.bh) > y1;
    const int64_t kept = previous.dir == cur_ ? previous.index : -1;  // (only its task touches previous)
    parallel_for_chunked(b0, b1, 0, [&](int64_t begin, int64_t end) {
        Handle* h = acquire();
        struct Lease {
            TiffInput* in;
            Handle* h;
            ~Lease() { in->release(h); }
        } lease{this, h};
        std::vector<unsigned char> buf;
        for (int64_t i = begin; i < end; ++i) {
            if (i == kept) {
                copy_block(l, previous.bytes.data(), i, y1, t);
                if (keep_last && i == last)  // (a strip longer than the read: it stays)
                    next = std::move(previous);
                continue;
            }
            decode_block(*h, l, i, buf);
            copy_block(l, buf.data(), i, y1, t);
            if (keep_last && i == last) {
                next.dir = cur_;
                next.index = i;
                next.bytes.swap(buf);
            }
        }
    });
}

bool TiffInput::read_rows(int y0, int y1, int chbegin, int chend, TypeDesc format, void* data,
                          bool whole_image) {
    if (chbegin < 0 || chend > spec_.nchannels || chbegin >= chend)
        return fail("no channels " + std::to_string(chbegin) + " to " + std::to_string(chend));
    // OpenImageIO premultiplies such a range with the whole pixel's layout,
    // past the end of the caller's buffer; there is nothing to match.
    if (flags_.convert_alpha && (chbegin != 0 || chend != spec_.nchannels) &&
        spec_.alpha_channel >= chbegin && spec_.alpha_channel < chend)
        return fail("cannot premultiply part of a pixel's channels (read them all, or keep alpha unassociated)");
    if (!convertible(spec_.format, format))
        return fail(std::string("cannot convert ") + spec_.format.c_str() + " to " + format.c_str());
    if (y0 == y1)
        return true;
    try {
        const Layout l = layout_of(main().get(), spec_);
        Target t;
        t.data = static_cast<unsigned char*>(data);
        t.y0 = y0;
        t.chbegin = chbegin;
        t.chend = chend;
        t.type = format;
        t.pixel_bytes = format.size() * size_t(chend - chbegin);
        if (flags_.convert_alpha)
            t.premult_alpha = spec_.alpha_channel;
        t.twice_at_edges = whole_image;
        const int64_t b0 = (y0 / l.bh) * l.across, b1 = ((y1 - 1) / l.bh + 1) * l.across;
        CachedBlock previous = std::move(cache_), next;
        cache_ = CachedBlock{};
        decode_range(l, b0, b1, y1, t, previous, next);
        cache_ = std::move(next);
        return true;
    } catch (const Error& e) {
        return fail(e.what());
    } catch (const std::exception& e) {
        return fail(std::string("cannot read: ") + e.what());
    }
}

// Every directory must be one this reader reproduces, and a MIP file's
// levels must agree on what OpenImageIO keeps from the first.
bool reproducible(Handle& h, int ndirs, bool unassociated, bool& emulate_mipmap) {
    int nchannels = 0;
    for (int d = 0; d < ndirs; ++d) {
        if (!h.set_directory(d) || !tiffread::unsupported_reason(h, d).empty())
            return false;
        ImageSpec spec;
        tiffread::SpecFlags flags;
        tiffread::read_directory_spec(h, d, true, unassociated, spec, flags);
        if (d == 0) {
            emulate_mipmap = flags.emulate_mipmap;
            nchannels = spec.nchannels;
        } else if (flags.emulate_mipmap != emulate_mipmap || (emulate_mipmap && spec.nchannels != nchannels)) {
            return false;
        }
        if (flags.convert_alpha && spec.format == TypeUInt)
            return false;  // (OpenImageIO premultiplies 32-bit codes in double)
    }
    return h.take_error().empty();
}

}  // namespace

std::unique_ptr<ImageInput> open_tiff_input(const std::string& path, bool unassociated) {
    if (!has_tiff_magic(path))
        return nullptr;
    std::unique_ptr<Handle> h = Handle::open(path);
    if (!h)
        return nullptr;
    const int ndirs = int(TIFFNumberOfDirectories(h->get()));
    bool emulate = false;
    if (ndirs < 1 || !reproducible(*h, ndirs, unassociated, emulate))
        return nullptr;
    h->forget_directory();
    auto in = std::make_unique<TiffInput>(path, unassociated, std::move(h), ndirs);
    if (!in->start())
        return nullptr;
    return in;
}

}  // namespace texkit
