// PngWriter (pngwrite.h): the header chunks (pngchunks.cpp), then the
// image data a batch of bands at a time, each band filtered and deflated on
// its own thread (pngbands.cpp), the chunks written in order.
#include "texkit/io/pngwrite.h"

#include "pngbands.h"
#include "pngchunks.h"

#include "texkit/core/error.h"
#include "texkit/core/parallel.h"

#include <zlib.h>

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace texkit {

using pngwrite::allowed_filters;
using pngwrite::append_chunk;
using pngwrite::Band;
using pngwrite::Bytes;
using pngwrite::encode_band;
using pngwrite::header_bytes;
using pngwrite::Layout;
using pngwrite::put_u32;
using pngwrite::seal_chunk;

namespace {

constexpr size_t kBandBytes = 256 * 1024;  // filtered bytes a band, about

}  // namespace

int default_png_band_rows(int width, int nchannels, TypeDesc type) {
    const size_t stride = size_t(width) * size_t(nchannels) * type.size() + 1;
    return int(std::max<size_t>(1, (kBandBytes + stride / 2) / stride));
}

// ---------------------------------------------------------------- writer

struct PngWriter::Impl {
    std::string path, final_path;
    FILE* file = nullptr;
    Layout layout;
    bool swap16 = false;  // 16-bit codes to big-endian
    int band_rows = 1, batch_bands = 1, threads = 0;
    Bytes pending;        // codes of rows [pending_y0, next_y), file byte order
    int pending_y0 = 0, next_y = 0, band_y = 0;
    uint32_t adler = 1;
    bool finished = false;

    ~Impl() {
        if (file)
            std::fclose(file);
    }
    void write_bytes(const unsigned char* p, size_t n) {
        if (n && std::fwrite(p, 1, n, file) != n)
            throw Error(final_path, std::string("cannot write: ") + std::strerror(errno));
    }
    void append_codes(int nrows, const void* codes);
    void compress(int nbands);
    void drop_rows_before(int y);
    void close_file();
};

void PngWriter::Impl::append_codes(int nrows, const void* codes) {
    const size_t n = size_t(nrows) * layout.row_bytes;
    const size_t at = pending.size();
    pending.resize(at + n);
    std::memcpy(pending.data() + at, codes, n);
    if (swap16)
        for (size_t i = at; i + 1 < at + n; i += 2)
            std::swap(pending[i], pending[i + 1]);
    next_y += nrows;
}

// Compresses the next nbands bands in parallel and writes them in order.
void PngWriter::Impl::compress(int nbands) {
    std::vector<Band> bands(static_cast<size_t>(nbands));
    const int y_start = band_y;
    try {  // parallel_for rethrows a band's exception here (parallel.h)
        texkit::parallel_for_chunked(
            0, nbands, 1,
            [&](int64_t b0, int64_t b1) {
                for (int64_t i = b0; i < b1; ++i) {
                    const int y0 = y_start + int(i) * band_rows;
                    const int y1 = std::min(y0 + band_rows, layout.height);
                    bands[size_t(i)] = encode_band(layout, pending.data(), pending_y0, y0, y1);
                }
            },
            parallel_options(threads));
    } catch (const std::exception& e) {
        throw Error(final_path, std::string("cannot write: ") + e.what());
    }
    for (Band& b : bands) {
        adler = uint32_t(adler32_combine(adler, b.adler, z_off_t(b.length)));
        const bool last = &b == &bands.back() && band_y + band_rows * nbands >= layout.height;
        if (last) {  // the stream's adler32 closes the last chunk
            const size_t at = b.chunk.size();
            put_u32(b.chunk, adler);
            b.crc = uint32_t(crc32(b.crc, b.chunk.data() + at, 4));
        }
        seal_chunk(b);
        write_bytes(b.chunk.data(), b.chunk.size());
        Bytes().swap(b.chunk);
    }
    band_y = std::min(layout.height, band_y + band_rows * nbands);
    drop_rows_before(band_y - 1);
}

// Keeps only the rows from y on: the row above the next band, for its filters.
void PngWriter::Impl::drop_rows_before(int y) {
    if (y <= pending_y0)
        return;
    const size_t n = size_t(y - pending_y0) * layout.row_bytes;
    pending.erase(pending.begin(), pending.begin() + std::ptrdiff_t(n));
    pending_y0 = y;
}

// Every byte on the disk, or an Error: a full disk shows at fflush (or at
// fsync on file systems that allocate late). A file that cannot be synced
// (EINVAL: a pipe or a device) has nothing more to check.
void PngWriter::Impl::close_file() {
    FILE* f = file;
    file = nullptr;
    int err = 0;
    if (std::fflush(f) != 0)
        err = errno;
    else if (::fsync(fileno(f)) != 0 && errno != EINVAL)
        err = errno;
    if (std::fclose(f) != 0 && err == 0)
        err = errno;
    if (err != 0)
        throw Error(final_path, std::string("cannot write: ") + std::strerror(err));
}

PngWriter::PngWriter(const std::string& path, const std::string& final_path,
                     const ImageSpec& spec, const PngWriteOptions& opts)
    : impl_(new Impl) {
    Impl& m = *impl_;
    m.path = path;
    m.final_path = final_path;
    if (!png_spec_supported(spec))
        throw Error(final_path, "PNG writer: unsupported image (" + std::to_string(spec.nchannels) +
                                    " channels of " + spec.format.c_str() + ")");
    Layout& L = m.layout;
    L.width = spec.width;
    L.height = spec.height;
    L.bpp = size_t(spec.nchannels) * spec.format.size();
    L.row_bytes = size_t(spec.width) * L.bpp;
    L.filters = allowed_filters(spec.width, spec.height);
    L.level = std::clamp(opts.level, 0, 9);
    m.swap16 = spec.format == TypeDesc::UINT16;
    m.band_rows = opts.band_rows > 0 ? opts.band_rows
                                     : default_png_band_rows(spec.width, spec.nchannels, spec.format);
    m.threads = opts.threads;
    const int nthreads = opts.threads > 0 ? opts.threads : hardware_threads();
    m.batch_bands = std::max(8, 4 * nthreads);
    m.file = std::fopen(path.c_str(), "wb");
    if (!m.file)
        throw Error(final_path, std::string("cannot create: ") + std::strerror(errno));
    const Bytes head = header_bytes(spec);
    m.write_bytes(head.data(), head.size());
}

PngWriter::~PngWriter() = default;

int PngWriter::band_rows() const { return impl_->band_rows; }

int PngWriter::rows_per_call() const { return impl_->band_rows * impl_->batch_bands; }

void PngWriter::write_rows(int nrows, const void* codes) {
    Impl& m = *impl_;
    if (m.finished || nrows < 0 || m.next_y + nrows > m.layout.height)
        throw Error(m.final_path, "PNG writer: more rows than the image holds");
    m.append_codes(nrows, codes);
    // Compress whole batches of bands, never the last band of the image
    // before finish() (it ends the stream).
    for (;;) {
        const int ready = (m.next_y - m.band_y) / m.band_rows;
        const bool holds_last = m.band_y + m.batch_bands * m.band_rows >= m.layout.height;
        if (ready < m.batch_bands || holds_last)
            break;
        m.compress(m.batch_bands);
    }
}

void PngWriter::finish() {
    Impl& m = *impl_;
    if (m.next_y != m.layout.height)
        throw Error(m.final_path, "PNG writer: " + std::to_string(m.next_y) + " of " +
                                      std::to_string(m.layout.height) + " rows given");
    const int left = (m.layout.height - m.band_y + m.band_rows - 1) / m.band_rows;
    m.compress(left);
    Bytes iend;
    append_chunk(iend, "IEND", Bytes());
    m.write_bytes(iend.data(), iend.size());
    m.finished = true;
    m.close_file();
}

void write_png(const std::string& path, const std::string& final_path, const ImageSpec& spec,
               const void* codes, const PngWriteOptions& opts) {
    PngWriter w(path, final_path, spec, opts);
    w.write_rows(spec.height, codes);
    w.finish();
}

}  // namespace texkit
