// Polygons into triangles (obj.h's triangulate_polygon): ear clipping in the
// plane of the polygon's Newell normal, each ear tested against the reflex
// corners near it only (a grid); what is left of a degenerate polygon as a
// fan (issue 12: tinyobjloader's ear clipping is quadratic).
#include "texkit/scene/obj.h"

#include <algorithm>
#include <cmath>

namespace texkit {

namespace {

// The polygon in the plane of its Newell normal's largest axis.
std::vector<std::pair<double, double>> project(const std::vector<Imath::V3d>& p) {
    Imath::V3d n(0, 0, 0);
    for (size_t i = 0; i < p.size(); ++i) {
        const Imath::V3d& a = p[i];
        const Imath::V3d& b = p[(i + 1) % p.size()];
        n += Imath::V3d((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
    }
    const int axis = std::abs(n.x) >= std::abs(n.y) && std::abs(n.x) >= std::abs(n.z) ? 0
                     : std::abs(n.y) >= std::abs(n.z)                                 ? 1
                                                                                      : 2;
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const double flip = n[axis] < 0 ? -1 : 1;  // counter-clockwise in (u, v)
    std::vector<std::pair<double, double>> out;
    out.reserve(p.size());
    for (const Imath::V3d& x : p)
        out.emplace_back(x[u], flip * x[v]);
    return out;
}

double cross(const std::pair<double, double>& a, const std::pair<double, double>& b,
             const std::pair<double, double>& c) {
    return (b.first - a.first) * (c.second - a.second) - (b.second - a.second) * (c.first - a.first);
}

bool inside(const std::pair<double, double>& a, const std::pair<double, double>& b,
            const std::pair<double, double>& c, const std::pair<double, double>& x) {
    return cross(a, b, x) >= 0 && cross(b, c, x) >= 0 && cross(c, a, x) >= 0;
}

// The reflex corners of a polygon in a grid of about one cell per corner,
// so that an ear is tested only against those near it.
class ReflexGrid {
public:
    using Point = std::pair<double, double>;
    ReflexGrid(const std::vector<Point>& pt, const std::vector<uint32_t>& reflexes) {
        x0_ = y0_ = HUGE_VAL;
        double x1 = -HUGE_VAL, y1 = -HUGE_VAL;
        for (const Point& p : pt) {
            x0_ = std::min(x0_, p.first), y0_ = std::min(y0_, p.second);
            x1 = std::max(x1, p.first), y1 = std::max(y1, p.second);
        }
        side_ = std::max<int>(1, int(std::sqrt(double(reflexes.size()))));
        sx_ = x1 > x0_ ? side_ / (x1 - x0_) : 0;
        sy_ = y1 > y0_ ? side_ / (y1 - y0_) : 0;
        cells_.resize(size_t(side_) * size_t(side_));
        for (uint32_t r : reflexes)
            cells_[size_t(cy(pt[r].second)) * size_t(side_) + size_t(cx(pt[r].first))].push_back(r);
    }
    // Calls f(r) for the reflex corners in the box of a, b, c (and near it);
    // stops when f returns false.
    template <class F>
    bool each_near(const Point& a, const Point& b, const Point& c, F&& f) const {
        const int i0 = cx(std::min({a.first, b.first, c.first})), i1 = cx(std::max({a.first, b.first, c.first}));
        const int j0 = cy(std::min({a.second, b.second, c.second})), j1 = cy(std::max({a.second, b.second, c.second}));
        for (int j = j0; j <= j1; ++j)
            for (int i = i0; i <= i1; ++i)
                for (uint32_t r : cells_[size_t(j) * size_t(side_) + size_t(i)])
                    if (!f(r))
                        return false;
        return true;
    }

private:
    // The cell of coordinate v; NaN (a projection that overflowed: 1e308 and
    // -1e308 on one face) and values past the grid go to its edge cells,
    // before any conversion to int (which would be undefined).
    int cell(double v, double v0, double s) const {
        const double c = (v - v0) * s;
        if (!(c > 0))
            return 0;
        return c < double(side_ - 1) ? int(c) : side_ - 1;
    }
    int cx(double x) const { return cell(x, x0_, sx_); }
    int cy(double y) const { return cell(y, y0_, sy_); }
    double x0_, y0_, sx_, sy_;
    int side_;
    std::vector<std::vector<uint32_t>> cells_;
};

}  // namespace

// Ear clipping on a ring: only reflex corners can lie inside an ear, so an
// ear is tested against them alone, and only those of the grid cells under
// it; a convex polygon costs O(n log n) at most. When no ear is left (a self-crossing or
// degenerate polygon) the rest is a fan.
std::vector<std::array<uint32_t, 3>> triangulate_polygon(const std::vector<Imath::V3d>& points) {
    const uint32_t n = uint32_t(points.size());
    std::vector<std::array<uint32_t, 3>> out;
    if (n < 3)
        return out;
    out.reserve(n - 2);
    const auto pt = project(points);
    std::vector<uint32_t> prev(n), next(n);
    for (uint32_t i = 0; i < n; ++i) {
        prev[i] = (i + n - 1) % n;
        next[i] = (i + 1) % n;
    }
    std::vector<char> reflex(n), removed(n, 0);
    std::vector<uint32_t> reflexes;
    auto classify = [&](uint32_t i) { reflex[i] = cross(pt[prev[i]], pt[i], pt[next[i]]) <= 0; };
    for (uint32_t i = 0; i < n; ++i) {
        classify(i);
        if (reflex[i])
            reflexes.push_back(i);
    }
    const ReflexGrid grid(pt, reflexes);
    auto is_ear = [&](uint32_t i) {
        if (reflex[i])
            return false;
        const uint32_t a = prev[i], c = next[i];
        return grid.each_near(pt[a], pt[i], pt[c], [&](uint32_t r) {
            return removed[r] || !reflex[r] || r == a || r == c || !inside(pt[a], pt[i], pt[c], pt[r]);
        });
    };
    uint32_t left = n, i = 0, misses = 0;
    while (left > 3 && misses < left) {
        if (!is_ear(i)) {
            i = next[i];
            ++misses;
            continue;
        }
        const uint32_t a = prev[i], c = next[i];
        out.push_back({a, i, c});
        removed[i] = 1;
        next[a] = c;
        prev[c] = a;
        --left;
        classify(a);
        classify(c);
        // On past the next corner: ears around the ring in rounds, each
        // round halving it, stay as local (and their grid boxes small) as
        // the polygon allows; going back to a would make a fan of c, whose
        // triangles grow to the whole polygon.
        i = next[c];
        misses = 0;
    }
    for (uint32_t k = next[i]; left >= 3 && next[k] != i; k = next[k], --left)
        out.push_back({i, k, next[k]});
    return out;
}

}  // namespace texkit
