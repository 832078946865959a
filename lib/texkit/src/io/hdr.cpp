#include "texkit/io/hdr.h"

#include "texkit/io/codecs.h"
#include "texkit/core/error.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

namespace texkit {

namespace {

// "-Y H +X W" and its seven siblings, as OpenImageIO numbers them.
int orientation_of(const char* a, const char* b) {
    static const struct { const char *first, *second; int value; } kOrders[] = {
        {"-Y", "+X", 1}, {"-Y", "-X", 2}, {"+Y", "-X", 3}, {"+Y", "+X", 4},
        {"+X", "-Y", 5}, {"-X", "-Y", 6}, {"-X", "+Y", 7}, {"+X", "+Y", 8}};
    for (const auto& o : kOrders)
        if (!std::strcmp(a, o.first) && !std::strcmp(b, o.second))
            return o.value;
    return 0;
}

class HdrInput final : public SingleImageInput {
public:
    HdrInput(std::FILE* f, const std::string& path) : file_(f), path_(path) {}
    ~HdrInput() override {
        if (file_)
            std::fclose(file_);
    }
    bool read_header();
    const char* format_name() const override { return "hdr"; }
    const ImageSpec& spec() const override { return spec_; }
    bool read_scanlines(int subimage, int miplevel, int ybegin, int yend, int chbegin, int chend,
                        TypeDesc format, void* data) override;

private:
    bool read_rgbe_row(std::vector<unsigned char>& rgbe);
    bool read_flat(unsigned char* rgbe, int n, bool have_first4, const unsigned char* first4);
    std::FILE* file_;
    std::string path_;
    ImageSpec spec_;
    long data_start_ = 0;
    int next_ = 0;  // the next scanline in the file
};

bool HdrInput::read_header() {
    char line[512];
    if (!std::fgets(line, sizeof line, file_) || std::strncmp(line, "#?", 2) != 0)
        return fail("not a Radiance HDR file");
    bool rgbe = true;
    for (;;) {
        if (!std::fgets(line, sizeof line, file_))
            return fail("ends inside its header");
        if (line[0] == '\n' || (line[0] == '\r' && line[1] == '\n'))
            break;
        if (!std::strncmp(line, "FORMAT=", 7))
            rgbe = !std::strncmp(line + 7, "32-bit_rle_rgbe", 15);
    }
    if (!rgbe)
        return fail("holds XYZE or another format than 32-bit_rle_rgbe");
    char a[3] = {0}, b[3] = {0};
    int n1 = 0, n2 = 0;
    if (!std::fgets(line, sizeof line, file_) ||
        std::sscanf(line, "%2s %d %2s %d", a, &n1, b, &n2) != 4 || !orientation_of(a, b))
        return fail("has no resolution line (such as -Y 512 +X 1024)");
    // The first count is the scanlines, the second their length, whichever
    // axes they name (Orientation says which); OpenImageIO takes them so.
    const int w = n2, h = n1;
    if (w <= 0 || h <= 0)
        return fail("has no pixels (" + std::to_string(n1) + "x" + std::to_string(n2) + ")");
    spec_ = ImageSpec(w, h, 3, TypeFloat);
    spec_.attribute("Orientation", orientation_of(a, b));
    spec_.attribute("oiio:ColorSpace", "linear");
    data_start_ = std::ftell(file_);
    return true;
}

bool HdrInput::read_flat(unsigned char* rgbe, int n, bool have_first4, const unsigned char* first4) {
    size_t off = 0;
    if (have_first4) {
        std::memcpy(rgbe, first4, 4);
        off = 4;
    }
    const size_t want = size_t(n) * 4 - off;
    return std::fread(rgbe + off, 1, want, file_) == want || fail("is truncated (a scanline ends early)");
}

// One scanline of RGBE quadruples: run-length encoded (2 2 hi lo, then the
// four components one after the other in runs) or flat.
bool HdrInput::read_rgbe_row(std::vector<unsigned char>& rgbe) {
    const int w = spec_.width;
    rgbe.resize(size_t(w) * 4);
    unsigned char head[4];
    if (w < 8 || w > 0x7fff)
        return read_flat(rgbe.data(), w, false, nullptr);
    if (std::fread(head, 1, 4, file_) != 4)
        return fail("is truncated (a scanline ends early)");
    if (head[0] != 2 || head[1] != 2 || (head[2] & 0x80))
        return read_flat(rgbe.data(), w, true, head);
    if ((head[2] << 8 | head[3]) != w)
        return fail("has a scanline of the wrong width");
    std::vector<unsigned char> plane(static_cast<size_t>(w));
    for (int c = 0; c < 4; ++c) {
        for (int x = 0; x < w;) {
            int count = std::fgetc(file_);
            if (count == EOF)
                return fail("is truncated (a scanline ends early)");
            const bool run = count > 128;
            if (run)
                count -= 128;
            if (count == 0 || count > w - x)
                return fail("has bad scanline data");
            if (run) {
                const int v = std::fgetc(file_);
                if (v == EOF)
                    return fail("is truncated (a scanline ends early)");
                std::memset(plane.data() + x, v, size_t(count));
            } else if (std::fread(plane.data() + x, 1, size_t(count), file_) != size_t(count)) {
                return fail("is truncated (a scanline ends early)");
            }
            x += count;
        }
        for (int x = 0; x < w; ++x)
            rgbe[size_t(x) * 4 + size_t(c)] = plane[size_t(x)];
    }
    return true;
}

void rgbe_to_float(const unsigned char* rgbe, float* out, int n) {
    for (int i = 0; i < n; ++i, rgbe += 4, out += 3) {
        if (rgbe[3]) {
            const float f = std::ldexp(1.0f, int(rgbe[3]) - (128 + 8));
            out[0] = rgbe[0] * f;
            out[1] = rgbe[1] * f;
            out[2] = rgbe[2] * f;
        } else {
            out[0] = out[1] = out[2] = 0.0f;
        }
    }
}

bool HdrInput::read_scanlines(int subimage, int miplevel, int ybegin, int yend, int chbegin, int chend,
                              TypeDesc format, void* data) {
    if (subimage != 0 || miplevel != 0 || ybegin < 0 || yend > spec_.height || ybegin > yend)
        return fail("no such scanlines");
    if (ybegin < next_) {
        std::fseek(file_, data_start_, SEEK_SET);
        next_ = 0;
    }
    std::vector<unsigned char> rgbe;
    std::vector<float> row(size_t(spec_.width) * 3);
    const size_t out_row = size_t(spec_.width) * size_t(chend - chbegin) * format.size();
    for (; next_ < yend; ++next_) {
        if (!read_rgbe_row(rgbe))
            return false;
        if (next_ < ybegin)
            continue;
        rgbe_to_float(rgbe.data(), row.data(), spec_.width);
        unsigned char* dst = static_cast<unsigned char*>(data) + out_row * size_t(next_ - ybegin);
        if (!convert_pixels(TypeFloat, row.data(), 3, chbegin, chend, format, dst, size_t(spec_.width)))
            return fail(std::string("cannot convert float to ") + format.c_str());
    }
    return true;
}

}  // namespace

std::unique_ptr<ImageInput> open_hdr_input(const std::string& path) {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f)
        throw Error(path, std::string("cannot open: ") + std::strerror(errno));
    char magic[2] = {0, 0};
    if (std::fread(magic, 1, 2, f) != 2 || magic[0] != '#' || magic[1] != '?') {
        std::fclose(f);
        return nullptr;
    }
    std::rewind(f);
    auto in = std::make_unique<HdrInput>(f, path);
    if (!in->read_header())
        throw Error(path, "cannot read: " + in->geterror());
    return in;
}

namespace {

// Walter's float2rgbe: the largest component's exponent, mantissas truncated.
void float_to_rgbe(const float* rgb, unsigned char* rgbe) {
    float v = std::max(rgb[0], std::max(rgb[1], rgb[2]));
    if (!(v >= 1e-32f) || !std::isfinite(v)) {  // (NaN and infinity too: no exponent)
        rgbe[0] = rgbe[1] = rgbe[2] = rgbe[3] = 0;
        return;
    }
    int e = 0;
    const double scale = std::frexp(v, &e) * 256.0 / v;
    // (A negative component has no code: 0, where a cast would be undefined.)
    auto code = [&](float c) { return c > 0 ? (unsigned char)(c * scale) : (unsigned char)0; };
    rgbe[0] = code(rgb[0]);
    rgbe[1] = code(rgb[1]);
    rgbe[2] = code(rgb[2]);
    rgbe[3] = (unsigned char)(e + 128);
}

// Walter's RGBE_WriteBytes_RLE: runs of 4 or more as (128 + n, value), the
// bytes before them literally (at most 128 a count), a short run before a
// long one as a run.
void rle_bytes(const unsigned char* data, int n, std::vector<unsigned char>& out) {
    const int kMinRun = 4;
    int cur = 0;
    while (cur < n) {
        int beg = cur, run = 0, old_run = 0;
        while (run < kMinRun && beg < n) {
            beg += run;
            old_run = run;
            run = 1;
            while (beg + run < n && run < 127 && data[beg] == data[beg + run])
                ++run;
        }
        if (old_run > 1 && old_run == beg - cur) {
            out.push_back((unsigned char)(128 + old_run));
            out.push_back(data[cur]);
            cur = beg;
        }
        while (cur < beg) {
            const int literal = std::min(beg - cur, 128);
            out.push_back((unsigned char)literal);
            out.insert(out.end(), data + cur, data + cur + literal);
            cur += literal;
        }
        if (run >= kMinRun) {
            out.push_back((unsigned char)(128 + run));
            out.push_back(data[beg]);
            cur += run;
        }
    }
}

}  // namespace

void write_hdr(const std::string& path, const std::string& final_path, int width, int height, const float* rgb) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f)
        throw Error(final_path, std::string("cannot create: ") + std::strerror(errno));
    bool ok = std::fprintf(f, "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y %d +X %d\n", height, width) > 0;
    std::vector<unsigned char> rgbe(static_cast<size_t>(width) * 4), plane(static_cast<size_t>(width)), out;
    for (int y = 0; ok && y < height; ++y) {
        const float* row = rgb + size_t(y) * size_t(width) * 3;
        for (int x = 0; x < width; ++x)
            float_to_rgbe(row + size_t(x) * 3, rgbe.data() + size_t(x) * 4);
        out.clear();
        if (width < 8 || width > 0x7fff) {
            out = rgbe;
        } else {
            out = {2, 2, (unsigned char)(width >> 8), (unsigned char)(width & 0xff)};
            for (int c = 0; c < 4; ++c) {
                for (int x = 0; x < width; ++x)
                    plane[size_t(x)] = rgbe[size_t(x) * 4 + size_t(c)];
                rle_bytes(plane.data(), width, out);
            }
        }
        ok = std::fwrite(out.data(), 1, out.size(), f) == out.size();
    }
    const int err = errno;
    if (std::fclose(f) != 0 || !ok)
        throw Error(final_path, std::string("cannot write: ") + std::strerror(ok ? errno : err ? err : ENOSPC));
}

}  // namespace texkit
