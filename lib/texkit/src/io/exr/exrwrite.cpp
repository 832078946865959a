// ExrChunkWriter (exrwrite.h): the pixels packed as the file stores them,
// their chunks compressed on the tool's threads (exrzip.cpp) and written in
// the file's order after the parts' header (exrlayout.cpp).
#include "texkit/io/exrwrite.h"

#include "exrlayout.h"
#include "exrzip.h"

#include "texkit/core/error.h"
#include "texkit/core/parallel.h"

#include <Imath/half.h>
#include <OpenEXR/openexr.h>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <string_view>
#include <deque>
#include <future>

namespace texkit {

using exrwrite::compress_chunk;
using exrwrite::Context;
using exrwrite::describe_parts;
using exrwrite::exr_message;
using exrwrite::keep_exr_error;
using exrwrite::MemoryStream;
using exrwrite::PartLayout;

namespace {

// Chunks may wait, compressed or not, up to this many bytes of raw pixels
// before the caller waits for the oldest: memory stays bounded whatever the
// image size.
constexpr size_t kMaxPendingBytes = size_t(24) << 20;

// One chunk on its way to the file: its packed pixels, then its bytes.
struct Chunk {
    int part = 0, level = 0, x = 0, y = 0;  // tile coordinates, or the first scanline
    std::vector<unsigned char> bytes;
    size_t raw_size = 0;
    std::future<void> done;
};

}  // namespace

struct ExrChunkWriter::Impl {
    std::string path, final_path;
    size_t header_bytes = 0;  // the header's size: where patch_header() looks
    Context ctx;
    std::vector<PartLayout> parts;
    int threads = 0;
    std::deque<std::unique_ptr<Chunk>> pending;
    size_t pending_bytes = 0;
    int next_part = 0, next_level = 0, next_y = 0;  // what add_rows() takes next

    void pack_scanlines(const PartLayout& L, int width, int y0, int y1, const float* rows,
                        std::vector<unsigned char>& raw) const;
    void pack_tile(const PartLayout& L, int width, int tx, int ty, int th, int y0,
                   const float* rows, std::vector<unsigned char>& raw) const;
    void submit(std::unique_ptr<Chunk> c);
    void advance(int part, int level, int y0, int y1);
    void write_chunk(const Chunk& c);
    void write_front();
    void drain(size_t keep_bytes);
    void fail(const std::string& what, exr_result_t rv) const {
        throw Error(final_path, what + ": " + exr_message(rv));
    }
};

namespace {

// The values of one row of one file channel, as the file stores them
// (little-endian half or float).
void pack_channel_row(const float* row, int nc, int c, int bytes, int n, unsigned char* dst) {
    if (bytes == 2) {
        for (int x = 0; x < n; ++x) {
            const uint16_t h = Imath::half(row[size_t(x) * nc + c]).bits();
            std::memcpy(dst + 2 * size_t(x), &h, 2);
        }
    } else {
        for (int x = 0; x < n; ++x)
            std::memcpy(dst + 4 * size_t(x), &row[size_t(x) * nc + c], 4);
    }
}

}  // namespace

// A scanline chunk: each row, its channels one after another.
void ExrChunkWriter::Impl::pack_scanlines(const PartLayout& L, int width, int y0, int y1,
                                          const float* rows, std::vector<unsigned char>& raw) const {
    raw.resize(L.pixel_bytes * size_t(width) * size_t(y1 - y0));
    unsigned char* dst = raw.data();
    for (int y = y0; y < y1; ++y) {
        const float* row = rows + size_t(y) * width * L.nchannels;
        for (size_t c = 0; c < L.source.size(); ++c) {
            pack_channel_row(row, L.nchannels, L.source[c], L.bytes[c], width, dst);
            dst += size_t(L.bytes[c]) * size_t(width);
        }
    }
}

// A tile: the same, over the tile's own columns (edge tiles are smaller).
void ExrChunkWriter::Impl::pack_tile(const PartLayout& L, int width, int tx, int ty, int th, int y0,
                                     const float* rows, std::vector<unsigned char>& raw) const {
    const int x0 = tx * L.tile_w, tw = std::min(L.tile_w, width - x0);
    raw.resize(L.pixel_bytes * size_t(tw) * size_t(th));
    unsigned char* dst = raw.data();
    for (int y = ty * L.chunk_rows; y < ty * L.chunk_rows + th; ++y) {
        const float* row = rows + (size_t(y - y0) * width + size_t(x0)) * L.nchannels;
        for (size_t c = 0; c < L.source.size(); ++c) {
            pack_channel_row(row, L.nchannels, L.source[c], L.bytes[c], tw, dst);
            dst += size_t(L.bytes[c]) * size_t(tw);
        }
    }
}

// Compresses the chunk on the pool (or here, for one thread) and queues it
// for writing in order.
void ExrChunkWriter::Impl::submit(std::unique_ptr<Chunk> c) {
    const exr_compression_t comp = parts[size_t(c->part)].compression;
    Chunk* raw = c.get();
    auto compress = [raw, comp](int) { compress_chunk(comp, raw->bytes); };
    if (threads == 1) {
        compress(0);
        std::promise<void> p;
        p.set_value();
        c->done = p.get_future();
    } else {
        c->done = run_async([compress] { compress(0); });
    }
    pending_bytes += c->raw_size;
    pending.push_back(std::move(c));
}

void ExrChunkWriter::Impl::write_front() {
    Chunk& c = *pending.front();
    // Help the pool while the oldest chunk is being compressed: the caller
    // is one of the tool's threads too.
    while (c.done.wait_for(std::chrono::seconds(0)) != std::future_status::ready)
        if (!help_pool())
            c.done.wait_for(std::chrono::microseconds(200));
    c.done.get();
    write_chunk(c);
    pending_bytes -= c.raw_size;
    pending.pop_front();
}

void ExrChunkWriter::Impl::write_chunk(const Chunk& c) {
    const PartLayout& L = parts[size_t(c.part)];
    const exr_result_t rv =
        L.storage == EXR_STORAGE_TILED
            ? exr_write_tile_chunk(ctx.get(), c.part, c.x, c.y, c.level, c.level, c.bytes.data(),
                                   c.bytes.size())
            : exr_write_scanline_chunk(ctx.get(), c.part, c.y, c.bytes.data(), c.bytes.size());
    if (rv != EXR_ERR_SUCCESS)
        fail("cannot write", rv);
}

// Rows [y0, y1) of a level are next in file order, on chunk boundaries:
// checks it and moves past them.
void ExrChunkWriter::Impl::advance(int part, int level, int y0, int y1) {
    const PartLayout& L = parts[size_t(part)];
    const int height = L.levels[size_t(level)].second;
    if (y0 % L.chunk_rows || (y1 % L.chunk_rows && y1 != height) || y1 > height || y0 >= y1 ||
        part != next_part || level != next_level || y0 != next_y)
        throw std::logic_error("ExrChunkWriter: rows out of order or off the chunk boundaries");
    next_y = y1;
    if (y1 == height) {  // on to the next level, or the next part
        next_y = 0;
        if (++next_level == int(L.levels.size()))
            next_level = 0, ++next_part;
    }
}

void ExrChunkWriter::Impl::drain(size_t keep_bytes) {
    while (!pending.empty() &&
           (pending_bytes > keep_bytes ||
            pending.front()->done.wait_for(std::chrono::seconds(0)) == std::future_status::ready))
        write_front();
}

ExrChunkWriter::ExrChunkWriter(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

ExrChunkWriter::~ExrChunkWriter() {
    if (!impl_)
        return;
    for (auto& c : impl_->pending)  // the tasks hold pointers into the chunks
        if (c->done.valid())
            c->done.wait();
    // ctx closes the file; the caller's AtomicFile removes what is left.
}

bool ExrChunkWriter::covers(const std::vector<ImageSpec>& specs) {
    // Several parts that only the plugin makes a header for would need a
    // scratch file: not covered.
    std::vector<unsigned char> header;
    MemoryStream stream;
    Context src;
    std::vector<PartLayout> parts;
    return describe_parts(specs, specs.size() == 1 ? "covers.exr" : "", header, stream, src, parts);
}

std::unique_ptr<ExrChunkWriter> ExrChunkWriter::create(const std::string& path,
                                                       const std::string& final_path,
                                                       const std::vector<ImageSpec>& specs,
                                                       int threads) {
    std::vector<unsigned char> header;
    MemoryStream stream;
    Context src;
    auto impl = std::make_unique<Impl>();
    if (!describe_parts(specs, path, header, stream, src, impl->parts))
        return nullptr;
    const int count = int(specs.size());
    impl->path = path;
    impl->final_path = final_path;
    impl->header_bytes = header.size();
    impl->threads = threads;
    exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
    init.error_handler_fn = keep_exr_error;
    exr_context_t c = nullptr;
    exr_result_t rv = exr_start_write(&c, path.c_str(), EXR_WRITE_FILE_DIRECTLY, &init);
    if (rv != EXR_ERR_SUCCESS)
        throw Error(final_path, "cannot write: " + exr_message(rv));
    impl->ctx = Context(c);
    for (int p = 0; p < count && rv == EXR_ERR_SUCCESS; ++p) {
        const char* name = nullptr;
        exr_get_name(src.get(), p, &name);
        int index = 0;
        rv = exr_add_part(c, name, impl->parts[size_t(p)].storage, &index);
        if (rv == EXR_ERR_SUCCESS)
            rv = exr_copy_unset_attributes(c, index, src.get(), p);
    }
    if (rv == EXR_ERR_SUCCESS)
        rv = exr_write_header(c);
    if (rv != EXR_ERR_SUCCESS)
        impl->fail("cannot write the header", rv);
    return std::unique_ptr<ExrChunkWriter>(new ExrChunkWriter(std::move(impl)));
}

int ExrChunkWriter::chunk_rows(int part) const { return impl_->parts[size_t(part)].chunk_rows; }

void ExrChunkWriter::add_rows(int part, int level, int y0, int y1, const float* rows) {
    Impl& m = *impl_;
    const PartLayout& L = m.parts[size_t(part)];
    const int width = L.levels[size_t(level)].first;
    m.advance(part, level, y0, y1);
    for (int cy = y0; cy < y1; cy += L.chunk_rows) {
        const int cy1 = std::min(y1, cy + L.chunk_rows);
        const int ntiles = L.storage == EXR_STORAGE_TILED ? (width + L.tile_w - 1) / L.tile_w : 1;
        for (int tx = 0; tx < ntiles; ++tx) {
            auto c = std::make_unique<Chunk>();
            c->part = part;
            c->level = level;
            if (L.storage == EXR_STORAGE_TILED) {
                c->x = tx;
                c->y = cy / L.chunk_rows;
                m.pack_tile(L, width, tx, c->y, cy1 - cy, y0, rows, c->bytes);
            } else {
                c->y = cy;
                m.pack_scanlines(L, width, cy - y0, cy1 - y0, rows, c->bytes);
            }
            c->raw_size = c->bytes.size();
            m.submit(std::move(c));
        }
        m.drain(kMaxPendingBytes);
    }
}

ExrChunkWriter::Tiles ExrChunkWriter::compress_tiles(int part, int level, int y0, int y1,
                                                     const float* rows) const {
    const Impl& m = *impl_;
    const PartLayout& L = m.parts[size_t(part)];
    const int width = L.levels[size_t(level)].first, height = L.levels[size_t(level)].second;
    TEXKIT_CHECK(L.storage == EXR_STORAGE_TILED && y0 % L.chunk_rows == 0 && y0 < y1 &&
                 (y1 % L.chunk_rows == 0 || y1 == height) && y1 <= height);
    const int ntx = (width + L.tile_w - 1) / L.tile_w;
    const int nty = (y1 - y0 + L.chunk_rows - 1) / L.chunk_rows;
    Tiles tiles(size_t(ntx) * size_t(nty));
    texkit::parallel_for(
        int64_t(0), int64_t(tiles.size()),
        [&](int64_t i) {
            const int ty = y0 / L.chunk_rows + int(i) / ntx, tx = int(i) % ntx;
            const int th = std::min(L.chunk_rows, y1 - ty * L.chunk_rows);
            m.pack_tile(L, width, tx, ty, th, y0, rows, tiles[size_t(i)]);
            compress_chunk(L.compression, tiles[size_t(i)]);
        },
        parallel_options(m.threads));
    return tiles;
}

void ExrChunkWriter::add_compressed(int part, int level, int y0, int y1, Tiles&& tiles) {
    Impl& m = *impl_;
    const PartLayout& L = m.parts[size_t(part)];
    const int ntx = (L.levels[size_t(level)].first + L.tile_w - 1) / L.tile_w;
    const int nty = (y1 - y0 + L.chunk_rows - 1) / L.chunk_rows;
    TEXKIT_CHECK(L.storage == EXR_STORAGE_TILED && tiles.size() == size_t(ntx) * size_t(nty));
    m.advance(part, level, y0, y1);
    m.drain(0);  // what add_rows() queued comes first in the file
    Chunk c;
    c.part = part;
    c.level = level;
    for (size_t i = 0; i < tiles.size(); ++i) {
        c.x = int(i) % ntx;
        c.y = y0 / L.chunk_rows + int(i) / ntx;
        c.bytes.swap(tiles[i]);
        m.write_chunk(c);
        std::vector<unsigned char>().swap(c.bytes);
    }
}

void ExrChunkWriter::patch_header(const std::string& from, const std::string& to) {
    Impl& m = *impl_;
    TEXKIT_CHECK(from.size() == to.size() && !from.empty());
    const int fd = ::open(m.path.c_str(), O_RDWR | O_CLOEXEC);
    if (fd < 0)
        throw Error(m.final_path, std::string("cannot reopen to finish the header: ") +
                                      std::strerror(errno));
    // The C core writes the same attributes as OpenImageIO's header, in its
    // own order: the value is within about that many bytes of the start.
    std::vector<char> head(2 * m.header_bytes + 4096);
    const ssize_t n = ::pread(fd, head.data(), head.size(), 0);
    const std::string_view text(head.data(), n > 0 ? size_t(n) : 0);
    const size_t at = text.find(from);
    const bool once = at != std::string_view::npos && text.find(from, at + 1) == std::string_view::npos;
    const bool written = once && ::pwrite(fd, to.data(), to.size(), off_t(at)) == ssize_t(to.size());
    const int err = errno;
    ::close(fd);
    if (!written)
        throw Error(m.final_path, once ? std::string("cannot finish the header: ") + std::strerror(err)
                                       : std::string("internal error: the header's late value is "
                                                     "not there exactly once"));
}

void ExrChunkWriter::finish() {
    Impl& m = *impl_;
    // A MIP file given fewer levels than it has (a caller that writes level
    // 0 only) gets zeros for the rest, so that the file is whole: OpenEXR's
    // C core deletes an incomplete file in exr_finish(), and reports no
    // error.
    while (m.next_part < int(m.parts.size())) {
        const PartLayout& L = m.parts[size_t(m.next_part)];
        const auto [w, h] = L.levels[size_t(m.next_level)];
        const int y1 = std::min(h, m.next_y + L.chunk_rows);
        const std::vector<float> zeros(size_t(w) * size_t(y1 - m.next_y) * size_t(L.nchannels));
        add_rows(m.next_part, m.next_level, m.next_y, y1, zeros.data());
    }
    m.drain(0);
    exr_context_t c = m.ctx.release();
    const exr_result_t rv = exr_finish(&c);
    if (rv != EXR_ERR_SUCCESS)
        m.fail("cannot finish writing", rv);
}

}  // namespace texkit
