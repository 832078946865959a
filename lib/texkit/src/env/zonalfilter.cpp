// The adaptive quadrature of a zonal lobe over the sphere's cells
// (prefilter.h).
#include "texkit/env/prefilter.h"

#include "texkit/core/error.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace texkit {

namespace {

constexpr int kMaxChannels = 16;
// Cells the horizon crosses are split until they are this small (radians).
constexpr double kHorizonRadius = 0.1;

struct Cell {
    int level, row, col;
};

}  // namespace

// The cells chosen for a tile: their directions, solid angles and values.
struct ZonalFilter::Chosen {
    std::vector<double> x, y, z, solid_angle;
    std::vector<float> value;  // nchannels each
    void clear() {
        x.clear(), y.clear(), z.clear(), solid_angle.clear(), value.clear();
    }
};

ZonalFilter::ZonalFilter(const SphereCells& cells, ZonalLobe lobe, double roughness, double tolerance)
    : cells_(cells), lobe_(lobe) {
    if (cells.nchannels() > kMaxChannels)
        throw Error("", "an environment of more than " + std::to_string(kMaxChannels) + " channels");
    if (!(tolerance > 0 && tolerance < 1))
        throw Error("", "a zonal filter's tolerance is between 0 and 1");
    const double alpha = roughness * roughness;
    alpha2_ = alpha * alpha;
    // The lobe's angular width in l: GGX's in h is about alpha, and l turns
    // twice as far; the cosine's is a radian.
    const double width = lobe == ZonalLobe::Ggx ? std::max(2 * alpha, 1e-6) : 1.0;
    for (int l = 0; l < cells.levels(); ++l) {
        std::vector<RowLimits> rows;
        for (double radius : cells.level(l).radius) {
            RowLimits r;
            r.far = std::min(M_PI, radius * (1 + 1 / tolerance));  // whole when radius <= tolerance (theta - radius)
            r.far_cos = std::cos(r.far), r.far_sin = std::sin(r.far);
            r.radius = radius, r.radius_cos = std::cos(radius), r.radius_sin = std::sin(radius);
            r.small = radius <= tolerance * width;
            r.horizon = radius > kHorizonRadius;
            rows.push_back(r);
        }
        limits_.push_back(std::move(rows));
    }
}

// The cells for every direction within `spread` radians of centre: each
// is whole for the nearest of them, so at least as fine as each one's own.
void ZonalFilter::choose(const Imath::V3d& centre, double spread, Chosen& chosen) const {
    const int nc = cells_.nchannels(), top = cells_.levels() - 1;
    const double cs = std::cos(spread), ss = std::sin(spread);
    thread_local std::vector<Cell> stack;  // (empty between calls; its buffer kept)
    const SphereCells::Level& coarsest = cells_.level(top);
    for (int j = coarsest.rows - 1; j >= 0; --j)
        for (int i = coarsest.cols - 1; i >= 0; --i)
            stack.push_back({top, j, i});
    while (!stack.empty()) {
        const Cell cell = stack.back();
        stack.pop_back();
        const SphereCells::Level& level = cells_.level(cell.level);
        const RowLimits& lim = limits_[size_t(cell.level)][size_t(cell.row)];
        const Imath::V3d d = level.direction(cell.row, cell.col);
        const double c = centre.dot(d);
        // The cell's reach, seen from the farthest direction of the tile.
        const bool wide = lim.far + spread >= M_PI;
        const bool whole = lim.small || (!wide && c <= lim.far_cos * cs - lim.far_sin * ss);
        const bool reach_past_half = lim.radius + spread >= M_PI / 2;
        const double reach_sin = reach_past_half ? 1.0 : lim.radius_sin * cs + lim.radius_cos * ss;
        const bool across = lim.horizon && std::abs(c) < reach_sin;
        if (cell.level > 0 && (!whole || across)) {
            for (int dj = 1; dj >= 0; --dj)
                for (int di = 1; di >= 0; --di)
                    stack.push_back({cell.level - 1, 2 * cell.row + dj, 2 * cell.col + di});
            continue;
        }
        if (c < -reach_sin)
            continue;  // below every direction's horizon
        // The kernel is taken at the cell's radiance centroid.
        const Imath::V3d k =
            level.centroid.empty()
                ? d
                : Imath::V3d(level.centroid[3 * (size_t(cell.row) * size_t(level.cols) + size_t(cell.col))],
                             level.centroid[3 * (size_t(cell.row) * size_t(level.cols) + size_t(cell.col)) + 1],
                             level.centroid[3 * (size_t(cell.row) * size_t(level.cols) + size_t(cell.col)) + 2]);
        chosen.x.push_back(k.x), chosen.y.push_back(k.y), chosen.z.push_back(k.z);
        chosen.solid_angle.push_back(level.solid_angle[size_t(cell.row)]);
        const float* v = level.at(cell.row, cell.col, nc);
        chosen.value.insert(chosen.value.end(), v, v + nc);
    }
}

namespace {

// sum L K dw / sum K dw over the chosen cells for direction r, nc channels
// (NC > 0: known when compiled, so the sums stay in registers).
template <int NC, class Kernel>
void zonal_sum(const Imath::V3d& r, const double* x, const double* y, const double* z, const double* omega,
               const float* values, size_t cells, int nc, const Kernel& kernel, float* out) {
    const int n = NC > 0 ? NC : nc;
    double sum[NC > 0 ? NC : kMaxChannels] = {}, total = 0;
    for (size_t k = 0; k < cells; ++k) {
        const double c = r.x * x[k] + r.y * y[k] + r.z * z[k];
        if (c <= 0)
            continue;
        const double w = kernel(c) * omega[k];
        const float* v = values + k * size_t(n);
        for (int ch = 0; ch < n; ++ch)
            sum[ch] += w * v[ch];
        total += w;
    }
    for (int ch = 0; ch < n; ++ch)
        out[ch] = total > 0 ? float(sum[ch] / total) : 0.0f;
}

template <class Kernel>
void zonal_sum_any(const Imath::V3d& r, const double* x, const double* y, const double* z, const double* omega,
                   const float* values, size_t cells, int nc, const Kernel& kernel, float* out) {
    if (nc == 3)
        zonal_sum<3>(r, x, y, z, omega, values, cells, nc, kernel, out);
    else if (nc == 4)
        zonal_sum<4>(r, x, y, z, omega, values, cells, nc, kernel, out);
    else if (nc == 1)
        zonal_sum<1>(r, x, y, z, omega, values, cells, nc, kernel, out);
    else
        zonal_sum<0>(r, x, y, z, omega, values, cells, nc, kernel, out);
}

}  // namespace

void ZonalFilter::values(const Imath::V3d* dirs, int n, float* out) const {
    const int nc = cells_.nchannels();
    Imath::V3d centre(0, 0, 0);
    for (int i = 0; i < n; ++i)
        centre += dirs[i].normalized();
    centre = centre.length() > 0 ? centre.normalized() : dirs[0].normalized();
    double spread = 0;
    for (int i = 0; i < n; ++i)
        spread = std::max(spread, std::acos(std::clamp(centre.dot(dirs[i].normalized()), -1.0, 1.0)));
    thread_local Chosen chosen;  // (its buffers kept from tile to tile)
    chosen.clear();
    choose(centre, spread, chosen);
    const double a2 = alpha2_;
    // D(h) (n.l) with n = v = r: (n.h)^2 = (1 + r.l) / 2; D's 1/pi cancels.
    const auto ggx = [a2](double c) {
        const double d = (1 + c) / 2 * (a2 - 1) + 1;
        return a2 / (d * d) * c;
    };
    const auto lambert = [](double c) { return c; };
    for (int i = 0; i < n; ++i) {
        const Imath::V3d r = dirs[i].normalized();
        float* o = out + size_t(i) * size_t(nc);
        if (lobe_ == ZonalLobe::Ggx)
            zonal_sum_any(r, chosen.x.data(), chosen.y.data(), chosen.z.data(), chosen.solid_angle.data(),
                          chosen.value.data(), chosen.x.size(), nc, ggx, o);
        else
            zonal_sum_any(r, chosen.x.data(), chosen.y.data(), chosen.z.data(), chosen.solid_angle.data(),
                          chosen.value.data(), chosen.x.size(), nc, lambert, o);
    }
}

}  // namespace texkit
