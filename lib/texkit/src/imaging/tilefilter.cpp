// resample_across_tiles (filter.h): a UDIM tile filtered with its
// neighbours' texels beyond its edges.
#include "texkit/imaging/filter.h"

#include "texkit/core/parallel.h"

#include <algorithm>
#include <cmath>

namespace texkit {

namespace {

// How far beyond an edge the taps of n_in -> n_out reach, in input texels.
int reach(FilterKind f, int n_in, int n_out) {
    const double scale = std::max(1.0, double(n_in) / double(n_out));
    return int(std::ceil(filter_radius(f) * scale)) + 1;
}

// One axis's taps, their indices into the padded tile (pad texels each
// side): a texel beyond an edge with a neighbour there is the neighbour's
// (padded), one beyond an edge without is the tile's own wrapped.
AxisWeights padded_weights(FilterKind f, int n_in, int n_out, Wrap wrap, int pad, bool before, bool after) {
    return axis_weights(f, n_in, n_out, [=](int k) {
        if ((k < 0 && before) || (k >= n_in && after))
            return k + pad;
        const int i = wrap_index(wrap, k, n_in);
        return i < 0 ? -1 : i + pad;
    });
}

// The tile with pad texels of its surroundings each side. A texel in a
// tile that exists is that tile's; one in a missing tile is found by the
// tile's wrap modes (black: 0), an axis at a time. Only the parts the
// weights read matter.
Image padded_tile(const TileAt& tile, int pad, WrapModes wrap, int threads) {
    const RowSource& self = *tile(0, 0);
    const int n = self.width(), m = self.height(), nc = self.nchannels();
    Image out = Image::uninitialized(n + 2 * pad, m + 2 * pad, nc);
    out.channelnames = self.channelnames();
    out.alpha_channel = self.alpha_channel();
    texkit::parallel_for_chunked(
        0, out.height, 0,
        [&](int64_t y0, int64_t y1) {
            std::vector<float> scratch, own;
            for (int64_t Y = y0; Y < y1; ++Y) {
                const int y = int(Y) - pad, dy = floor_div(y, m);
                const int yi = wrap_index(wrap.t, y, m);
                const float* own_row = yi < 0 ? nullptr : self.row(yi, own);  // a missing tile's texels
                float* dst = out.row(int(Y));
                for (int X = 0; X < out.width;) {
                    const int x = X - pad, dx = floor_div(x, n);
                    // A run of texels from one tile: to its right edge or the row's end.
                    const int run = std::min(out.width - X, (dx + 1) * n - x);
                    if (const RowSource* t = tile(dx, dy)) {
                        const float* s = t->row(y - dy * m, scratch) + size_t(x - dx * n) * nc;
                        std::copy(s, s + size_t(run) * nc, dst + size_t(X) * nc);
                    } else {
                        // A missing tile: one axis wrapped at a time, so that a
                        // corner past the set's edge continues the neighbour
                        // above or below (wrapped across), then the one beside,
                        // then the tile's own texels.
                        const RowSource* across = dy != 0 ? tile(0, dy) : nullptr;
                        const RowSource* beside = !across && dx != 0 && yi >= 0 ? tile(dx, 0) : nullptr;
                        const float* from = across ? across->row(y - dy * m, scratch)
                                            : beside ? beside->row(yi, scratch)
                                                     : own_row;
                        for (int i = 0; i < run; ++i) {
                            float* d = dst + size_t(X + i) * nc;
                            const int xi = beside ? x + i - dx * n : wrap_index(wrap.s, x + i, n);
                            if (xi < 0 || !from)
                                std::fill(d, d + nc, 0.0f);
                            else
                                std::copy(from + size_t(xi) * nc, from + size_t(xi + 1) * nc, d);
                        }
                    }
                    X += run;
                }
            }
        },
        parallel_options(threads));
    return out;
}

}  // namespace

Image resample_across_tiles(const TileAt& tile, int w, int h, FilterKind f, WrapModes wrap, int threads) {
    const RowSource& self = *tile(0, 0);
    const bool left = tile(-1, 0), right = tile(1, 0), up = tile(0, -1), down = tile(0, 1);
    // A box halving reads no texel beyond the edges; nor does a tile alone.
    const bool halving = f == FilterKind::Box && self.width() == 2 * w && self.height() == 2 * h;
    if (halving || !(left || right || up || down))
        return resample(self, w, h, f, wrap, threads);
    const int pad = std::max(reach(f, self.width(), w), reach(f, self.height(), h));
    const Image padded = padded_tile(tile, pad, wrap, threads);
    const AxisWeights wx = padded_weights(f, self.width(), w, wrap.s, pad, left, right);
    const AxisWeights wy = padded_weights(f, self.height(), h, wrap.t, pad, up, down);
    return resample(ImageRows(padded), wx, wy, threads);
}

}  // namespace texkit
