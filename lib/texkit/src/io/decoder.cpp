// A SourceCodes stream (imageio.h): a thread decodes its bands a few ahead
// of the consumer (next_band()), through libspng for a PNG it reads as
// OpenImageIO would, else through the file's codec.
#include "decoder.h"

#include "quietstderr.h"

#include "texkit/core/error.h"

#include <new>

namespace texkit {

using imageio::fill_info;
using imageio::open_input;
using imageio::OpenedInput;
using imageio::QuietStderr;

namespace {

// libspng's rows for a PNG whose pixels it gives as OpenImageIO would
// (pngread.h): not interlaced (that one is decoded whole), same layout.
std::unique_ptr<PngRowReader> png_rows_for(const std::string& path, const OpenedInput& r) {
    if (std::string(r.in->format_name()) != "png")
        return nullptr;
    std::unique_ptr<PngRowReader> png = PngRowReader::open(path);
    const ImageSpec& spec = r.spec;
    if (png->header().interlaced || png->width() != spec.width || png->height() != spec.height ||
        png->nchannels() != spec.nchannels || png->type() != spec.format || spec.x != 0 || spec.y != 0)
        return nullptr;
    return png;
}

}  // namespace

std::unique_ptr<SourceCodes> SourceCodes::stream(const std::string& path, const ColorConfig& config,
                                                 const ReadOptions& opts, SourceInfo* info,
                                                 int band_rows) {
    std::unique_ptr<SourceCodes> src;
    auto st = std::make_unique<Impl::Stream>();
    {
        QuietStderr quiet;
        OpenedInput r = open_input(path, config, opts);
        src = Impl::from_input(r, config, band_rows);
        if (!src)
            return nullptr;
        fill_info(r, info);
        r.in->seek_subimage(opts.subimage, 0);
        st->png = png_rows_for(path, r);
        st->in = std::move(r.in);
    }
    st->path = path;
    Impl* self = src->impl_.get();
    self->stream_ = std::move(st);
    self->stream_->thread = std::thread([self] { self->decode_ahead(); });
    return src;
}

void SourceCodes::Impl::decode_ahead() {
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

bool SourceCodes::Impl::next_band(int& y0, int& y1) {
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

void SourceCodes::Impl::release_band(int y0) {
    std::vector<unsigned char>().swap(bands_[size_t(y0 / band_rows_)]);
}

SourceCodes::Impl::~Impl() {
    if (!stream_ || !stream_->thread.joinable())
        return;
    {
        std::lock_guard<std::mutex> lock(stream_->mutex);
        stream_->stop = true;
        stream_->changed.notify_all();
    }
    stream_->thread.join();
}

}  // namespace texkit
