// An OBJ file in chunks (objparse.h): each task reads and parses the lines
// that start in its chunk; the chunks are then checked against each other
// (negative indices, indices past the end) and joined in file order.
#include "texkit/scene/objparse.h"

#include "texkit/core/parallel.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cerrno>
#include <climits>
#include <cstring>
#include <mutex>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace texkit {

namespace {

bool line_end(char c) { return c == '\n' || c == '\r'; }

// n bytes at offset at of fd into to; false on an error or an early end.
bool read_at(int fd, char* to, size_t n, uint64_t at) {
    while (n > 0) {
        const ssize_t r = ::pread(fd, to, n, off_t(at));
        if (r < 0 && errno == EINTR)
            continue;
        if (r <= 0)
            return false;
        to += r;
        n -= size_t(r);
        at += uint64_t(r);
    }
    return true;
}

// The bytes of the lines that start in [from, to) of a file of size bytes:
// buf holds [from - 1, ...) (the byte before tells whether from starts a
// line) and on past to, to the end of the line that crosses it; [b, e) of
// buf are those lines. Null, or what kept them from being read.
const char* read_chunk(int fd, uint64_t size, uint64_t from, uint64_t to, int64_t max_line, std::vector<char>& buf,
                       size_t& b, size_t& e) {
    const uint64_t start = from > 0 ? from - 1 : 0;
    buf.resize(size_t(to - start));
    if (!read_at(fd, buf.data(), buf.size(), start))
        return "a read error";
    e = size_t(to - start);  // where the next chunk's lines start
    if (!line_end(buf[e - 1])) {
        for (;;) {  // on to the end of the line that crosses to
            while (e < buf.size() && !line_end(buf[e]))
                ++e;
            const uint64_t at = start + buf.size();
            if (e < buf.size() || at == size)
                break;
            if (int64_t(at - to) > max_line)
                return "a line over the limit";
            const size_t n = size_t(std::min<uint64_t>(size - at, 1 << 16));
            buf.resize(buf.size() + n);
            if (!read_at(fd, buf.data() + e, n, at))
                return "a read error";
        }
    }
    b = from > 0 ? 1 : 0;
    if (from > 0 && !line_end(buf[0]))  // the end of a line of the chunk before
        while (b < e && !line_end(buf[b]))
            ++b;
    return nullptr;
}

struct File {
    int fd = -1;
    ~File() {
        if (fd >= 0)
            ::close(fd);
    }
};

// Reads and parses every chunk (all of them stop once one is unsure).
std::vector<ObjChunk> parse_chunks(int fd, uint64_t size, const ObjParseOptions& opts) {
    const uint64_t step = uint64_t(std::max<int64_t>(opts.chunk_bytes, 1));
    std::vector<ObjChunk> chunks(size_t((size + step - 1) / step));
    std::atomic<bool> stop{false};
    std::atomic<uint64_t> read{0};
    std::mutex report;
    uint64_t reported = 0;  // (the largest count, under the mutex: the calls may come out of order)
    obj_tasks(
        int64_t(chunks.size()), opts.threads,
        [&](int64_t k) {
            if (stop.load())
                return;
            ObjChunk& c = chunks[size_t(k)];
            thread_local std::vector<char> buf;
            size_t b = 0, e = 0;
            const uint64_t from = uint64_t(k) * step, to = std::min(size, from + step);
            c.unsure = read_chunk(fd, size, from, to, opts.limits.max_line_bytes, buf, b, e);
            if (from == 0 && e >= 3 && std::memcmp(buf.data(), "\xEF\xBB\xBF", 3) == 0)
                b = 3;  // UTF-8's byte-order mark (Windows' Notepad writes one): no part of line 1
            if (!c.unsure)
                parse_obj_range(buf.data() + b, buf.data() + e, opts.limits, c);
            if (c.unsure)
                stop.store(true);
            const uint64_t done = read.fetch_add(to - from) + (to - from);
            if (opts.on_read) {
                std::lock_guard<std::mutex> lock(report);
                reported = std::max(reported, done);
                opts.on_read(reported);
            }
        });
    return chunks;
}

// The counts before each chunk: v, vt, vn lines, faces, corners.
struct Offsets {
    std::vector<std::array<int64_t, 5>> at;  // one more than the chunks: the totals last
};

Offsets offsets(const std::vector<ObjChunk>& chunks) {
    Offsets o;
    o.at.assign(chunks.size() + 1, {0, 0, 0, 0, 0});
    for (size_t k = 0; k < chunks.size(); ++k) {
        const ObjChunk& c = chunks[k];
        o.at[k + 1] = {o.at[k][0] + c.count[0], o.at[k][1] + c.count[1], o.at[k][2] + c.count[2],
                       o.at[k][3] + int64_t(c.geo.face_sizes.size()), o.at[k][4] + int64_t(c.geo.corners.size())};
    }
    return o;
}

// What ObjLineCheck checks across lines: negative indices not before the
// first element, positive ones not past the last. Null when all hold.
const char* check_across(const std::vector<ObjChunk>& chunks, const Offsets& o) {
    const auto& total = o.at.back();
    for (int kind = 0; kind < 3; ++kind) {
        if (total[size_t(kind)] > INT32_MAX)
            return "over 2^31 elements of a kind";
        for (size_t k = 0; k < chunks.size(); ++k) {
            if (chunks[k].min_relative[kind] + o.at[k][size_t(kind)] < 0)
                return "a negative index before the first element";
            if (chunks[k].max_index[kind] > total[size_t(kind)])
                return "an index past the last element";
        }
    }
    return nullptr;
}

template <class T>
void put(std::vector<T>& from, std::vector<T>& to, size_t at) {
    std::copy(from.begin(), from.end(), to.begin() + std::ptrdiff_t(at));
    std::vector<T>().swap(from);
}

// The chunks, in file order, into out (each chunk's storage freed as it is
// copied), negative indices moved by the counts before their chunk.
void join(std::vector<ObjChunk>& chunks, const Offsets& o, bool colors, int threads, ObjGeometry& out) {
    const auto& total = o.at.back();
    out.vertices.resize(size_t(3 * total[0]));
    out.texcoords.resize(size_t(2 * total[1]));
    out.normals.resize(size_t(3 * total[2]));
    out.colors.resize(colors ? out.vertices.size() : 0);
    out.face_sizes.resize(size_t(total[3]));
    out.corners.resize(size_t(total[4]));
    obj_tasks(
        int64_t(chunks.size()), threads,
        [&](int64_t i) {
            ObjChunk& c = chunks[size_t(i)];
            const auto& at = o.at[size_t(i)];
            for (uint64_t r : c.relative) {
                ObjCorner& k = c.geo.corners[size_t(r / 3)];
                int32_t* index[3] = {&k.v, &k.vt, &k.vn};
                *index[r % 3] += int32_t(at[r % 3]);
            }
            put(c.geo.vertices, out.vertices, size_t(3 * at[0]));
            put(c.geo.texcoords, out.texcoords, size_t(2 * at[1]));
            put(c.geo.normals, out.normals, size_t(3 * at[2]));
            if (colors)
                put(c.geo.colors, out.colors, size_t(3 * at[0]));
            put(c.geo.face_sizes, out.face_sizes, size_t(at[3]));
            put(c.geo.corners, out.corners, size_t(at[4]));
        });
    for (size_t k = 0; k < chunks.size(); ++k) {
        for (ObjMaterialLine& m : chunks[k].geo.material_lines) {
            m.faces_before += uint64_t(o.at[k][3]);
            out.material_lines.push_back(std::move(m));
        }
        out.polylines += chunks[k].geo.polylines;
        out.short_faces += chunks[k].geo.short_faces;
        out.points += chunks[k].geo.points;
    }
}

}  // namespace

void obj_tasks(int64_t n, int threads, const std::function<void(int64_t)>& task) {
    if (n <= 1 || threads == 1) {
        for (int64_t i = 0; i < n; ++i)
            task(i);
        return;
    }
    texkit::parallel_for(0, n, task, parallel_options(threads));
}

std::string parse_obj_lines(const std::string& path, const ObjParseOptions& opts, ObjGeometry& out) {
    File f;
    f.fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    struct stat st;
    if (f.fd < 0 || ::fstat(f.fd, &st) != 0 || !S_ISREG(st.st_mode))
        return "cannot be opened as a regular file";
    std::vector<ObjChunk> chunks = parse_chunks(f.fd, uint64_t(st.st_size), opts);
    bool colors = true;
    for (const ObjChunk& c : chunks) {
        if (c.unsure)
            return c.unsure;
        colors = colors && c.all_colors;
    }
    const Offsets o = offsets(chunks);
    if (const char* why = check_across(chunks, o))
        return why;
    out = ObjGeometry();
    join(chunks, o, colors, opts.threads, out);
    return "";
}

}  // namespace texkit
