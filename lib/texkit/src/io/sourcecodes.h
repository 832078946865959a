// Private to sourcecodes.cpp and decoder.cpp: what a SourceCodes
// (imageio.h) holds, its codes in bands of band_rows_ rows, the tables that
// make them linear, and a stream's decoding thread (decoder.h).
#pragma once

#include "openinput.h"

#include "texkit/io/imageio.h"
#include "texkit/io/provenance.h"

#include <algorithm>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace texkit {

struct SourceCodes::Impl {
    int width_ = 0, height_ = 0, nchannels_ = 0, alpha_ = -1;
    std::vector<std::string> names_;
    TypeDesc type_;
    std::string colorspace_;   // "" for data
    bool unassociated_ = false;
    static constexpr int kBandRows = 256;
    int band_rows_ = kBandRows;
    mutable std::vector<std::vector<unsigned char>> bands_;  // band_rows_ rows each
    std::vector<std::string> band_hashes_;
    struct Stream;  // decoder.h
    std::unique_ptr<Stream> stream_;
    std::vector<std::vector<float>> tables_;  // per channel: code -> linear
    bool frees_ = false;
    mutable std::mutex mutex_;
    mutable int done_[2] = {0, 0};

    Impl();
    ~Impl();  // stops a stream's thread (decoder.cpp)
    size_t row_bytes() const { return size_t(width_) * nchannels_ * type_.size(); }
    const unsigned char* row_codes(int y) const;
    static std::unique_ptr<SourceCodes> from_input(const imageio::OpenedInput& r,
                                                   const ColorConfig& config, int band_rows);
    void decode_band(ImageInput& in, const std::string& path, size_t b);
    template <class Read>
    void decode_band(size_t b, Read&& read);
    void decode_ahead();  // the stream's thread (decoder.cpp)

    // SourceCodes' own calls (imageio.h says what they do).
    bool next_band(int& y0, int& y1);
    void release_band(int y0);
    const float* row(int y, std::vector<float>& scratch) const;
    bool codes(int y0, int y1, TypeDesc t, const std::string& cs, bool unassociated,
               void* dst) const;
    void done_before(int y, Consumer who) const;
    std::string hash() const;
    Image to_image(int threads) const;
};

// Decodes band b with read(y0, y1, dst) and hashes it for the provenance.
template <class Read>
void SourceCodes::Impl::decode_band(size_t b, Read&& read) {
    const int y0 = int(b) * band_rows_, y1 = std::min(height_, y0 + band_rows_);
    std::vector<unsigned char> band(row_bytes() * size_t(y1 - y0));
    read(y0, y1, band.data());
    band_hashes_[b] = hash_bytes(band.data(), band.size(), "");
    bands_[b].swap(band);
}

}  // namespace texkit
