// texkit's OpenEXR reader (exrread.h). The chunks of a read are decoded in
// parallel on texkit's threads: by OpenEXR's C core, one decoding pipeline a
// task; the compressions the core of OpenEXR 3.1 gets wrong or cannot
// decode (B44, B44A, DWAA, DWAB: other pixels, or none) by OpenEXR's C++
// library, which OpenImageIO reads them with, in bands of whole chunks, one
// file handle a task. A read that fails (a damaged file) is made again by
// OpenImageIO's plugin when it is there, so that a damaged file reads, or
// fails, exactly as it did before texkit read OpenEXR itself.
#include "texkit/io/exrread.h"
#include "texkit/core/magic.h"
#include "texkit/core/strutil.h"

#include "exrpixels.h"
#include "exrspec.h"
#include "texkit/core/error.h"
#include "texkit/io/oiioplugin.h"
#include "texkit/core/parallel.h"

#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfInputPart.h>
#include <OpenEXR/ImfMultiPartInputFile.h>
#include <OpenEXR/ImfTiledInputPart.h>

#include <algorithm>
#include <cstdio>
#include <cstring>

namespace texkit {

namespace {

// The core reports errors through a callback; the last one on this thread
// becomes the message (each thread that calls the core reads its own).
thread_local std::string t_core_error;
void keep_core_error(exr_const_context_t, exr_result_t code, const char* msg) {
    t_core_error = msg ? msg : exr_get_default_error_message(code);
}

std::string core_message(exr_result_t rv) {
    std::string m = t_core_error.empty() ? exr_get_default_error_message(rv) : t_core_error;
    t_core_error.clear();
    return m.substr(0, m.find('\n'));
}


struct ContextCloser {
    void operator()(exr_context_t c) const { exr_finish(&c); }
};
using Context = std::unique_ptr<std::remove_pointer_t<exr_context_t>, ContextCloser>;

// One decoding pipeline of the core, reused for the chunks one task decodes.
class ChunkDecoder {
public:
    ChunkDecoder(exr_const_context_t c, int part, const ExrPart& info) : c_(c), part_(part), info_(info) {}
    ~ChunkDecoder() {
        if (started_)
            exr_decoding_destroy(c_, &dec_);
    }
    ChunkDecoder(const ChunkDecoder&) = delete;
    ChunkDecoder& operator=(const ChunkDecoder&) = delete;

    // The chunk's pixels: every channel, interleaved in the spec's order.
    // Throws Error("", why) when it fails.
    const unsigned char* decode(const exr_chunk_info_t& ci) {
        t_core_error.clear();
        const exr_result_t rv = started_ ? exr_decoding_update(c_, part_, &ci, &dec_)
                                         : exr_decoding_initialize(c_, part_, &ci, &dec_);
        if (rv != EXR_ERR_SUCCESS)
            throw Error("", core_message(rv));
        started_ = true;
        const size_t pixel = info_.spec.pixel_bytes(true);
        pixels_.resize(pixel * size_t(ci.width) * size_t(ci.height));
        size_t offset = 0;
        for (int c = 0; c < info_.spec.nchannels; ++c) {
            exr_coding_channel_info_t& ch = dec_.channels[info_.core_channel[size_t(c)]];
            ch.decode_to_ptr = pixels_.data() + offset;
            ch.user_pixel_stride = int32_t(pixel);
            ch.user_line_stride = int32_t(pixel * size_t(ci.width));
            ch.user_data_type = ch.data_type;
            ch.user_bytes_per_element = ch.bytes_per_element;
            offset += size_t(ch.bytes_per_element);
        }
        exr_result_t r = exr_decoding_choose_default_routines(c_, part_, &dec_);
        if (r == EXR_ERR_SUCCESS)
            r = exr_decoding_run(c_, part_, &dec_);
        if (r != EXR_ERR_SUCCESS)
            throw Error("", core_message(r));
        return pixels_.data();
    }

private:
    exr_const_context_t c_;
    int part_;
    const ExrPart& info_;
    exr_decode_pipeline_t dec_{};
    bool started_ = false;
    std::vector<unsigned char> pixels_;
};

// The compressions read by OpenEXR's C++ library instead of the core.
bool read_by_imf(const ExrPart& p) {
    switch (p.compression) {
    case EXR_COMPRESSION_B44:
    case EXR_COMPRESSION_B44A:
    case EXR_COMPRESSION_DWAA:
    case EXR_COMPRESSION_DWAB: return true;
    default: return false;
    }
}

// Rows [b0, b1) of level `level` (whole chunks, or to the level's end) by
// OpenEXR's C++ library, as OpenImageIO reads them: every channel in its
// own type, interleaved in the spec's order. Throws Error("", why).
void imf_band(const std::string& path, int part, int level, const ExrPart& p, const ImageSpec& ls, int b0, int b1,
              std::vector<unsigned char>& px) {
    const size_t pixel = ls.pixel_bytes(true), row = pixel * size_t(ls.width);
    px.resize(row * size_t(b1 - b0));
    char* base = reinterpret_cast<char*>(px.data()) - ptrdiff_t(p.data_window.min.x) * ptrdiff_t(pixel) -
                 (ptrdiff_t(p.data_window.min.y) + b0) * ptrdiff_t(row);
    try {
        Imf::MultiPartInputFile file(path.c_str(), 0);
        Imf::FrameBuffer fb;
        size_t offset = 0;
        for (int c = 0; c < ls.nchannels; ++c) {
            const TypeDesc t = ls.channelformat(c);
            const Imf::PixelType type = t == TypeHalf ? Imf::HALF : t == TypeFloat ? Imf::FLOAT : Imf::UINT;
            fb.insert(ls.channelnames[size_t(c)], Imf::Slice(type, base + offset, pixel, row));
            offset += t.size();
        }
        if (p.storage == EXR_STORAGE_TILED) {
            Imf::TiledInputPart in(file, part);
            in.setFrameBuffer(fb);
            const int th = ls.tile_height;
            in.readTiles(0, (ls.width + ls.tile_width - 1) / ls.tile_width - 1, b0 / th, (b1 - 1) / th, level, level);
        } else {
            Imf::InputPart in(file, part);
            in.setFrameBuffer(fb);
            in.readPixels(p.data_window.min.y + b0, p.data_window.min.y + b1 - 1);
        }
    } catch (const std::exception& e) {
        throw Error("", first_line(e.what()));
    }
}

class ExrInput final : public CodecInput {
public:
    ExrInput(std::string path, bool unassociated, Context c, std::vector<ExrPart> parts)
        : path_(std::move(path)), unassociated_(unassociated), c_(std::move(c)), parts_(std::move(parts)),
          spec_(exr_level_spec(parts_[0], 0)) {}
    const char* format_name() const override { return "openexr"; }
    const ImageSpec& spec() const override { return spec_; }
    bool seek_subimage(int subimage, int miplevel) override {
        if (subimage < 0 || size_t(subimage) >= parts_.size() || miplevel < 0 ||
            miplevel >= parts_[size_t(subimage)].nlevels)
            return false;
        if (subimage != sub_ || miplevel != mip_)
            spec_ = exr_level_spec(parts_[size_t(subimage)], miplevel);
        sub_ = subimage;
        mip_ = miplevel;
        return true;
    }
    bool read_scanlines(int subimage, int miplevel, int ybegin, int yend, int chbegin, int chend, TypeDesc format,
                        void* data) override {
        if (!seek_subimage(subimage, miplevel))
            return fail("no subimage " + std::to_string(subimage) + " level " + std::to_string(miplevel));
        return read_rows(ybegin - spec_.y, yend - spec_.y, chbegin, chend, format, data);
    }
    bool read_image(int subimage, int miplevel, int chbegin, int chend, TypeDesc format, void* data) override {
        if (!seek_subimage(subimage, miplevel))
            return fail("no subimage " + std::to_string(subimage) + " level " + std::to_string(miplevel));
        return read_rows(0, spec_.height, chbegin, chend, format, data);
    }

private:
    bool read_rows(int r0, int r1, int chbegin, int chend, TypeDesc format, void* data);
    void core_rows(int r0, int r1, const ExrLayout& L, unsigned char* dst);
    void imf_rows(int r0, int r1, const ExrLayout& L, unsigned char* dst);
    bool plugin_rows(int r0, int r1, int chbegin, int chend, TypeDesc format, void* data, const std::string& why);

    std::string path_;
    bool unassociated_;
    Context c_;
    std::vector<ExrPart> parts_;
    ImageSpec spec_;
    int sub_ = 0, mip_ = 0;
    std::unique_ptr<ImageInput> oiio_;  // the plugin's reader, for a damaged file
};

bool ExrInput::read_rows(int r0, int r1, int chbegin, int chend, TypeDesc format, void* data) {
    const ImageSpec& s = spec_;
    if (r0 < 0 || r1 > s.height || r0 > r1 || chbegin < 0 || chend > s.nchannels || chbegin >= chend)
        return fail("no such scanlines or channels");
    ExrLayout L;
    if (!make_exr_layout(s, chbegin, chend, format, L))
        return fail(std::string("cannot convert ") + s.format.c_str() + " to " + format.c_str());
    if (r0 == r1)
        return true;
    try {
        if (read_by_imf(parts_[size_t(sub_)]))
            imf_rows(r0, r1, L, static_cast<unsigned char*>(data));
        else
            core_rows(r0, r1, L, static_cast<unsigned char*>(data));
    } catch (const Error& e) {
        return plugin_rows(r0, r1, chbegin, chend, format, data, e.what());
    } catch (const std::bad_alloc&) {
        return fail("out of memory decoding OpenEXR chunks");
    }
    return true;
}

// The chunks holding rows [r0, r1), each decoded by the core in a task.
void ExrInput::core_rows(int r0, int r1, const ExrLayout& L, unsigned char* dst) {
    const ExrPart& p = parts_[size_t(sub_)];
    const ImageSpec& s = spec_;
    const bool tiled = p.storage == EXR_STORAGE_TILED;
    const int rows = p.chunk_rows, k0 = r0 / rows, nk = (r1 - 1) / rows + 1 - k0;
    const int ntx = tiled ? (s.width + s.tile_width - 1) / s.tile_width : 1;
    parallel_for_chunked(0, int64_t(nk) * ntx, 0, [&](int64_t b, int64_t e) {
        ChunkDecoder dec(c_.get(), sub_, p);
        for (int64_t i = b; i < e; ++i) {
            const int k = k0 + int(i / ntx), tx = int(i % ntx);
            exr_chunk_info_t ci;
            t_core_error.clear();
            const exr_result_t rv = tiled ? exr_read_tile_chunk_info(c_.get(), sub_, tx, k, mip_, mip_, &ci)
                                          : exr_read_scanline_chunk_info(c_.get(), sub_, p.data_window.min.y + k * rows, &ci);
            if (rv != EXR_ERR_SUCCESS)
                throw Error("", core_message(rv));
            // What OpenEXR's C++ library reads otherwise: a chunk larger
            // than its pixels (it takes their bytes raw), or one of an
            // uncompressed part that is not their size.
            if (ci.packed_size > ci.unpacked_size ||
                (p.compression == EXR_COMPRESSION_NONE && ci.packed_size != ci.unpacked_size))
                throw Error("", "chunk " + std::to_string(ci.idx) + " holds " + std::to_string(ci.packed_size) +
                                    " bytes for " + std::to_string(ci.unpacked_size));
            ExrBlock block{nullptr, tiled ? tx * s.tile_width : 0, k * rows, ci.width, ci.height};
            if (block.x + block.w > s.width || block.y + block.h > s.height || (!tiled && block.w != s.width))
                throw Error("", "chunk " + std::to_string(ci.idx) + " is not where its level says");
            block.pixels = dec.decode(ci);
            put_exr_block(block, L, r0, r1, s.width, dst);
        }
    });
}

// Rows [r0, r1) in bands of whole chunks, each read by OpenEXR's C++
// library in a task of its own.
void ExrInput::imf_rows(int r0, int r1, const ExrLayout& L, unsigned char* dst) {
    const ExrPart& p = parts_[size_t(sub_)];
    const int rows = p.chunk_rows, k0 = r0 / rows, nk = (r1 - 1) / rows + 1 - k0;
    const int per_band = std::max(1, nk / (2 * hardware_threads()));
    const int nbands = (nk + per_band - 1) / per_band;
    parallel_for(0, nbands, [&](int64_t band) {
        const int b0 = (k0 + int(band) * per_band) * rows;
        const int b1 = std::min(spec_.height, (k0 + std::min(nk, int(band + 1) * per_band)) * rows);
        std::vector<unsigned char> px;
        imf_band(path_, sub_, mip_, p, spec_, b0, b1, px);
        put_exr_block(ExrBlock{px.data(), 0, b0, spec_.width, b1 - b0}, L, r0, r1, spec_.width, dst);
    });
}

// A read that failed natively, made by OpenImageIO's plugin (as every read
// was before), or its failure when the plugin is missing.
bool ExrInput::plugin_rows(int r0, int r1, int chbegin, int chend, TypeDesc format, void* data,
                           const std::string& why) {
    const OiioPlugin* plugin = oiio_plugin();
    if (!plugin)
        return fail("damaged OpenEXR chunk: " + why);
    if (!oiio_) {
        ImageSpec hints;
        hints.attribute("oiio:UnassociatedAlpha", 1);
        std::string error;
        oiio_ = plugin->open_input(path_, unassociated_ ? &hints : nullptr, error);
        if (!oiio_)
            return fail(first_line(error));
    }
    const bool ok = r0 == 0 && r1 == spec_.height
                        ? oiio_->read_image(sub_, mip_, chbegin, chend, format, data)
                        : oiio_->read_scanlines(sub_, mip_, spec_.y + r0, spec_.y + r1, chbegin, chend, format, data);
    return ok || fail(first_line(oiio_->geterror()));
}

// Loads each part's offset table (the core reads it on first use), as
// OpenEXR's C++ library does when it opens a file.
bool load_offset_tables(exr_const_context_t c, const std::vector<ExrPart>& parts, std::string& why) {
    for (size_t p = 0; p < parts.size(); ++p) {
        exr_chunk_info_t ci;
        t_core_error.clear();
        const exr_result_t rv = parts[p].storage == EXR_STORAGE_TILED
                                    ? exr_read_tile_chunk_info(c, int(p), 0, 0, 0, 0, &ci)
                                    : exr_read_scanline_chunk_info(c, int(p), parts[p].data_window.min.y, &ci);
        if (rv != EXR_ERR_SUCCESS) {
            why = "part " + std::to_string(p) + "'s offsets: " + core_message(rv);
            return false;
        }
    }
    return true;
}

std::unique_ptr<ImageInput> open_native(const std::string& path, bool unassociated, std::string& why) {
    exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
    init.error_handler_fn = keep_core_error;
    // Strict: the headers OpenEXR's C++ library refuses are refused. No
    // offset table rebuilt: the C++ library does it otherwise (the plugin).
    init.flags = EXR_CONTEXT_FLAG_SILENT_HEADER_PARSE | EXR_CONTEXT_FLAG_STRICT_HEADER |
                 EXR_CONTEXT_FLAG_DISABLE_CHUNK_RECONSTRUCTION;
    exr_context_t raw = nullptr;
    t_core_error.clear();
    const exr_result_t rv = exr_start_read(&raw, path.c_str(), &init);
    Context c(raw);
    int nparts = 0;
    if (rv != EXR_ERR_SUCCESS || exr_get_count(c.get(), &nparts) != EXR_ERR_SUCCESS || nparts < 1) {
        why = "the core does not read its header: " + core_message(rv);
        return nullptr;  // OpenImageIO's reader says what is wrong with it
    }
    std::vector<ExrPart> parts(static_cast<size_t>(nparts));
    for (int p = 0; p < nparts; ++p)
        if (!describe_exr_part(c.get(), p, nparts, parts[size_t(p)], why)) {
            why = "part " + std::to_string(p) + ": " + why;
            return nullptr;
        }
    if (!exr_parts_agree(c.get(), nparts, why) || !load_offset_tables(c.get(), parts, why))
        return nullptr;
    t_core_error.clear();
    return std::make_unique<ExrInput>(path, unassociated, std::move(c), std::move(parts));
}

}  // namespace

bool has_exr_magic(const std::string& path) {
    return file_format(path) == "exr";
}

std::unique_ptr<ImageInput> open_exr_input(const std::string& path, bool unassociated, std::string* declined) {
    std::string why;
    auto in = open_native(path, unassociated, why);
    if (!in && declined)
        *declined = why;
    return in;
}

}  // namespace texkit
