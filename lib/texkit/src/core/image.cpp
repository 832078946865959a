#include "texkit/core/image.h"

#include "texkit/core/error.h"

#include <algorithm>
#include <limits>
#include <cmath>

namespace texkit {

std::vector<std::string> default_channel_names(int c) {
    switch (c) {
    case 1: return {"Y"};
    case 2: return {"Y", "A"};
    case 3: return {"R", "G", "B"};
    case 4: return {"R", "G", "B", "A"};
    default: break;
    }
    std::vector<std::string> names = {"R", "G", "B", "A"};
    for (int i = 4; i < c; ++i)
        names.push_back(std::to_string(i));
    names.resize(size_t(c));
    return names;
}

void Image::reset(int w, int h, int c) {
    width = w;
    height = h;
    nchannels = c;
    pixels.assign(size_t(w) * size_t(h) * size_t(c), 0.0f);
    channelnames = default_channel_names(c);
    alpha_channel = (c == 2 || c == 4) ? c - 1 : -1;
}

Image Image::uninitialized(int w, int h, int c) {
    Image img;
    img.width = w;
    img.height = h;
    img.nchannels = c;
    img.pixels.resize(size_t(w) * size_t(h) * size_t(c));  // default-init: untouched
    img.channelnames = default_channel_names(c);
    img.alpha_channel = (c == 2 || c == 4) ? c - 1 : -1;
    return img;
}

void Image::copy_layout_from(const Image& other) {
    channelnames = other.channelnames;
    alpha_channel = other.alpha_channel;
    metadata = other.metadata;
}

void premultiply(Image& img) {
    const int a = img.alpha_channel;
    if (a < 0)
        return;
    const int nc = img.nchannels;
    float* p = img.pixels.data();
    for (size_t i = 0, n = img.npixels(); i < n; ++i, p += nc)
        for (int c = 0; c < nc; ++c)
            if (c != a)
                p[c] *= p[a];
}

void unpremultiply(Image& img) {
    const int a = img.alpha_channel;
    if (a < 0)
        return;
    const int nc = img.nchannels;
    float* p = img.pixels.data();
    for (size_t i = 0, n = img.npixels(); i < n; ++i, p += nc)
        if (p[a] != 0.0f)
            for (int c = 0; c < nc; ++c)
                if (c != a)
                    p[c] /= p[a];
}

NonFinite find_nonfinite(const Image& img) {
    NonFinite r;
    const float* p = img.pixels.data();
    const size_t n = img.nvalues();
    for (size_t i = 0; i < n; ++i) {
        if (!std::isfinite(p[i])) {
            if (r.count == 0) {
                size_t pix = i / size_t(img.nchannels);
                r.c = int(i % size_t(img.nchannels));
                r.x = int(pix % size_t(img.width));
                r.y = int(pix / size_t(img.width));
            }
            ++r.count;
        }
    }
    return r;
}

FixNan parse_fixnan(const std::string& word) { return parse_word(kFixNanWords, word, "--fixnan"); }

const char* to_string(FixNan f) { return word_of(kFixNanWords, f); }

size_t fix_nonfinite(Image& img, FixNan how) {
    if (how == FixNan::None)
        return 0;
    const Image src = img;  // neighbours are read from the unrepaired image
    size_t fixed = 0;
    const int nc = img.nchannels;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x)
            for (int c = 0; c < nc; ++c) {
                float& v = img.at(x, y)[c];
                if (std::isfinite(v))
                    continue;
                ++fixed;
                if (how == FixNan::Black) {
                    v = 0.0f;
                    continue;
                }
                double sum = 0.0;
                int n = 0;
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        int xx = x + dx, yy = y + dy;
                        if (xx < 0 || yy < 0 || xx >= img.width || yy >= img.height)
                            continue;
                        float u = src.at(xx, yy)[c];
                        if (std::isfinite(u)) {
                            sum += u;
                            ++n;
                        }
                    }
                v = n ? float(sum / n) : 0.0f;
            }
    return fixed;
}

bool any_negative(const Image& img) {
    return std::any_of(img.pixels.begin(), img.pixels.end(), [](float v) { return v < 0.0f; });
}

size_t clamp_at_zero(Image& img) {
    size_t n = 0;
    for (float& v : img.pixels)
        if (v < 0.0f)
            v = 0.0f, ++n;
    return n;
}

ChannelRange channel_range(const Image& img) {
    const int nc = img.nchannels;
    ChannelRange r;
    r.lo.assign(size_t(nc), std::numeric_limits<float>::infinity());
    r.hi.assign(size_t(nc), -std::numeric_limits<float>::infinity());
    const float* p = img.pixels.data();
    for (size_t i = 0, n = img.npixels(); i < n; ++i, p += nc)
        for (int c = 0; c < nc; ++c) {
            r.lo[size_t(c)] = std::min(r.lo[size_t(c)], p[c]);  // (NaN compares false: skipped)
            r.hi[size_t(c)] = std::max(r.hi[size_t(c)], p[c]);
        }
    return r;
}

size_t clamp_to_range(float* values, size_t count, int nchannels, const ChannelRange& range) {
    if (range.empty() || nchannels <= 0)
        return 0;
    size_t n = 0;
    for (size_t i = 0; i < count; ++i) {
        const size_t c = i % size_t(nchannels);
        float& v = values[i];
        if (v < range.lo[c])
            v = range.lo[c], ++n;
        else if (v > range.hi[c])
            v = range.hi[c], ++n;
    }
    return n;
}

size_t clamp_to_range(Image& img, const ChannelRange& range) {
    return clamp_to_range(img.pixels.data(), img.pixels.size(), img.nchannels, range);
}

}  // namespace texkit
