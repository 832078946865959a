// A read-only source of image rows: linear, premultiplied float, memory order.
//
// The filters and writers read their input through this interface so that a
// level need not exist as a float image: an 8- or 16-bit source can stay in
// its own codes (a quarter or half of the memory) and be converted a row at
// a time (imageio.h, SourceCodes), and rows can be computed on demand
// (bump.h, NormalRows).
#pragma once

#include "texkit/core/image.h"

#include "texkit/core/spec.h"

#include <vector>

namespace texkit {

class RowSource {
public:
    virtual ~RowSource() = default;
    virtual int width() const = 0;
    virtual int height() const = 0;
    virtual int nchannels() const = 0;
    virtual int alpha_channel() const = 0;
    virtual const std::vector<std::string>& channelnames() const = 0;
    // Row y as width() * nchannels() floats. The pointer stays valid until
    // the next call with the same scratch; scratch may be used or not.
    // Thread-safe for distinct scratch buffers.
    virtual const float* row(int y, std::vector<float>& scratch) const = 0;
    // Consumers that read rows top to bottom may say which rows they will not
    // read again (rows < y), so that a source can free them. A source that
    // frees rows (SourceCodes::free_rows_when_done()) frees a row once both
    // the writer and the filter are past it.
    enum Consumer { kWriter = 0, kFilter = 1 };
    virtual void done_before(int /*y*/, Consumer /*who*/) const {}
    // Rows [y0, y1) are about to be asked for from several threads at once:
    // a source that makes rows on the pool itself (EnvironmentRows) makes
    // them now, on the caller's thread, since a pool task must not wait on
    // the pool.
    virtual void prepare(int /*y0*/, int /*y1*/) const {}
    virtual bool frees_rows() const { return false; }
    // The whole image as one block of floats, when it is one (else null).
    virtual const float* contiguous() const { return nullptr; }
    // Optional fast path for writers: rows [y0, y1) as integer codes of type
    // t in colour space cs ("" for data), with associated alpha unless
    // unassociated. Returns false when this source cannot give them exactly.
    virtual bool codes(int /*y0*/, int /*y1*/, TypeDesc /*t*/, const std::string& /*cs*/,
                       bool /*unassociated*/, void* /*dst*/) const {
        return false;
    }
};

// An Image seen as rows (no copy).
class ImageRows final : public RowSource {
public:
    explicit ImageRows(const Image& img) : img_(img) {}
    int width() const override { return img_.width; }
    int height() const override { return img_.height; }
    int nchannels() const override { return img_.nchannels; }
    int alpha_channel() const override { return img_.alpha_channel; }
    const std::vector<std::string>& channelnames() const override { return img_.channelnames; }
    const float* row(int y, std::vector<float>&) const override { return img_.row(y); }
    const float* contiguous() const override { return img_.pixels.data(); }

private:
    const Image& img_;
};

// Rows [y0, y0 + height) of another source (a cube face of an N x 6N
// strip): rows, preparation and release passed on, shifted.
class RowsWindow final : public RowSource {
public:
    RowsWindow(const RowSource& src, int y0, int height) : src_(src), y0_(y0), height_(height) {}
    int width() const override { return src_.width(); }
    int height() const override { return height_; }
    int nchannels() const override { return src_.nchannels(); }
    int alpha_channel() const override { return src_.alpha_channel(); }
    const std::vector<std::string>& channelnames() const override { return src_.channelnames(); }
    const float* row(int y, std::vector<float>& scratch) const override { return src_.row(y0_ + y, scratch); }
    void prepare(int y0, int y1) const override { src_.prepare(y0_ + y0, y0_ + y1); }
    void done_before(int y, Consumer who) const override { src_.done_before(y0_ + y, who); }

private:
    const RowSource& src_;
    int y0_, height_;
};

}  // namespace texkit
