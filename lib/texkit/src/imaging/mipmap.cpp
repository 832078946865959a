#include "texkit/imaging/mipmap.h"

#include "texkit/core/error.h"

#include <cmath>
#include <sstream>

namespace texkit {

MipSource parse_mipsource(std::string_view word) {
    return parse_word(kMipSourceWords, word, "--mip-source");
}

const char* to_string(MipSource m) { return word_of(kMipSourceWords, m); }

WrapModes filter_wrap(WrapModes w) {
    auto f = [](Wrap m) { return m == Wrap::Black ? Wrap::Clamp : m; };
    return {f(w.s), f(w.t)};
}

std::vector<LevelSize> level_sizes(int width, int height) {
    std::vector<LevelSize> sizes;
    if (width <= 0 || height <= 0)
        return sizes;
    int w = width, h = height;
    sizes.push_back({w, h});
    while (w > 1 || h > 1) {
        w = std::max(1, w / 2);
        h = std::max(1, h / 2);
        sizes.push_back({w, h});
    }
    return sizes;
}

std::string MipOptions::to_string() const {
    std::ostringstream s;
    s << "filter=" << texkit::to_string(filter) << " source=" << texkit::to_string(source)
      << " wrap=" << texkit::to_string(wrap) << " normalmap=" << (normal_map ? 1 : 0);
    return s.str();
}

bool MipOptions::operator==(const MipOptions& o) const {
    return filter == o.filter && source == o.source && wrap == o.wrap &&
           normal_map == o.normal_map;
}

void renormalize_encoded_normals(Image& img) {
    if (img.nchannels < 3)
        throw Error("", "a normal map needs three channels, this image has " +
                            std::to_string(img.nchannels));
    const int nc = img.nchannels;
    float* p = img.pixels.data();
    for (size_t i = 0, n = img.npixels(); i < n; ++i, p += nc) {
        double x = 2.0 * p[0] - 1.0, y = 2.0 * p[1] - 1.0, z = 2.0 * p[2] - 1.0;
        double len = std::sqrt(x * x + y * y + z * z);
        if (len > 1e-12) {
            x /= len;
            y /= len;
            z /= len;
        } else {
            x = 0.0;
            y = 0.0;
            z = 1.0;
        }
        p[0] = float(0.5 * x + 0.5);
        p[1] = float(0.5 * y + 0.5);
        p[2] = float(0.5 * z + 0.5);
    }
}

std::vector<Image> build_levels(const RowSource& level0, const MipOptions& opts,
                                const std::function<void(int, int)>& progress) {
    const auto sizes = level_sizes(level0.width(), level0.height());
    if (sizes.empty())
        throw Error("", "cannot build a pyramid of an empty image");
    const int n = int(sizes.size());
    std::vector<Image> levels;
    levels.reserve(sizes.size());  // no reallocation: ImageRows below keep references
    if (progress)
        progress(1, n);
    for (int k = 1; k < n; ++k) {
        Image next;
        if (opts.source == MipSource::Previous && k > 1)
            next = resample(ImageRows(levels[size_t(k) - 2]), sizes[k].width, sizes[k].height,
                            opts.filter, filter_wrap(opts.wrap), opts.threads);
        else
            next = resample(level0, sizes[k].width, sizes[k].height, opts.filter,
                            filter_wrap(opts.wrap), opts.threads);
        // Encoded normals filter as vectors: the encoding is affine and the
        // weights sum to one, so filtering the codes filters the vectors;
        // only the renormalisation has to decode.
        if (opts.normal_map)
            renormalize_encoded_normals(next);
        else if (opts.nonnegative && has_negative_lobes(opts.filter))
            clamp_at_zero(next);
        levels.push_back(std::move(next));
        if (progress)
            progress(k + 1, n);
    }
    return levels;
}

Pyramid build_pyramid(Image level0, const MipOptions& opts,
                      const std::function<void(int, int)>& progress) {
    if (opts.normal_map)
        renormalize_encoded_normals(level0);
    std::vector<Image> rest = build_levels(ImageRows(level0), opts, progress);
    Pyramid levels;
    levels.reserve(rest.size() + 1);
    levels.push_back(std::move(level0));
    for (auto& l : rest)
        levels.push_back(std::move(l));
    return levels;
}

}  // namespace texkit
