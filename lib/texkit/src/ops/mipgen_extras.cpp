// What maketx and nvtt users reach for besides the pyramid (issue 25):
// maketx's detections, alpha that keeps its coverage (nvtt's, after
// Castano 2010), and levels the artist made (maketx's --mipimage).
#include "mipgen_extras.h"

#include "mipgen_kind.h"

#include "texkit/core/error.h"
#include "texkit/core/hash.h"

#include <Imath/half.h>

#include <algorithm>
#include <cmath>

namespace texkit::mipgen_detail {

bool reads_whole_source(const MipgenOptions& o) {
    return o.constant_color_detect || o.monochrome_detect || o.opaque_detect || o.alpha_coverage >= 0 ||
           !o.mipimages.empty();
}

namespace {

bool constant(const Image& img) {
    const size_t nc = size_t(img.nchannels);
    const float* first = img.pixels.data();
    for (size_t i = nc; i < img.pixels.size(); i += nc)
        if (!std::equal(first, first + nc, img.pixels.data() + i))
            return false;
    return true;
}

// R = G = B at every texel (premultiplied: the same as unassociated where
// alpha is not 0, and 0 = 0 = 0 where it is).
bool monochrome(const Image& img) {
    if (img.nchannels < 3 || (img.nchannels > 3 && img.alpha_channel != 3) || img.nchannels > 4)
        return false;
    const size_t nc = size_t(img.nchannels);
    for (size_t i = 0; i < img.pixels.size(); i += nc)
        if (img.pixels[i] != img.pixels[i + 1] || img.pixels[i] != img.pixels[i + 2])
            return false;
    return true;
}

bool opaque(const Image& img) {
    if (img.alpha_channel < 0)
        return false;
    const size_t nc = size_t(img.nchannels);
    for (size_t i = size_t(img.alpha_channel); i < img.pixels.size(); i += nc)
        if (img.pixels[i] != 1.0f)
            return false;
    return true;
}

// img with only the channels keep, in order, named names.
Image channels_of(const Image& img, const std::vector<int>& keep, const std::vector<std::string>& names,
                  int alpha) {
    Image out = Image::uninitialized(img.width, img.height, int(keep.size()));
    out.channelnames = names;
    out.alpha_channel = alpha;
    out.metadata = img.metadata;
    const size_t nc = size_t(img.nchannels), nk = keep.size();
    for (size_t p = 0; p < size_t(img.width) * size_t(img.height); ++p)
        for (size_t c = 0; c < nk; ++c)
            out.pixels[p * nk + c] = img.pixels[p * nc + size_t(keep[c])];
    return out;
}

}  // namespace

std::vector<std::string> apply_detections(const MipgenOptions& o, MipgenSource& src, const Log& log) {
    std::vector<std::string> found;
    Image& img = src.img;
    if (img.pixels.empty())
        return found;  // level 0 in its codes: no detection was asked (reads_whole_source)
    const int nc_before = img.nchannels;
    if (o.opaque_detect && opaque(img)) {
        std::vector<int> keep;
        std::vector<std::string> names;
        for (int c = 0; c < img.nchannels; ++c)
            if (c != img.alpha_channel)
                keep.push_back(c), names.push_back(img.channelnames[size_t(c)]);
        img = channels_of(img, keep, names, -1);
        log.info(o.input + ": opaque (alpha 1 everywhere): alpha dropped");
        found.push_back("opaque");
    }
    if (o.monochrome_detect && monochrome(img)) {
        const bool alpha = img.nchannels == 4;
        img = alpha ? channels_of(img, {0, 3}, {"Y", "A"}, 1) : channels_of(img, {0}, {"Y"}, -1);
        log.info(o.input + ": monochrome (R = G = B everywhere): one channel" + (alpha ? " and alpha" : ""));
        found.push_back("monochrome");
    }
    if (o.constant_color_detect && constant(img)) {
        // maketx's: the tile's size, or the image's where it is smaller.
        const int w = std::min(img.width, o.tile_w), h = std::min(img.height, o.tile_h);
        Image small = Image::uninitialized(w, h, img.nchannels);
        small.channelnames = img.channelnames;
        small.alpha_channel = img.alpha_channel;
        small.metadata = img.metadata;
        const std::vector<float> texel(img.pixels.begin(), img.pixels.begin() + img.nchannels);
        for (size_t p = 0; p < size_t(w) * size_t(h); ++p)
            std::copy(texel.begin(), texel.end(), small.pixels.begin() + std::ptrdiff_t(p * texel.size()));
        log.info(o.input + ": one colour everywhere: a " + std::to_string(w) + "x" + std::to_string(h) +
                 " texture of it");
        img = std::move(small);
        found.push_back("constant");
    }
    if (found.empty())
        return found;
    if (img.nchannels != nc_before) {
        src.info.nchannels = img.nchannels;
        if (!src.clamp.empty())
            src.clamp = zero_and_up(img.nchannels);
    }
    src.info.width = img.width, src.info.height = img.height;
    return found;
}

double alpha_coverage(const Image& img, float cutoff) {
    if (img.alpha_channel < 0 || img.pixels.empty())
        return 0.0;
    const size_t nc = size_t(img.nchannels);
    size_t above = 0;
    for (size_t i = size_t(img.alpha_channel); i < img.pixels.size(); i += nc)
        above += img.pixels[i] > cutoff;
    return double(above) / double(img.pixels.size() / nc);
}

namespace {

// An alpha as the file will hold it: an 8- or 16-bit code, a half.
float stored(float v, TypeDesc type) {
    switch (type.basetype) {
    case TypeDesc::UINT8: return std::floor(v * 255.0f + 0.5f) / 255.0f;
    case TypeDesc::UINT16: return std::floor(v * 65535.0f + 0.5f) / 65535.0f;
    case TypeDesc::HALF: return float(half(v));
    default: return v;
    }
}

// How many texels pass the cut-off, as stored, with alpha scaled by s
// (alphas sorted greatest first: those that pass come first).
size_t passing(const std::vector<float>& alphas, double s, float cutoff, TypeDesc type) {
    return size_t(std::partition_point(alphas.begin(), alphas.end(),
                                       [&](float a) { return stored(std::min(1.0f, float(double(a) * s)), type) > cutoff; }) -
                  alphas.begin());
}

// The least scale with at least m texels passing (m >= 1, m at most the
// texels that can pass), by bisection between 0 and hi.
double least_scale(const std::vector<float>& alphas, size_t m, float cutoff, TypeDesc type, double hi) {
    double lo = 0.0;
    for (int i = 0; i < 64; ++i) {
        const double mid = 0.5 * (lo + hi);
        (passing(alphas, mid, cutoff, type) >= m ? hi : lo) = mid;
    }
    return hi;
}

// The scale that lets n texels pass (or the nearer count a tie allows):
// midway through the scales that give that count.
double coverage_scale(const std::vector<float>& alphas, size_t n, size_t can_pass, float cutoff, TypeDesc type) {
    const double all = 4.0 / double(alphas[can_pass - 1]);  // every alpha > 0 at 1, past any cut-off
    if (n == 0)
        return std::min(1.0, 0.999 * least_scale(alphas, 1, cutoff, type, all));
    double from = least_scale(alphas, n, cutoff, type, all);
    const size_t over = passing(alphas, from, cutoff, type);
    if (over > n) {  // a tie across n: all of it passes or none
        const size_t under = passing(alphas, from * (1 - 1e-9), cutoff, type);
        if (over - n >= n - under) {
            if (under == 0)
                return 0.999 * from;
            n = under;
            from = least_scale(alphas, n, cutoff, type, all);
        } else {
            n = over;
        }
    }
    const double to = n < can_pass ? least_scale(alphas, n + 1, cutoff, type, all) : std::max(1.0, 2.0 * from);
    return 0.5 * (from + to);
}

}  // namespace

// The scale is chosen where the count that passes, as the file stores
// alpha, is level 0's share of the level, so that no rounding moves a
// texel across (coverage_scale).
void scale_alpha_to_coverage(Image& img, double coverage, float cutoff, TypeDesc type) {
    const int a = img.alpha_channel;
    if (a < 0 || cutoff <= 0.0f || cutoff >= 1.0f)
        return;
    const size_t nc = size_t(img.nchannels), count = img.pixels.size() / nc;
    std::vector<float> alphas(count);
    for (size_t p = 0; p < count; ++p)
        alphas[p] = img.pixels[p * nc + size_t(a)];
    std::sort(alphas.begin(), alphas.end(), std::greater<float>());
    const auto positive = std::find_if(alphas.begin(), alphas.end(), [](float x) { return !(x > 0.0f); });
    const size_t can_pass = size_t(positive - alphas.begin());
    if (can_pass == 0)
        return;
    const size_t n = std::min(size_t(std::llround(coverage * double(count))), can_pass);
    const double s = coverage_scale(alphas, n, can_pass, cutoff, type);
    for (size_t p = 0; p < count; ++p) {
        float* t = img.pixels.data() + p * nc;
        const float before = t[a], after = std::min(1.0f, float(double(before) * s));
        // Premultiplied colour follows its alpha, so the colour itself stays.
        const float k = before > 0.0f ? after / before : 0.0f;
        for (size_t c = 0; c < nc; ++c)
            t[c] = int(c) == a ? after : t[c] * k;
    }
}

std::vector<Image> read_mipimages(const MipgenOptions& o, const ColorConfig& config, bool data) {
    std::vector<Image> levels;
    for (const std::string& f : o.mipimages)
        levels.push_back(RunInput(f, read_options(o, data)).image(config));
    return levels;
}

const Image& mipimage_level(const MipgenOptions& o, const std::vector<Image>& mipimages, size_t k, LevelSize size,
                            const RowSource& level0) {
    const std::string& path = o.mipimages[k - 1];
    const Image& img = mipimages[k - 1];
    if (img.width != size.width || img.height != size.height)
        throw Error(path, "is " + std::to_string(img.width) + "x" + std::to_string(img.height) + ", but level " +
                              std::to_string(k) + " of " + o.input + " is " + std::to_string(size.width) + "x" +
                              std::to_string(size.height) + ": the " + std::to_string(k) +
                              (k == 1 ? "st" : k == 2 ? "nd" : k == 3 ? "rd" : "th") +
                              " --mipimage is that level, and must be its size");
    if (img.nchannels != level0.nchannels())
        throw Error(path, "has " + std::to_string(img.nchannels) + " channel(s), " + o.input + " " +
                              std::to_string(level0.nchannels()) + ": a --mipimage has its texture's channels");
    return img;
}

std::string with_mipimages_hash(const std::vector<Image>& mipimages, const std::string& source_hash) {
    if (mipimages.empty())
        return source_hash;
    std::string parts = source_hash;
    for (const Image& img : mipimages)
        parts += ";" + hash_pixels(img);
    return hash_string(parts);
}

}  // namespace texkit::mipgen_detail
