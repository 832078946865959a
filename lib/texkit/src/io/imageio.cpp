#include "texkit/io/imageio.h"
#include "texkit/core/magic.h"
#include "texkit/sys/pipes.h"
#include "texkit/core/parallel.h"

#include "texkit/io/pngread.h"
#include "texkit/io/tiffwrite.h"

#include "texkit/core/error.h"
#include "texkit/io/exrwrite.h"
#include "texkit/sys/files.h"
#include "texkit/io/pngwrite.h"
#include "texkit/io/provenance.h"

#include "texkit/io/codecs.h"
#include "texkit/io/hdr.h"
#include "texkit/io/oiioplugin.h"
#include "texkit/core/strutil.h"

#include <condition_variable>
#include <fcntl.h>
#include <map>
#include <thread>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace texkit {

namespace {

// The first bytes of a file (fewer when it is shorter), for the magic checks.
struct FileHead {
    unsigned char b[10] = {0};
    size_t n = 0;
    explicit FileHead(const std::string& path) {
        if (std::FILE* f = std::fopen(path.c_str(), "rb")) {
            n = std::fread(b, 1, sizeof b, f);
            std::fclose(f);
        }
    }
    // A GIF's logical screen (its canvas), 0 x 0 when it is no GIF.
    std::pair<int, int> gif_screen() const {
        if (n < sizeof b || std::memcmp(b, "GIF8", 4) != 0)
            return {0, 0};
        return {b[6] | (b[7] << 8), b[8] | (b[9] << 8)};
    }
};

void check_limits(const std::string& path, const ImageSpec& spec, const Limits& lim);

// Stat-level checks first, so the messages are plain: a FIFO or a device
// is refused before anything opens it (it would block, or never end). A
// GIF's canvas is checked against the limits before OpenImageIO 2.4 opens
// it: its reader allocates the canvas first, and a hostile screen size ends
// in an uncaught std::length_error inside it (found by fuzzing).
void check_input_file(const std::string& path, const Limits& lim = Limits{}) {
    check_regular_file(path);
    struct stat st;
    if (::stat(path.c_str(), &st) == 0 && st.st_size == 0)
        throw Error(path, "is empty (0 bytes)");
    const FileHead head(path);
    if (format_by_magic(head.b, head.n) == "tif")
        check_tiff_structure(path);
    const auto [w, h] = head.gif_screen();
    if (w > 0 || h > 0)
        check_limits(path, ImageSpec(std::max(w, 1), std::max(h, 1), 4, TypeDesc::UINT8), lim);
}

int64_t file_size(const std::string& path) {
    struct stat st;
    return ::stat(path.c_str(), &st) == 0 ? int64_t(st.st_size) : 0;
}

// Some codecs (libpng) print their own complaints on stderr before
// OpenImageIO reports the same error to us; texkit says it in one line.
// This keeps stderr closed while a file is opened and decoded. Descriptor 2
// belongs to the process, and a stream decodes in a thread of its own: the
// first of overlapping QuietStderrs saves it, the last one restores it.
class QuietStderr {
public:
    QuietStderr() {
        std::lock_guard<std::mutex> lock(mutex());
        if (depth()++ > 0)
            return;
        std::fflush(stderr);
        saved() = ::dup(2);
        int devnull = ::open("/dev/null", O_WRONLY);
        if (saved() >= 0 && devnull >= 0)
            ::dup2(devnull, 2);
        if (devnull >= 0)
            ::close(devnull);
    }
    ~QuietStderr() {
        std::lock_guard<std::mutex> lock(mutex());
        if (--depth() > 0 || saved() < 0)
            return;
        ::dup2(saved(), 2);
        ::close(saved());
        saved() = -1;
    }
    QuietStderr(const QuietStderr&) = delete;
    QuietStderr& operator=(const QuietStderr&) = delete;

private:
    static std::mutex& mutex() {
        static std::mutex m;
        return m;
    }
    static int& depth() {
        static int d = 0;
        return d;
    }
    static int& saved() {
        static int fd = -1;
        return fd;
    }
};


void check_limits(const std::string& path, const ImageSpec& spec, const Limits& lim) {
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
        throw Error(path, "has no pixels (its header says " + std::to_string(spec.width) + "x" +
                              std::to_string(spec.height) + ", " + std::to_string(spec.nchannels) + " channels)");
    if (spec.nchannels > lim.max_channels)
        throw Error(path, "has " + std::to_string(spec.nchannels) + " channels, over the limit of " +
                              std::to_string(lim.max_channels) + " (raise it with --limit channels=N)");
    if (spec.width > lim.max_side || spec.height > lim.max_side)
        throw Error(path, "is " + std::to_string(spec.width) + "x" +
                              std::to_string(spec.height) + ", over the limit of " +
                              std::to_string(lim.max_side) +
                              " pixels per side (raise it with --max-side)");
    const double bytes = double(spec.width) * spec.height * spec.nchannels * 4.0;
    if (bytes > double(lim.max_bytes))
        throw Error(path, "needs " + std::to_string(int64_t(std::ceil(bytes / (1 << 20)))) +
                              " MiB as float pixels, over the limit of " +
                              std::to_string(lim.max_bytes >> 20) +
                              " MiB (raise it with --max-gib)");
    // A header that claims far more pixels than its file could hold is a
    // damaged (or hostile) file; a real image compresses 10000:1 rarely.
    const double pixels = double(spec.width) * double(spec.height);
    const int64_t size = file_size(path);
    if (size > 0 && pixels > double(size) * double(lim.max_pixels_per_byte))
        throw Error(path, "claims " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                              " pixels in a file of " + std::to_string(size) + " bytes, over " +
                              std::to_string(lim.max_pixels_per_byte) +
                              " pixels a byte (damaged? raise it with --limit pixels-per-byte=N)");
    if (spec.depth > 1)
        throw Error(path, "is a volume (depth > 1); only 2-D images are textures");
    if (spec.deep)
        throw Error(path, "holds deep pixels; only flat images are textures");
}

// NaN and Inf pixels, unless the caller takes them (ReadOptions::allow_nonfinite).
void refuse_nonfinite(const std::string& path, const Image& img, const ReadOptions& opts, int level = 0) {
    if (opts.allow_nonfinite)
        return;
    const NonFinite bad = find_nonfinite(img);
    if (bad.count)
        throw Error(path, "has " + std::to_string(bad.count) + " NaN or infinite value(s), the first at pixel (" +
                              std::to_string(bad.x) + ", " + std::to_string(bad.y) + ") channel " +
                              std::to_string(bad.c) + (level ? " of MIP level " + std::to_string(level) : "") +
                              "; repair them first (mipgen --fixnan black|box3, oiiotool --fixnan)");
}

}  // namespace

// texkit attributes that a TIFF carries in its ImageDescription, one
// "name=value" a line, become attributes again.
void merge_description_attributes(ImageSpec& spec) {
    const std::string desc = spec.get_string_attribute("ImageDescription");
    size_t pos = 0;
    while (pos < desc.size()) {
        size_t end = desc.find('\n', pos);
        if (end == std::string::npos)
            end = desc.size();
        const std::string line = desc.substr(pos, end - pos);
        const size_t eq = line.find('=');
        if (starts_with(line, "texkit:") && eq != std::string::npos &&
            !spec.extra_attribs.contains(line.substr(0, eq)))
            spec.attribute(line.substr(0, eq), line.substr(eq + 1));
        pos = end + 1;
    }
}

std::string file_colorspace(const ImageSpec& spec, const ColorConfig& config) {
    // texkit's own record first: OpenEXR files read back as "Linear"
    // whatever OpenImageIO was told, and TIFF keeps only sRGB.
    std::string cs = spec.get_string_attribute("texkit:colorspace");
    if (cs.empty())
        cs = spec.get_string_attribute("oiio:ColorSpace");
    if (!cs.empty()) {
        std::string r = config.resolve(cs);
        return r.empty() ? cs : r;  // unresolved names are reported by the caller
    }
    if (spec.format.is_floating_point())
        return config.linear();
    return config.resolve("sRGB");
}

ImageSpec read_spec(const std::string& path, int subimage) {
    check_input_file(path);
    QuietStderr quiet;
    auto in = open_image_input(path, false);
    if (subimage > 0 && !in->seek_subimage(subimage, 0))
        throw Error(path, "has no subimage " + std::to_string(subimage));
    ImageSpec spec = in->spec();
    merge_description_attributes(spec);
    return spec;
}

// What read_image() and SourceCodes::read() decide from the header.
struct OpenedInput {
    std::unique_ptr<ImageInput> in;
    ImageSpec spec;
    std::string from;        // the file's colour space ("" for data)
    bool convert = false;    // from != linear
    bool unassociated = false;
};

namespace {

OpenedInput open_input(const std::string& path, const ColorConfig& config,
                       const ReadOptions& opts) {
    check_input_file(path, opts.limits);
    OpenedInput r;
    r.in = open_image_input(path, true);  // unassociated: convert colour before premultiplying
    if (opts.subimage > 0 && !r.in->seek_subimage(opts.subimage, 0))
        throw Error(path, "has no subimage " + std::to_string(opts.subimage));
    r.spec = r.in->spec();
    merge_description_attributes(r.spec);
    check_limits(path, r.spec, opts.limits);
    if (!opts.data) {
        if (!opts.colorspace.empty()) {
            r.from = config.resolve(opts.colorspace);
            if (r.from.empty())
                throw UsageError("--colorspace", "'" + opts.colorspace +
                                                     "' is not a colour space of the OCIO config (" +
                                                     config.source() + ")");
        } else {
            r.from = file_colorspace(r.spec, config);
            if (config.resolve(r.from).empty())
                throw Error(path, "its colour space '" + r.from +
                                      "' is not in the OCIO config; say what it is with "
                                      "--colorspace NAME");
        }
        if (config.is_data(r.from))
            r.from.clear();
        r.convert = !r.from.empty() && r.from != config.linear();
    }
    r.unassociated = r.spec.get_int_attribute("oiio:UnassociatedAlpha", 0) != 0;
    // Data (heights, normals, masks) is filtered channel by channel, never
    // premultiplied: its fourth channel is just another number.
    if (opts.data)
        r.spec.alpha_channel = -1;
    return r;
}

void fill_info(OpenedInput& r, SourceInfo* info) {
    if (!info)
        return;
    info->format = r.in->format_name();
    info->type = r.spec.format;
    info->colorspace = r.from;
    info->width = r.spec.width;
    info->height = r.spec.height;
    info->nchannels = r.spec.nchannels;
    int levels = 1;
    while (r.in->seek_subimage(0, levels))
        ++levels;
    info->nlevels = levels;
}

}  // namespace

// What read() and stream() share: the layout and the code -> linear tables.
std::unique_ptr<SourceCodes> SourceCodes::from_input(const OpenedInput& r, const ColorConfig& config,
                                                    int band_rows) {
    const ImageSpec& spec = r.spec;
    const int a = spec.alpha_channel;
    if (!is_integer_type(spec.format) || spec.tile_width != 0 ||
        !(r.unassociated || a < 0 || !r.convert))
        return nullptr;
    std::unique_ptr<SourceCodes> src(new SourceCodes);
    src->width_ = spec.width;
    src->height_ = spec.height;
    src->nchannels_ = spec.nchannels;
    src->alpha_ = a;
    src->names_ = spec.channelnames;
    src->type_ = spec.format.basetype == TypeDesc::UINT16 ? TypeDesc::UINT16
                                                                 : TypeDesc::UINT8;
    src->colorspace_ = r.from;
    src->unassociated_ = r.unassociated && a >= 0;
    src->band_rows_ = band_rows;
    const int n = src->type_ == TypeDesc::UINT16 ? 65536 : 256;
    std::vector<float> ident = config.table(config.linear(), config.linear(), n);
    std::vector<float> colour = r.convert ? config.table(r.from, config.linear(), n) : ident;
    for (int c = 0; c < spec.nchannels; ++c)
        src->tables_.push_back(is_colour_channel(c, spec.nchannels, a) ? colour : ident);
    const size_t nbands = size_t((spec.height + band_rows - 1) / band_rows);
    src->bands_.resize(nbands);
    src->band_hashes_.resize(nbands);
    return src;
}

// Decodes band b with read(y0, y1, dst) and hashes it for the provenance.
template <class Read>
void SourceCodes::decode_band(size_t b, Read&& read) {
    const int y0 = int(b) * band_rows_, y1 = std::min(height_, y0 + band_rows_);
    std::vector<unsigned char> band(row_bytes() * size_t(y1 - y0));
    read(y0, y1, band.data());
    band_hashes_[b] = hash_bytes(band.data(), band.size(), "");
    bands_[b].swap(band);
}

// Band b through OpenImageIO.
void SourceCodes::decode_band(ImageInput& in, const std::string& path, size_t b) {
    decode_band(b, [&](int y0, int y1, unsigned char* dst) {
        const ImageSpec& spec = in.spec();
        if (!in.read_scanlines(0, 0, spec.y + y0, spec.y + y1, 0, nchannels_, type_, dst))
            throw Error(path, "cannot read pixels (truncated or corrupt?): " + first_line(in.geterror()));
    });
}

std::unique_ptr<SourceCodes> SourceCodes::read(const std::string& path, const ColorConfig& config,
                                               const ReadOptions& opts, SourceInfo* info) {
    QuietStderr quiet;
    OpenedInput r = open_input(path, config, opts);
    std::unique_ptr<SourceCodes> src = from_input(r, config, kBandRows);
    if (!src)
        return nullptr;
    // In bands of scanlines: a whole-image read makes some readers (PNG)
    // hold a second copy of the image; and bands can be freed one by one.
    for (size_t b = 0; b < src->bands_.size(); ++b)
        src->decode_band(*r.in, path, b);
    fill_info(r, info);
    return src;
}

// The decoding thread of a stream, a few bands ahead of its consumer.
struct SourceCodes::Stream {
    static constexpr size_t kAhead = 2;  // bands decoded but not yet taken
    std::string path;
    std::unique_ptr<ImageInput> in;
    std::unique_ptr<PngRowReader> png;  // libspng: a quarter faster than OpenImageIO's PNG reader
    std::thread thread;
    std::mutex mutex;
    std::condition_variable changed;
    size_t decoded = 0, taken = 0;
    bool stop = false;
    std::string error;  // the decoder's Error, as "subject\nmessage"
    std::string error_subject;
};

// libspng's rows for a PNG whose pixels it gives as OpenImageIO would
// (pngread.h): not interlaced (that one is decoded whole), same layout.
static std::unique_ptr<PngRowReader> png_rows_for(const std::string& path, const OpenedInput& r) {
    if (std::string(r.in->format_name()) != "png")
        return nullptr;
    std::unique_ptr<PngRowReader> png = PngRowReader::open(path);
    const ImageSpec& spec = r.spec;
    if (png->header().interlaced || png->width() != spec.width || png->height() != spec.height ||
        png->nchannels() != spec.nchannels || png->type() != spec.format || spec.x != 0 || spec.y != 0)
        return nullptr;
    return png;
}

std::unique_ptr<SourceCodes> SourceCodes::stream(const std::string& path, const ColorConfig& config,
                                                 const ReadOptions& opts, SourceInfo* info,
                                                 int band_rows) {
    std::unique_ptr<SourceCodes> src;
    auto st = std::make_unique<Stream>();
    {
        QuietStderr quiet;
        OpenedInput r = open_input(path, config, opts);
        src = from_input(r, config, band_rows);
        if (!src)
            return nullptr;
        fill_info(r, info);
        r.in->seek_subimage(opts.subimage, 0);
        st->png = png_rows_for(path, r);
        st->in = std::move(r.in);
    }
    st->path = path;
    src->stream_ = std::move(st);
    SourceCodes* self = src.get();
    self->stream_->thread = std::thread([self] { self->decode_ahead(); });
    return src;
}

void SourceCodes::decode_ahead() {
    Stream& st = *stream_;
    for (size_t b = 0; b < bands_.size(); ++b) {
        {
            std::unique_lock<std::mutex> lock(st.mutex);
            st.changed.wait(lock, [&] { return st.stop || b < st.taken + Stream::kAhead; });
            if (st.stop)
                return;
        }
        try {
            // libpng complains on stderr before OpenImageIO tells us.
            QuietStderr quiet;
            if (st.png)
                decode_band(b, [&](int y0, int y1, unsigned char* dst) { st.png->read_rows(y0, y1, dst); });
            else
                decode_band(*st.in, st.path, b);
        } catch (const Error& e) {
            std::lock_guard<std::mutex> lock(st.mutex);
            st.error = e.what();
            st.error_subject = e.subject();
            st.changed.notify_all();
            return;
        } catch (const std::bad_alloc&) {  // (escaping this thread, it would end the process)
            std::lock_guard<std::mutex> lock(st.mutex);
            st.error = "out of memory (ask for a smaller output, or check the input's size)";
            st.error_subject = st.path;
            st.changed.notify_all();
            return;
        }
        std::lock_guard<std::mutex> lock(st.mutex);
        st.decoded = b + 1;
        st.changed.notify_all();
    }
}

bool SourceCodes::next_band(int& y0, int& y1) {
    TEXKIT_CHECK(stream_ != nullptr);
    Stream& st = *stream_;
    std::unique_lock<std::mutex> lock(st.mutex);
    if (st.taken == bands_.size())
        return false;
    st.changed.wait(lock, [&] { return st.decoded > st.taken || !st.error.empty(); });
    if (st.decoded <= st.taken)
        throw Error(st.error_subject, st.error);
    y0 = int(st.taken) * band_rows_;
    y1 = std::min(height_, y0 + band_rows_);
    ++st.taken;
    st.changed.notify_all();
    return true;
}

void SourceCodes::release_band(int y0) {
    std::vector<unsigned char>().swap(bands_[size_t(y0 / band_rows_)]);
}

SourceCodes::~SourceCodes() {
    if (!stream_ || !stream_->thread.joinable())
        return;
    {
        std::lock_guard<std::mutex> lock(stream_->mutex);
        stream_->stop = true;
        stream_->changed.notify_all();
    }
    stream_->thread.join();
}

const unsigned char* SourceCodes::row_codes(int y) const {
    const auto& band = bands_[size_t(y / band_rows_)];
    if (band.empty())
        throw Error("", "internal error: row " + std::to_string(y) + " read after it was freed");
    return band.data() + row_bytes() * size_t(y % band_rows_);
}

void SourceCodes::done_before(int y, Consumer who) const {
    if (!frees_)
        return;
    std::lock_guard<std::mutex> lock(mutex_);
    done_[who] = std::max(done_[who], y);
    const int safe = std::min(done_[0], done_[1]);
    for (int b = 0; (b + 1) * band_rows_ <= safe && size_t(b) < bands_.size(); ++b)
        std::vector<unsigned char>().swap(bands_[size_t(b)]);
}

const float* SourceCodes::row(int y, std::vector<float>& scratch) const {
    const size_t n = size_t(width_) * nchannels_;
    scratch.resize(n);
    float* out = scratch.data();
    const int nc = nchannels_;
    const std::vector<float>* t = tables_.data();
    if (type_ == TypeDesc::UINT16) {
        const uint16_t* in = reinterpret_cast<const uint16_t*>(row_codes(y));
        for (size_t i = 0; i < n; ++i)
            out[i] = t[i % nc][in[i]];
    } else {
        const uint8_t* in = row_codes(y);
        for (size_t i = 0; i < n; ++i)
            out[i] = t[i % nc][in[i]];
    }
    if (unassociated_)
        for (int x = 0; x < width_; ++x) {
            float* p = out + size_t(x) * nc;
            for (int c = 0; c < nc; ++c)
                if (c != alpha_)
                    p[c] *= p[alpha_];
        }
    return out;
}

bool SourceCodes::codes(int y0, int y1, TypeDesc t, const std::string& cs,
                        bool unassociated, void* dst) const {
    if (t.basetype != type_.basetype || cs != colorspace_)
        return false;
    if (alpha_ >= 0 && unassociated != unassociated_ && !unassociated_)
        return false;  // never: associated sources are not kept as codes
    const size_t rb = row_bytes();
    for (int y = y0; y < y1; ++y) {
        const unsigned char* src = row_codes(y);
        unsigned char* out = static_cast<unsigned char*>(dst) + rb * size_t(y - y0);
        if (alpha_ < 0 || unassociated == unassociated_) {
            std::memcpy(out, src, rb);
            continue;
        }
        // Unassociated codes to associated: colour code times the alpha code.
        auto assoc = [&](auto* o, const auto* in, uint64_t maxcode) {
            const int nc = nchannels_, a = alpha_;
            for (int x = 0; x < width_; ++x, in += nc, o += nc)
                for (int c = 0; c < nc; ++c)
                    o[c] = c == a ? in[c]
                                : (uint64_t(in[c]) * in[a] * 2 + maxcode) / (2 * uint64_t(maxcode));
        };
        if (type_ == TypeDesc::UINT16)
            assoc(reinterpret_cast<uint16_t*>(out), reinterpret_cast<const uint16_t*>(src), 65535u);
        else
            assoc(out, src, 255u);
    }
    return true;
}

std::string SourceCodes::hash() const {
    std::string layout = std::to_string(width_) + "x" + std::to_string(height_) + "x" +
                         std::to_string(nchannels_) + ":" + type_.c_str();
    for (const auto& n : names_)
        layout += ":" + n;
    std::string parts;
    for (const auto& h : band_hashes_) {
        TEXKIT_CHECK(!h.empty());  // a stream hashes its bands as they are decoded
        parts += h;
    }
    return hash_string(parts + layout);
}

Image SourceCodes::to_image(int threads) const {
    Image img(width_, height_, nchannels_);
    img.channelnames = names_;
    img.alpha_channel = alpha_;
    texkit::parallel_for_chunked(
        0, height_, 0,
        [&](int64_t y0, int64_t y1) {
            std::vector<float> scratch;
            for (int64_t y = y0; y < y1; ++y) {
                const float* r = row(int(y), scratch);
                std::copy(r, r + size_t(width_) * nchannels_, img.row(int(y)));
            }
        },
        parallel_options(threads));
    return img;
}

Image read_image(const std::string& path, const ColorConfig& config,
                 const ReadOptions& opts, SourceInfo* info) {
    if (opts.subimage == 0)
        if (auto codes = SourceCodes::read(path, config, opts, info))
            return codes->to_image(opts.threads);
    QuietStderr quiet;
    OpenedInput r = open_input(path, config, opts);
    const ImageSpec& spec = r.spec;
    Image img(spec.width, spec.height, spec.nchannels);
    img.channelnames = spec.channelnames;
    img.alpha_channel = spec.alpha_channel;
    if (!r.in->read_image(opts.subimage, 0, 0, spec.nchannels, TypeFloat, img.pixels.data()))
        throw Error(path, "cannot read pixels (truncated or corrupt?): " +
                              first_line(r.in->geterror()));
    refuse_nonfinite(path, img, opts);
    if (r.convert)
        config.convert(img, r.from, config.linear(), !r.unassociated, opts.threads);
    if (r.unassociated && img.alpha_channel >= 0)
        premultiply(img);
    fill_info(r, info);
    return img;
}

int count_subimages(const std::string& path) {
    QuietStderr quiet;
    check_input_file(path);
    auto in = open_image_input(path, false);
    int n = 1;
    while (in->seek_subimage(n, 0))
        ++n;
    return n;
}

Pyramid read_pyramid(const std::string& path, const ColorConfig& config, const ReadOptions& opts) {
    QuietStderr quiet;
    OpenedInput r = open_input(path, config, opts);
    Pyramid levels;
    for (int m = 0; r.in->seek_subimage(opts.subimage, m); ++m) {
        const ImageSpec spec = r.in->spec();
        Image img(spec.width, spec.height, spec.nchannels);
        img.channelnames = spec.channelnames;
        img.alpha_channel = spec.alpha_channel;
        if (!r.in->read_image(opts.subimage, m, 0, spec.nchannels, TypeFloat, img.pixels.data()))
            throw Error(path, "cannot read MIP level " + std::to_string(m) +
                                  " (truncated or corrupt?): " + first_line(r.in->geterror()));
        refuse_nonfinite(path, img, opts, m);
        if (r.convert)
            config.convert(img, r.from, config.linear(), !r.unassociated, opts.threads);
        if (r.unassociated && img.alpha_channel >= 0)
            premultiply(img);
        levels.push_back(std::move(img));
    }
    if (levels.empty())
        throw Error(path, "has no image");
    return levels;
}

TypeDesc flat_output_type(const std::string& output, const std::string& datatype) {
    const bool exr = has_extension(output, {"exr"}), png = has_extension(output, {"png"});
    TypeDesc type = !datatype.empty() ? parse_datatype(datatype)
                          : exr             ? TypeDesc::HALF
                          : png             ? TypeDesc::UINT8
                                            : TypeDesc::FLOAT;
    if (exr && is_integer_type(type))
        throw UsageError("-d", "OpenEXR holds half or float, not " + to_string(type));
    if (png && !is_integer_type(type))
        throw UsageError("-d", "PNG holds uint8 or uint16; write .exr or .tif for HDR");
    if (!exr && type.basetype == TypeDesc::HALF)
        type = TypeDesc::FLOAT;  // TIFF holds no half
    return type;
}

TypeDesc parse_datatype(const std::string& word) {
    if (word == "uint8")
        return TypeDesc::UINT8;
    if (word == "uint16")
        return TypeDesc::UINT16;
    if (word == "half")
        return TypeDesc::HALF;
    if (word == "float")
        return TypeDesc::FLOAT;
    throw UsageError("-d", "unknown data type '" + word + "' (use uint8, uint16, half or float)");
}

std::string to_string(TypeDesc t) {
    switch (t.basetype) {
    case TypeDesc::UINT8: return "uint8";
    case TypeDesc::UINT16: return "uint16";
    case TypeDesc::HALF: return "half";
    case TypeDesc::FLOAT: return "float";
    default: return t.c_str();
    }
}

namespace {

const char* const kTiffCompressions[] = {"none", "zip", "lzw", "packbits"};
const char* const kExrCompressions[] = {"none", "rle", "zip", "zips", "piz",
                                        "pxr24", "b44", "b44a", "dwaa", "dwab"};

}  // namespace

std::vector<std::string> compression_words() {
    std::vector<std::string> words(std::begin(kTiffCompressions), std::end(kTiffCompressions));
    for (const char* w : kExrCompressions)
        if (std::find(words.begin(), words.end(), w) == words.end())
            words.push_back(w);
    return words;
}

void check_compression(const std::string& format, const std::string& c) {
    bool ok = false;
    std::string words;
    auto scan = [&](const auto& list) {
        for (const char* w : list) {
            words += std::string(words.empty() ? "" : ", ") + w;
            ok = ok || c == w;
        }
    };
    if (format == "openexr")
        scan(kExrCompressions);
    else
        scan(kTiffCompressions);
    if (!ok)
        throw UsageError("--compression", "'" + c + "' is not " +
                                              (format == "openexr" ? "an OpenEXR" : "a TIFF") +
                                              " compression (use " + words + ")");
}


std::string texture_format_for(const std::string& path) {
    std::string ext = extension_of(path);
    if (ext == "exr")
        return "openexr";
    if (ext == "tif" || ext == "tiff" || ext == "tx")
        return "tiff";
    if (is_stdout(path))
        throw UsageError("--format", ext + " is not a texture format; use --format exr, tif or tx");
    throw UsageError(path, "cannot tell the texture format from the name; use .exr, .tif or .tx");
}

namespace {

// Turns rows [y0, y1) of a linear, premultiplied image into what the file
// stores: integer codes through an Encoder, or floats (converted by OCIO when
// the file's space is not linear). Returns a pointer to the band, which may
// be the image's own memory when nothing needs converting.
class BandConverter {
public:
    BandConverter(const ColorConfig& config, const std::string& to, bool convert,
                  TypeDesc type, bool unassociated, int threads)
        : config_(config), to_(to), convert_(convert), type_(type),
          unassociated_(unassociated), threads_(threads),
          encoder_(config, convert ? to : std::string()) {}

    const void* band(const RowSource& img, int y0, int y1) {
        const void* r = convert_band(img, y0, y1);
        img.done_before(y1, RowSource::kWriter);
        return r;
    }

    const void* convert_band(const RowSource& img, int y0, int y1) {
        const int w = img.width(), nc = img.nchannels(), a = img.alpha_channel();
        const size_t row_values = size_t(w) * nc;
        const size_t n = size_t(y1 - y0) * row_values;
        if (is_integer_type(type_)) {
            const bool u16 = type_.basetype == TypeDesc::UINT16;
            codes_.resize(n * (u16 ? 2 : 1));
            if (img.codes(y0, y1, type_, convert_ ? to_ : std::string(), unassociated_,
                          codes_.data()))
                return codes_.data();
            img.prepare(y0, y1);
            texkit::parallel_for_chunked(
                y0, y1, 0,
                [&](int64_t b0, int64_t b1) {
                    std::vector<float> scratch;
                    for (int64_t y = b0; y < b1; ++y) {
                        const size_t off = size_t(y - y0) * row_values;
                        const float* src = img.row(int(y), scratch);
                        if (u16)
                            encoder_.to_codes(src, reinterpret_cast<uint16_t*>(codes_.data()) + off,
                                              size_t(w), nc, a, unassociated_, 65535.0f);
                        else
                            encoder_.to_codes(src, codes_.data() + off, size_t(w), nc, a,
                                              unassociated_, 255.0f);
                    }
                },
                parallel_options(threads_));
            return codes_.data();
        }
        const bool plain = !convert_ && !(unassociated_ && a >= 0);
        if (plain && img.contiguous())
            return img.contiguous() + size_t(y0) * row_values;
        Image tmp(w, y1 - y0, nc);
        tmp.alpha_channel = a;
        std::vector<float> scratch;
        for (int y = y0; y < y1; ++y) {
            const float* r = img.row(y, scratch);
            std::copy(r, r + row_values, tmp.row(y - y0));
        }
        if (unassociated_)
            unpremultiply(tmp);
        if (convert_)
            config_.convert(tmp, config_.linear(), to_, !unassociated_, threads_);
        floats_.swap(tmp.pixels);
        return floats_.data();
    }

    TypeDesc buffer_type() const { return is_integer_type(type_) ? type_ : TypeFloat; }

private:
    const ColorConfig& config_;
    std::string to_;
    bool convert_;
    TypeDesc type_;
    bool unassociated_;
    int threads_;
    Encoder encoder_;
    std::vector<unsigned char> codes_;
    PixelBuffer floats_;
};

// TIFF stores whole tiles, and OpenImageIO pads the edge tiles of a level
// with whatever its scratch memory holds. Handing it zero-padded tiles one by
// one keeps the file the same bytes from run to run.
bool write_padded_tiles(ImageOutput& out, int width, int y0, int y1, const void* band,
                        TypeDesc type) {
    const ImageSpec& spec = out.spec();
    const int tw = spec.tile_width, th = spec.tile_height, nc = spec.nchannels;
    const size_t px = type.size() * size_t(nc);
    const size_t band_row = px * size_t(width);
    std::vector<unsigned char> tile(px * size_t(tw) * size_t(th));
    const auto* src = static_cast<const unsigned char*>(band);
    for (int ty = y0; ty < y1; ty += th) {
        const int h = std::min(th, y1 - ty);
        for (int tx = 0; tx < width; tx += tw) {
            const int w = std::min(tw, width - tx);
            if (w < tw || h < th)
                std::fill(tile.begin(), tile.end(), 0);
            for (int y = 0; y < h; ++y)
                std::memcpy(tile.data() + size_t(y) * tw * px,
                            src + size_t(ty - y0 + y) * band_row + size_t(tx) * px, size_t(w) * px);
            if (!out.write_tile(tx, ty, 0, type, tile.data()))
                return false;
        }
    }
    return true;
}

// TIFF has no free-form attributes: carry texkit's in the ImageDescription,
// one "name=value" a line (maketx does the same with its oiio:SHA-1);
// read_spec() turns them back.
void pack_description(ImageSpec& spec, const ParamValueList& attributes) {
    std::string desc;
    for (const auto& p : attributes)
        if (starts_with(p.name(), "texkit:"))
            desc += p.name() + "=" + p.get_string() + "\n";
    if (!desc.empty())
        spec.attribute("ImageDescription", desc);
}

ImageSpec make_spec(const RowSource& img, TypeDesc type) {
    ImageSpec spec(img.width(), img.height(), img.nchannels(), type);
    spec.channelnames = img.channelnames();
    spec.alpha_channel = img.alpha_channel();
    return spec;
}

// One level of an OpenEXR part in bands of whole chunks (about 256 rows),
// so that only a band is converted at a time; ExrChunkWriter compresses a
// band while the next one is made.
// band(y0, y1) gives the rows as floats.
template <class Band>
void write_exr_bands(ExrChunkWriter& exr, int part, int level, int height, Band band) {
    const int chunk = exr.chunk_rows(part);
    const int rows = std::max(chunk, 256 / chunk * chunk);
    for (int y0 = 0; y0 < height; y0 += rows) {
        const int y1 = std::min(height, y0 + rows);
        exr.add_rows(part, level, y0, y1, band(y0, y1));
    }
}

void write_exr_bands(ExrChunkWriter& exr, int part, int level, const RowSource& img,
                     BandConverter& conv) {
    write_exr_bands(exr, part, level, img.height(), [&](int y0, int y1) {
        return static_cast<const float*>(conv.band(img, y0, y1));
    });
}

}  // namespace

void write_texture(const std::string& path, const std::string& final_path,
                   const std::vector<Image>& levels, const ColorConfig& config,
                   const TextureWriteOptions& opts) {
    std::vector<ImageRows> rows;
    rows.reserve(levels.size());
    std::vector<const RowSource*> ptrs;
    for (const auto& l : levels) {
        rows.emplace_back(l);
        ptrs.push_back(&rows.back());
    }
    write_texture(path, final_path, ptrs, config, opts);
}

namespace {

// The spec of one level of a tiled texture, as OpenImageIO's writers want it.
ImageSpec texture_level_spec(const RowSource& img, const TextureWriteOptions& opts,
                                   const std::string& format, bool first_level) {
    ImageSpec spec = make_spec(img, opts.type);
    spec.tile_width = opts.tile_w;
    spec.tile_height = opts.tile_h;
    spec.tile_depth = 1;
    spec.attribute("compression", opts.compression);
    // OpenImageIO's writers store levels only for a texture.
    spec.attribute("textureformat", "Plain Texture");
    if (format == "openexr") {
        spec.attribute("openexr:levelmode", 1);     // MIPMAP_LEVELS
        spec.attribute("openexr:roundingmode", 0);  // ROUND_DOWN
    }
    for (const auto& p : opts.attributes)
        spec.attribute(p.name(), p.type(), p.data());
    if (format == "tiff") {
        pack_description(spec, opts.attributes);
        // Classic TIFF ends at 4 GiB; the pyramid is 4/3 of level 0.
        if (first_level && double(spec.image_bytes()) * 4.0 / 3.0 > 3.5 * double(1u << 30))
            spec.attribute("tiff:bigtiff", 1);
    }
    return spec;
}

}  // namespace

struct TextureWriter::Impl {
    std::string path, final_path, format;
    const ColorConfig& config;
    TextureWriteOptions opts;
    std::unique_ptr<ImageOutput> out;
    std::unique_ptr<TiledTiffWriter> tiff;  // TIFF with tiles deflated in parallel
    std::unique_ptr<BandConverter> conv;
    std::unique_ptr<ExrChunkWriter> exr;  // OpenEXR's parallel path (exrwrite.h)
    int nlevels = 0;
    bool closed = false;
    Impl(const ColorConfig& c) : config(c) {}

    // OpenEXR stores levels as MIP levels; TIFF as a chain of subimages
    // that readers treat as the levels of a "textureformat" file (as maketx
    // does).
    void open_oiio_level(const ImageSpec& spec) {
        if (!out)
            out = create_image_output(format, final_path);
        auto mode = nlevels == 0 ? ImageOutput::Create
                                 : (out->supports("mipmap") ? ImageOutput::AppendMIPLevel
                                                            : ImageOutput::AppendSubimage);
        if (!out->open(path, spec, mode))
            throw Error(final_path, "cannot write: " + first_line(out->geterror()));
    }
    bool write_exr_level(const ImageSpec& spec, const RowSource& img);
};

// OpenEXR through ExrChunkWriter, when it covers the spec (false: use
// OpenImageIO). The writer is made with level 0 and takes every level.
bool TextureWriter::Impl::write_exr_level(const ImageSpec& spec, const RowSource& img) {
    if (nlevels == 0)
        exr = ExrChunkWriter::create(path, final_path, {spec}, opts.threads);
    if (!exr)
        return false;
    write_exr_bands(*exr, 0, nlevels, img, *conv);
    ++nlevels;
    return true;
}

TextureWriter::TextureWriter(const std::string& path, const std::string& final_path,
                             const ColorConfig& config, const TextureWriteOptions& opts)
    : impl_(std::make_unique<Impl>(config)) {
    Impl& m = *impl_;
    m.path = path;
    m.final_path = final_path;
    m.opts = opts;
    m.format = opts.format.empty() ? texture_format_for(final_path) : opts.format;
    if (m.format == "openexr" && is_integer_type(opts.type))
        throw UsageError(final_path, "OpenEXR holds half or float, not " + to_string(opts.type) +
                                         "; use -d half|float or a .tif/.tx output");
    if (opts.tile_w < 1 || opts.tile_h < 1 || opts.tile_w > 4096 || opts.tile_h > 4096)
        throw UsageError("--tile", "tile sizes must be between 1 and 4096, not " +
                                       std::to_string(opts.tile_w) + "x" + std::to_string(opts.tile_h));
    if (m.format == "tiff" && (opts.tile_w % 16 || opts.tile_h % 16))
        throw UsageError("--tile", "TIFF tiles must be multiples of 16, not " +
                                       std::to_string(opts.tile_w) + "x" + std::to_string(opts.tile_h));
    const bool convert = !opts.data && !opts.colorspace.empty() &&
                         !config.is_data(opts.colorspace) && opts.colorspace != config.linear();
    m.conv = std::make_unique<BandConverter>(config, opts.colorspace, convert, opts.type, false,
                                             opts.threads);
}

namespace {

// TEXKIT_TIFF_WRITER=oiio writes tiled TIFF through OpenImageIO's own writer,
// one tile at a time: the reference the parallel writer is tested against.
bool oiio_tiff_forced() {
    const char* v = std::getenv("TEXKIT_TIFF_WRITER");
    return v && std::string(v) == "oiio";
}

}  // namespace

TextureWriter::~TextureWriter() {
    if (impl_ && impl_->out && !impl_->closed)
        impl_->out->close();  // the caller's AtomicFile removes what is left
}

void TextureWriter::add_level(const RowSource& img) {
    Impl& m = *impl_;
    const TextureWriteOptions& opts = m.opts;
    ImageSpec spec = texture_level_spec(img, opts, m.format, m.nlevels == 0);
    if (m.format == "openexr" && m.write_exr_level(spec, img))
        return;
    if (m.nlevels == 0 && m.format == "tiff" && tiled_tiff_supports(spec) && !oiio_tiff_forced())
        m.tiff = std::make_unique<TiledTiffWriter>(m.path, m.final_path, opts.threads);
    if (m.tiff)
        m.tiff->begin_level(spec);
    else
        m.open_oiio_level(spec);
    // A band of whole tile rows at a time keeps memory small.
    const int band = std::max(opts.tile_h, 256 / opts.tile_h * opts.tile_h);
    for (int y0 = 0; y0 < img.height(); y0 += band) {
        int y1 = std::min(img.height(), y0 + band);
        const void* buf = m.conv->band(img, y0, y1);
        if (m.tiff) {
            m.tiff->write_band(y0, y1, buf);
            continue;
        }
        bool ok = m.format == "tiff"
                      ? write_padded_tiles(*m.out, img.width(), y0, y1, buf, m.conv->buffer_type())
                      : m.out->write_tiles(0, img.width(), y0, y1, 0, 1, m.conv->buffer_type(), buf);
        if (!ok)
            throw Error(m.final_path, "cannot write: " + first_line(m.out->geterror()));
    }
    if (m.tiff)
        m.tiff->end_level();
    ++m.nlevels;
}

void TextureWriter::close() {
    Impl& m = *impl_;
    if (m.nlevels == 0)
        throw Error(m.final_path, "nothing to write");
    m.closed = true;
    if (m.tiff) {
        m.tiff->close();
        return;
    }
    if (m.exr) {
        m.exr->finish();
        return;
    }
    if (!m.out->close())
        throw Error(m.final_path, "cannot finish writing: " + first_line(m.out->geterror()));
}

namespace {

// The shape of a level, for its spec: no rows.
class LevelShape final : public RowSource {
public:
    LevelShape(const RowSource& like, LevelSize size) : like_(like), size_(size) {}
    int width() const override { return size_.width; }
    int height() const override { return size_.height; }
    int nchannels() const override { return like_.nchannels(); }
    int alpha_channel() const override { return like_.alpha_channel(); }
    const std::vector<std::string>& channelnames() const override { return like_.channelnames(); }
    const float* row(int, std::vector<float>&) const override {
        throw Error("", "internal error: a level's shape has no rows");
    }

private:
    const RowSource& like_;
    LevelSize size_;
};

// The compressed tiles of the levels after the first, kept until their
// directory is written: in an unnamed file in the output's folder
// (O_TMPFILE: it goes with the process, however it ends), else in memory.
class HeldTiles {
public:
    HeldTiles(const std::string& folder, std::string final_path) : final_(std::move(final_path)) {
        fd_ = ::open(folder.c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0600);
    }
    ~HeldTiles() {
        if (fd_ >= 0)
            ::close(fd_);
    }
    HeldTiles(const HeldTiles&) = delete;
    HeldTiles& operator=(const HeldTiles&) = delete;

    size_t add(std::vector<unsigned char>&& tile) {
        if (fd_ < 0) {
            memory_.push_back(std::move(tile));
            return memory_.size() - 1;
        }
        if (::pwrite(fd_, tile.data(), tile.size(), off_t(end_)) != ssize_t(tile.size()))
            throw Error(final_, std::string("cannot hold the tiles of the smaller levels: ") +
                                    std::strerror(errno ? errno : ENOSPC));
        where_.push_back({end_, tile.size()});
        end_ += tile.size();
        return where_.size() - 1;
    }
    std::vector<unsigned char> take(size_t handle) {
        if (fd_ < 0)
            return std::move(memory_[handle]);
        std::vector<unsigned char> tile(where_[handle].second);
        if (::pread(fd_, tile.data(), tile.size(), off_t(where_[handle].first)) != ssize_t(tile.size()))
            throw Error(final_, std::string("cannot read back a held tile: ") + std::strerror(errno));
        return tile;
    }

private:
    std::string final_;
    int fd_ = -1;
    uint64_t end_ = 0;
    std::vector<std::pair<uint64_t, size_t>> where_;
    std::vector<std::vector<unsigned char>> memory_;
};

}  // namespace

namespace {

// The rows of the levels after the first, gathered into whole tile rows:
// flush(level, tile row, its rows) is called once a tile row is complete.
class TileRowGather {
public:
    TileRowGather(const std::vector<LevelSize>& sizes, int tile_h, const RowSource& shape)
        : sizes_(sizes), tile_h_(tile_h), shape_(shape), pending_(sizes.size()) {}

    int tile_rows(int level, int tr) const {
        return std::min(tile_h_, sizes_[size_t(level)].height - tr * tile_h_);
    }
    template <class Flush>
    void put(const LevelRows& rows, Flush&& flush) {
        const int level = rows.level;
        TEXKIT_CHECK(level >= 1 && size_t(level) < sizes_.size());
        const size_t row_values = size_t(rows.width) * size_t(rows.nchannels);
        for (size_t i = 0; i < rows.ys.size(); ++i) {
            const int y = rows.ys[i], tr = y / tile_h_;
            auto it = pending_[size_t(level)].find(tr);
            if (it == pending_[size_t(level)].end()) {
                TileRow fresh;
                fresh.rows = Image::uninitialized(rows.width, tile_rows(level, tr), rows.nchannels);
                fresh.rows.alpha_channel = shape_.alpha_channel();
                fresh.rows.channelnames = shape_.channelnames();
                it = pending_[size_t(level)].emplace(tr, std::move(fresh)).first;
            }
            TileRow& t = it->second;
            std::copy(rows.rows[i].begin(), rows.rows[i].begin() + ptrdiff_t(row_values),
                      t.rows.row(y - tr * tile_h_));
            if (++t.have == t.rows.height) {
                flush(level, tr, t.rows);
                pending_[size_t(level)].erase(it);
            }
        }
    }

private:
    struct TileRow {
        Image rows;  // the tile row's rows so far
        int have = 0;
    };
    std::vector<LevelSize> sizes_;
    int tile_h_;
    const RowSource& shape_;
    std::vector<std::map<int, TileRow>> pending_;  // level -> tile row being filled
};

bool convert_for(const ColorConfig& config, const TextureWriteOptions& o) {
    return !o.data && !o.colorspace.empty() && !config.is_data(o.colorspace) &&
           o.colorspace != config.linear();
}

// What both cascade writers keep: the levels' shapes, the converter, the
// gathered rows and the held tiles of the smaller levels (tile row ->
// handles, per level).
struct CascadeCommon {
    std::string final_path;
    TextureWriteOptions opts;
    std::vector<LevelSize> sizes;
    std::vector<std::unique_ptr<LevelShape>> shapes;
    BandConverter conv;
    TileRowGather gather;
    HeldTiles held;
    std::vector<std::map<int, std::vector<size_t>>> tiles;

    CascadeCommon(const std::string& path, const std::string& fp, const ColorConfig& config,
                  const TextureWriteOptions& o, const std::vector<LevelSize>& s, const RowSource& shape)
        : final_path(fp), opts(o), sizes(s),
          conv(config, o.colorspace, convert_for(config, o), o.type, false, o.threads),
          gather(s, o.tile_h, shape), held(folder_of(path), fp), tiles(s.size()) {
        for (const LevelSize& size : s)
            shapes.push_back(std::make_unique<LevelShape>(shape, size));
    }
    void hold(int level, int tr, std::vector<std::vector<unsigned char>>&& t) {
        std::vector<size_t>& handles = tiles[size_t(level)][tr];
        for (auto& tile : t)
            handles.push_back(held.add(std::move(tile)));
    }
    std::vector<std::vector<unsigned char>> take(int level, int tr) {
        std::vector<std::vector<unsigned char>> t;
        for (size_t h : tiles[size_t(level)][tr])
            t.push_back(held.take(h));
        return t;
    }
    int tile_row_count(size_t level) const {
        const int nty = (sizes[level].height + opts.tile_h - 1) / opts.tile_h;
        TEXKIT_CHECK_EQ(int(tiles[level].size()), nty);
        return nty;
    }
};

// TIFF: a directory a level, so level 0's directory is written (with the
// late attributes in its tags) before the held tiles follow.
class TiffCascade final : public CascadeWriter {
public:
    TiffCascade(const std::string& path, const std::string& fp, const ColorConfig& config,
                const TextureWriteOptions& o, const std::vector<LevelSize>& sizes,
                const RowSource& shape)
        : c_(path, fp, config, o, sizes, shape), tiff_(path, fp, o.threads) {
        for (size_t k = 0; k < sizes.size(); ++k)
            specs_.push_back(texture_level_spec(*c_.shapes[k], o, "tiff", k == 0));
        tiff_.begin_level(specs_[0]);
    }
    void put_level0(int y0, int y1, const RowSource& src) override {
        tiff_.write_band(y0, y1, c_.conv.band(src, y0, y1));
    }
    void put_rows(const LevelRows& rows) override {
        c_.gather.put(rows, [&](int level, int tr, const Image& band) {
            const int y0 = tr * c_.opts.tile_h;
            const void* px = c_.conv.convert_band(ImageRows(band), 0, band.height);
            c_.hold(level, tr, tiff_.compress_band(specs_[size_t(level)], y0, y0 + band.height, px));
        });
    }
    void close(const ParamValueList& late) override {
        TextureWriteOptions opts = c_.opts;
        for (const auto& p : late)
            opts.attributes.attribute(p.name(), p.type(), p.data());
        tiff_.update_tags(texture_level_spec(*c_.shapes[0], opts, "tiff", true));
        tiff_.end_level();
        const int th = opts.tile_h;
        for (size_t k = 1; k < c_.sizes.size(); ++k) {
            tiff_.begin_level(texture_level_spec(*c_.shapes[k], opts, "tiff", false));
            const int nty = c_.tile_row_count(k);
            for (int tr = 0; tr < nty; ++tr)
                tiff_.write_tiles(tr * th, tr * th + c_.gather.tile_rows(int(k), tr), c_.take(int(k), tr));
            tiff_.end_level();
        }
        tiff_.close();
    }

private:
    CascadeCommon c_;
    TiledTiffWriter tiff_;
    std::vector<ImageSpec> specs_;  // each level's layout (the late attributes come at close)
};

// OpenEXR: one header before every level, so the late attributes are
// written first with stand-in values of the same length (opts' own) and
// patched in place once the file is finished.
class ExrCascade final : public CascadeWriter {
public:
    ExrCascade(const std::string& path, const std::string& fp, const ColorConfig& config,
               const TextureWriteOptions& o, const std::vector<LevelSize>& sizes,
               const RowSource& shape)
        : c_(path, fp, config, o, sizes, shape),
          exr_(ExrChunkWriter::create(path, fp, {texture_level_spec(*c_.shapes[0], o, "openexr", true)},
                                      o.threads)) {
        TEXKIT_CHECK(exr_ != nullptr);
    }
    void put_level0(int y0, int y1, const RowSource& src) override {
        exr_->add_rows(0, 0, y0, y1, static_cast<const float*>(c_.conv.band(src, y0, y1)));
    }
    void put_rows(const LevelRows& rows) override {
        c_.gather.put(rows, [&](int level, int tr, const Image& band) {
            const int y0 = tr * c_.opts.tile_h;
            const float* px = static_cast<const float*>(c_.conv.convert_band(ImageRows(band), 0, band.height));
            c_.hold(level, tr, exr_->compress_tiles(0, level, y0, y0 + band.height, px));
        });
    }
    void close(const ParamValueList& late) override {
        const int th = c_.opts.tile_h;
        for (size_t k = 1; k < c_.sizes.size(); ++k) {
            const int nty = c_.tile_row_count(k);
            for (int tr = 0; tr < nty; ++tr)
                exr_->add_compressed(0, int(k), tr * th, tr * th + c_.gather.tile_rows(int(k), tr),
                                     c_.take(int(k), tr));
        }
        exr_->finish();
        for (const auto& p : late) {
            const std::string now = c_.opts.attributes.get_string(p.name());
            const std::string then = p.get_string();
            if (now == then)
                continue;
            if (now.size() != then.size() || p.type() != TypeDesc::STRING)
                throw Error(c_.final_path, "internal error: late attribute " + p.name() +
                                               " has no stand-in of its length");
            exr_->patch_header(now, then);
        }
    }

private:
    CascadeCommon c_;
    std::unique_ptr<ExrChunkWriter> exr_;
};

}  // namespace

bool CascadeWriter::supports(const TextureWriteOptions& opts, const std::string& final_path,
                             const RowSource& shape) {
    const std::string format = opts.format.empty() ? texture_format_for(final_path) : opts.format;
    if (format == "tiff")
        return !oiio_tiff_forced() && tiled_tiff_supports(texture_level_spec(shape, opts, format, true));
    if (format == "openexr")
        return !is_integer_type(opts.type) &&
               ExrChunkWriter::covers({texture_level_spec(shape, opts, format, true)});
    return false;
}

std::unique_ptr<CascadeWriter> CascadeWriter::create(const std::string& path,
                                                     const std::string& final_path,
                                                     const ColorConfig& config,
                                                     const TextureWriteOptions& opts,
                                                     const std::vector<LevelSize>& sizes,
                                                     const RowSource& shape) {
    TEXKIT_CHECK(supports(opts, final_path, shape));
    const std::string format = opts.format.empty() ? texture_format_for(final_path) : opts.format;
    if (format == "tiff")
        return std::make_unique<TiffCascade>(path, final_path, config, opts, sizes, shape);
    return std::make_unique<ExrCascade>(path, final_path, config, opts, sizes, shape);
}

void write_texture(const std::string& path, const std::string& final_path,
                   const std::vector<const RowSource*>& levels, const ColorConfig& config,
                   const TextureWriteOptions& opts) {
    if (levels.empty())
        throw Error(final_path, "nothing to write");
    TextureWriter w(path, final_path, config, opts);
    for (const RowSource* l : levels)
        w.add_level(*l);
    w.close();
}

void write_flat(const std::string& path, const std::string& final_path, const Image& img,
                const ColorConfig& config, TypeDesc type,
                const std::string& colorspace, bool data,
                const ParamValueList& attributes, int threads) {
    write_flat(path, final_path, ImageRows(img), config, type, colorspace, data, attributes,
               threads);
}

void write_flat(const std::string& path, const std::string& final_path, const RowSource& img,
                const ColorConfig& config, TypeDesc type,
                const std::string& colorspace, bool data,
                const ParamValueList& attributes, int threads) {
    ImageSpec spec = make_spec(img, type);
    // Formats that store unassociated alpha get it directly from us.
    const std::string fmt = format_for_name(final_path);
    const bool unassociated = img.alpha_channel() >= 0 &&
                              (fmt == "png" || fmt == "targa" || fmt == "webp" || fmt == "gif");
    if (unassociated)
        spec.attribute("oiio:UnassociatedAlpha", 1);
    if (!data && !colorspace.empty())
        spec.attribute("oiio:ColorSpace", colorspace);
    for (const auto& p : attributes)
        spec.attribute(p.name(), p.type(), p.data());
    if (fmt == "tiff")
        pack_description(spec, attributes);
    const bool convert = !data && !colorspace.empty() && !config.is_data(colorspace) &&
                         colorspace != config.linear();
    BandConverter conv(config, colorspace, convert, type, unassociated, threads);
    // PNG: texkit's parallel encoder (pngwrite.h), band by band as the rows
    // are converted, every write checked. A 2- or 4-channel image without
    // alpha stays with OpenImageIO, which divides it by its last channel.
    if (fmt == "png" && png_spec_supported(spec) && (spec.nchannels % 2 == 1 || unassociated)) {
        PngWriteOptions po;
        po.threads = threads;
        PngWriter png(path, final_path, spec, po);
        for (int y = 0; y < img.height(); y += png.rows_per_call()) {
            const int y1 = std::min(img.height(), y + png.rows_per_call());
            png.write_rows(y1 - y, conv.band(img, y, y1));
        }
        png.finish();
        return;
    }
    if (fmt == "openexr")
        if (auto exr = ExrChunkWriter::create(path, final_path, {spec}, threads)) {
            write_exr_bands(*exr, 0, 0, img, conv);
            exr->finish();
            return;
        }
    // Radiance HDR: texkit's RGBE writer (hdr.h), OpenImageIO's bytes.
    if (fmt == "hdr" && spec.nchannels == 3 && type == TypeFloat) {
        const float* rgb = static_cast<const float*>(conv.band(img, 0, img.height()));
        write_hdr(path, final_path, img.width(), img.height(), rgb);
        return;
    }
    auto out = create_image_output(final_path, final_path);
    const void* buf = conv.band(img, 0, img.height());
    if (!out->open(path, spec) || !out->write_image(conv.buffer_type(), buf) || !out->close())
        throw Error(final_path, "cannot write: " + first_line(out->geterror()));
    // Some writers (PNG) do not report a failed write, a full disk among
    // them; read the file back whole before it may be committed.
    if (fmt != "tiff" && fmt != "openexr") {
        QuietStderr quiet;
        std::string error;
        auto in = oiio_plugin()->open_input(path, nullptr, error);
        std::vector<unsigned char> back(in ? in->spec().image_bytes() : 0);
        if (!in || !in->read_image(0, 0, 0, in->spec().nchannels, in->spec().format, back.data()))
            throw Error(final_path, "the written file does not read back (disk full?): " +
                                        first_line(in ? in->geterror() : error));
    }
}

void write_data_subimages(const std::string& path, const std::string& final_path,
                          const std::vector<const Image*>& images,
                          const std::vector<ParamValueList>& attributes, TypeDesc type) {
    const std::string fmt = format_for_name(final_path);
    if (images.size() > 1 && fmt != "openexr" && fmt != "tiff")
        throw UsageError(final_path, "a " + (fmt.empty() ? std::string("file of this kind") : fmt + " file") +
                                         " holds one image; write .exr or .tif, or name six files with %");
    const bool tiff = fmt == "tiff";
    std::vector<ImageSpec> specs;
    for (size_t i = 0; i < images.size(); ++i) {
        ImageSpec spec = make_spec(ImageRows(*images[i]), type);
        for (const auto& p : attributes[i])
            spec.attribute(p.name(), p.type(), p.data());
        if (tiff)
            pack_description(spec, attributes[i]);
        specs.push_back(spec);
    }
    if (fmt == "openexr")
        if (auto exr = ExrChunkWriter::create(path, final_path, specs, 0)) {
            for (size_t i = 0; i < images.size(); ++i)
                write_exr_bands(*exr, int(i), 0, images[i]->height, [&](int y0, int) {
                    return images[i]->row(y0);
                });
            exr->finish();
            return;
        }
    auto out = create_image_output(final_path, final_path);
    bool ok = out->open(path, int(specs.size()), specs.data());
    for (size_t i = 0; ok && i < images.size(); ++i) {
        if (i > 0)
            ok = out->open(path, specs[i], ImageOutput::AppendSubimage);
        ok = ok && out->write_image(TypeFloat, images[i]->pixels.data());
    }
    if (!ok || !out->close())
        throw Error(final_path, "cannot write: " + first_line(out->geterror()));
}

}  // namespace texkit
