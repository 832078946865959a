#include "texkit/imaging/filter.h"
#include "texkit/core/parallel.h"

#include "texkit/core/error.h"


#include <algorithm>
#include <cmath>

namespace texkit {

namespace {

constexpr double kPi = 3.14159265358979323846;

double sinc(double x) {
    if (std::abs(x) < 1e-8)
        return 1.0;
    return std::sin(kPi * x) / (kPi * x);
}

// Mitchell-Netravali cubic with parameters B, C.
double bc_cubic(double x, double B, double C) {
    x = std::abs(x);
    if (x < 1)
        return ((12 - 9 * B - 6 * C) * x * x * x + (-18 + 12 * B + 6 * C) * x * x +
                (6 - 2 * B)) / 6.0;
    if (x < 2)
        return ((-B - 6 * C) * x * x * x + (6 * B + 30 * C) * x * x +
                (-12 * B - 48 * C) * x + (8 * B + 24 * C)) / 6.0;
    return 0.0;
}

// Zeroth-order modified Bessel function of the first kind (series).
double bessel_i0(double x) {
    double sum = 1.0, term = 1.0, q = x * x / 4.0;
    for (int k = 1; k < 50; ++k) {
        term *= q / (double(k) * double(k));
        sum += term;
        if (term < sum * 1e-16)
            break;
    }
    return sum;
}

}  // namespace

bool has_negative_lobes(FilterKind f) {
    return f != FilterKind::Box && f != FilterKind::Triangle && f != FilterKind::Gaussian;
}

FilterKind parse_filter(std::string_view word) { return parse_word(kFilterWords, word, "filter"); }

const char* to_string(FilterKind f) { return word_of(kFilterWords, f); }

const char* filter_words() {
    static const std::string words = word_list(kFilterWords);
    return words.c_str();
}

float filter_radius(FilterKind f) {
    switch (f) {
    case FilterKind::Box: return 0.5f;
    case FilterKind::Triangle: return 1.0f;
    case FilterKind::Gaussian: return 1.5f;
    case FilterKind::Mitchell: return 2.0f;
    case FilterKind::CatmullRom: return 2.0f;
    case FilterKind::Lanczos3: return 3.0f;
    case FilterKind::Kaiser: return 3.0f;
    }
    return 1.0f;
}

float filter_eval(FilterKind f, float xf) {
    const double x = xf;
    const double ax = std::abs(x);
    if (ax > filter_radius(f))
        return 0.0f;
    switch (f) {
    case FilterKind::Box: return 1.0f;
    case FilterKind::Triangle: return float(1.0 - ax);
    case FilterKind::Gaussian: {
        const double sigma = 0.5;
        return float(std::exp(-x * x / (2 * sigma * sigma)));
    }
    case FilterKind::Mitchell: return float(bc_cubic(x, 1.0 / 3.0, 1.0 / 3.0));
    case FilterKind::CatmullRom: return float(bc_cubic(x, 0.0, 0.5));
    case FilterKind::Lanczos3: return float(sinc(x) * sinc(x / 3.0));
    case FilterKind::Kaiser: {
        const double alpha = 4.0, r = 3.0;
        double t = x / r;
        double w = bessel_i0(alpha * std::sqrt(std::max(0.0, 1.0 - t * t))) /
                   bessel_i0(alpha);
        return float(sinc(x) * w);
    }
    }
    return 0.0f;
}

AxisWeights axis_weights(FilterKind f, int n_in, int n_out, Wrap wrap) {
    return axis_weights(f, n_in, n_out, [wrap, n_in](int k) { return wrap_index(wrap, k, n_in); });
}

AxisWeights axis_weights(FilterKind f, int n_in, int n_out, const std::function<int(int)>& index_of) {
    AxisWeights aw;
    aw.box_halving = f == FilterKind::Box && n_in == 2 * n_out;
    aw.offset.reserve(size_t(n_out) + 1);
    aw.offset.push_back(0);
    const double ratio = double(n_in) / double(n_out);
    const double scale = std::max(1.0, ratio);  // kernel stretch when minifying
    const double radius = filter_radius(f) * scale;
    std::vector<std::pair<int, double>> taps;
    for (int i = 0; i < n_out; ++i) {
        const double c = (i + 0.5) * ratio - 0.5;
        int lo = int(std::floor(c - radius));
        int hi = int(std::ceil(c + radius));
        taps.clear();
        double total = 0.0;
        for (int k = lo; k <= hi; ++k) {
            double w;
            if (f == FilterKind::Box) {
                // Exact overlap of texel [k-0.5, k+0.5] with [c-radius, c+radius].
                double a = std::max(double(k) - 0.5, c - radius);
                double b = std::min(double(k) + 0.5, c + radius);
                w = std::max(0.0, b - a);
            } else {
                w = filter_eval(f, float((double(k) - c) / scale));
            }
            if (w == 0.0)
                continue;
            total += w;
            int idx = index_of(k);
            if (idx < 0)
                continue;  // black: weight counts, value is 0
            // Merge repeated indices (clamp, mirror, small periodic images).
            auto it = std::find_if(taps.begin(), taps.end(),
                                   [idx](const auto& p) { return p.first == idx; });
            if (it != taps.end())
                it->second += w;
            else
                taps.emplace_back(idx, w);
        }
        if (total == 0.0)
            total = 1.0;
        std::sort(taps.begin(), taps.end());
        for (const auto& t : taps) {
            aw.index.push_back(t.first);
            aw.weight.push_back(float(t.second / total));
        }
        aw.offset.push_back(int(aw.index.size()));
    }
    return aw;
}

void filter_row(const AxisWeights& wx, const AxisWeights& wy, int y, int in_width, int nc,
                const std::function<const float*(int)>& row, float* dst, std::vector<float>& tmp) {
    const int w = int(wx.offset.size()) - 1;
    if (wx.box_halving && wy.box_halving) {
        // maketx's halve_scanline of each row, then the mean of the two.
        const float* a = row(2 * y);
        const float* b = row(2 * y + 1);
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < nc; ++c) {
                const size_t i = size_t(2 * x) * nc + c, j = i + size_t(nc);
                dst[size_t(x) * nc + c] = 0.5f * (0.5f * (a[i] + a[j]) + 0.5f * (b[i] + b[j]));
            }
        return;
    }
    const size_t in_row = size_t(in_width) * nc;
    tmp.assign(in_row, 0.0f);
    for (int k = wy.offset[y]; k < wy.offset[y + 1]; ++k) {
        const float wgt = wy.weight[k];
        const float* s = row(wy.index[k]);
        for (size_t i = 0; i < in_row; ++i)
            tmp[i] += wgt * s[i];
    }
    for (int x = 0; x < w; ++x) {
        float* d = dst + size_t(x) * nc;
        for (int c = 0; c < nc; ++c)
            d[c] = 0.0f;
        for (int k = wx.offset[x]; k < wx.offset[x + 1]; ++k) {
            const float wgt = wx.weight[k];
            const float* s = tmp.data() + size_t(wx.index[k]) * nc;
            for (int c = 0; c < nc; ++c)
                d[c] += wgt * s[c];
        }
    }
}

Image resample(const Image& img, int w, int h, FilterKind f, WrapModes wrap,
               int threads) {
    Image out = resample(ImageRows(img), w, h, f, wrap, threads);
    out.metadata = img.metadata;
    return out;
}

Image resample(const RowSource& src, int w, int h, FilterKind f, WrapModes wrap,
               int threads) {
    if (w <= 0 || h <= 0)
        throw Error("", "resample to an empty size");
    return resample(src, axis_weights(f, src.width(), w, wrap.s), axis_weights(f, src.height(), h, wrap.t),
                    threads);
}

Image resample(const RowSource& src, const AxisWeights& wx, const AxisWeights& wy, int threads) {
    const int w = int(wx.offset.size()) - 1, h = int(wy.offset.size()) - 1;
    const int nc = src.nchannels();
    Image out = Image::uninitialized(w, h, nc);  // every value is written below
    out.channelnames = src.channelnames();
    out.alpha_channel = src.alpha_channel();
    // Vertical pass into a per-task row buffer, then the horizontal pass: no
    // full-size temporary, and each output row depends only on its own taps,
    // summed in a fixed order, so the thread count cannot change a bit.
    auto rows = [&](int64_t y0, int64_t y1) {
        std::vector<float> tmp, scratch[2];
        int turn = 0;  // two rows in flight: a box halving reads two at once
        const auto row = [&](int i) { return src.row(i, scratch[turn++ & 1]); };
        for (int64_t y = y0; y < y1; ++y)
            filter_row(wx, wy, int(y), src.width(), nc, row, out.row(int(y)), tmp);
    };
    if (!src.frees_rows()) {
        texkit::parallel_for_chunked(0, h, 0, rows, parallel_options(threads));
        return out;
    }
    // A source that frees rows is read in bands, top to bottom, telling it
    // after each band which rows no later output row needs.
    std::vector<int> need(size_t(h) + 1, src.height());  // min input row of rows >= y
    for (int y = h - 1; y >= 0; --y) {
        need[size_t(y)] = need[size_t(y) + 1];
        for (int k = wy.offset[y]; k < wy.offset[y + 1]; ++k)
            need[size_t(y)] = std::min(need[size_t(y)], wy.index[k]);
    }
    const int band = 64;
    for (int y0 = 0; y0 < h; y0 += band) {
        const int y1 = std::min(h, y0 + band);
        texkit::parallel_for_chunked(y0, y1, 0, rows, parallel_options(threads));
        src.done_before(need[size_t(y1)], RowSource::kFilter);
    }
    return out;
}

}  // namespace texkit
