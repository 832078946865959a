// SourceCodes (imageio.h): an 8- or 16-bit scanline image kept in its own
// codes, made linear row by row through code -> linear tables; read whole
// here, or as a stream (decoder.cpp).
#include "sourcecodes.h"

#include "decoder.h"
#include "quietstderr.h"

#include "texkit/core/error.h"
#include "texkit/core/parallel.h"
#include "texkit/core/strutil.h"

#include <cstdint>
#include <cstring>

namespace texkit {

using imageio::fill_info;
using imageio::open_input;
using imageio::OpenedInput;
using imageio::QuietStderr;

SourceCodes::SourceCodes(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

SourceCodes::~SourceCodes() = default;

SourceCodes::Impl::Impl() = default;

int SourceCodes::width() const { return impl_->width_; }
int SourceCodes::height() const { return impl_->height_; }
int SourceCodes::nchannels() const { return impl_->nchannels_; }
int SourceCodes::alpha_channel() const { return impl_->alpha_; }
const std::vector<std::string>& SourceCodes::channelnames() const { return impl_->names_; }
bool SourceCodes::frees_rows() const { return impl_->frees_; }
void SourceCodes::free_rows_when_done() { impl_->frees_ = true; }

bool SourceCodes::next_band(int& y0, int& y1) { return impl_->next_band(y0, y1); }
void SourceCodes::release_band(int y0) { impl_->release_band(y0); }

const float* SourceCodes::row(int y, std::vector<float>& scratch) const {
    return impl_->row(y, scratch);
}

bool SourceCodes::codes(int y0, int y1, TypeDesc t, const std::string& cs, bool unassociated,
                        void* dst) const {
    return impl_->codes(y0, y1, t, cs, unassociated, dst);
}

void SourceCodes::done_before(int y, Consumer who) const { impl_->done_before(y, who); }
std::string SourceCodes::hash() const { return impl_->hash(); }
Image SourceCodes::to_image(int threads) const { return impl_->to_image(threads); }

// What read() and stream() share: the layout and the code -> linear tables.
std::unique_ptr<SourceCodes> SourceCodes::Impl::from_input(const OpenedInput& r,
                                                          const ColorConfig& config, int band_rows) {
    const ImageSpec& spec = r.spec;
    const int a = spec.alpha_channel;
    if (!is_integer_type(spec.format) || spec.tile_width != 0 ||
        !(r.unassociated || a < 0 || !r.convert))
        return nullptr;
    std::unique_ptr<SourceCodes> made(new SourceCodes(std::make_unique<Impl>()));
    Impl* src = made->impl_.get();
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
    return made;
}

// Band b through OpenImageIO.
void SourceCodes::Impl::decode_band(ImageInput& in, const std::string& path, size_t b) {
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
    std::unique_ptr<SourceCodes> src = Impl::from_input(r, config, Impl::kBandRows);
    if (!src)
        return nullptr;
    // In bands of scanlines: a whole-image read makes some readers (PNG)
    // hold a second copy of the image; and bands can be freed one by one.
    for (size_t b = 0; b < src->impl_->bands_.size(); ++b)
        src->impl_->decode_band(*r.in, path, b);
    fill_info(r, info);
    return src;
}

const unsigned char* SourceCodes::Impl::row_codes(int y) const {
    const auto& band = bands_[size_t(y / band_rows_)];
    if (band.empty())
        throw Error("", "internal error: row " + std::to_string(y) + " read after it was freed");
    return band.data() + row_bytes() * size_t(y % band_rows_);
}

void SourceCodes::Impl::done_before(int y, Consumer who) const {
    if (!frees_)
        return;
    std::lock_guard<std::mutex> lock(mutex_);
    done_[who] = std::max(done_[who], y);
    const int safe = std::min(done_[0], done_[1]);
    for (int b = 0; (b + 1) * band_rows_ <= safe && size_t(b) < bands_.size(); ++b)
        std::vector<unsigned char>().swap(bands_[size_t(b)]);
}

namespace {

// A row of codes through each channel's table, colour times alpha when the
// codes are unassociated (alpha < 0: none); NC is the channel count, or 0
// for any count.
template <int NC, typename Code>
void codes_to_linear(const Code* in, float* out, int width, int nc_any, const std::vector<float>* tables,
                     int alpha) {
    const int nc = NC ? NC : nc_any;
    const float* t[4] = {};
    if (NC)
        for (int c = 0; c < NC; ++c)
            t[c] = tables[c].data();
    for (int x = 0; x < width; ++x, in += nc, out += nc) {
        for (int c = 0; c < nc; ++c)
            out[c] = NC ? t[c][in[c]] : tables[c][in[c]];
        if (alpha >= 0)
            for (int c = 0; c < nc; ++c)
                if (c != alpha)
                    out[c] *= out[alpha];
    }
}

template <typename Code>
void codes_to_linear(const Code* in, float* out, int width, int nc, const std::vector<float>* tables, int alpha) {
    switch (nc) {
    case 1: return codes_to_linear<1>(in, out, width, nc, tables, alpha);
    case 2: return codes_to_linear<2>(in, out, width, nc, tables, alpha);
    case 3: return codes_to_linear<3>(in, out, width, nc, tables, alpha);
    case 4: return codes_to_linear<4>(in, out, width, nc, tables, alpha);
    default: return codes_to_linear<0>(in, out, width, nc, tables, alpha);
    }
}

}  // namespace

const float* SourceCodes::Impl::row(int y, std::vector<float>& scratch) const {
    scratch.resize(size_t(width_) * nchannels_);
    const int alpha = unassociated_ ? alpha_ : -1;
    if (type_ == TypeDesc::UINT16)
        codes_to_linear(reinterpret_cast<const uint16_t*>(row_codes(y)), scratch.data(), width_, nchannels_,
                        tables_.data(), alpha);
    else
        codes_to_linear(row_codes(y), scratch.data(), width_, nchannels_, tables_.data(), alpha);
    return scratch.data();
}

bool SourceCodes::Impl::codes(int y0, int y1, TypeDesc t, const std::string& cs,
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

std::string SourceCodes::Impl::hash() const {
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

Image SourceCodes::Impl::to_image(int threads) const {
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

}  // namespace texkit
