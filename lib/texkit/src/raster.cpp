#include "texkit/raster.h"

namespace texkit {

TriangleSetup setup_triangle(const ScreenVertex& p0, const ScreenVertex& p1,
                             const ScreenVertex& p2, int width, int height) {
    TriangleSetup t;
    t.v = {p0, p1, p2};
    // Twice the signed area; l_k is the area of the sub-triangle opposite
    // vertex k over the whole.
    const double area = (p1.x - p0.x) * (p2.y - p0.y) - (p2.x - p0.x) * (p1.y - p0.y);
    if (!(area != 0) || !std::isfinite(area))
        return t;
    for (int k = 0; k < 3; ++k) {
        const ScreenVertex& q = t.v[size_t((k + 1) % 3)];
        const ScreenVertex& r = t.v[size_t((k + 2) % 3)];
        // l_k(x, y) = ((r.x - q.x)(y - q.y) - (x - q.x)(r.y - q.y)) ... as a
        // plane through q and r, 1 at vertex k.
        const double a = (q.y - r.y) / area, b = (r.x - q.x) / area;
        t.a[size_t(k)] = a;
        t.b[size_t(k)] = b;
        t.c[size_t(k)] = -(a * q.x + b * q.y);
    }
    // Pixel bounds: centres inside the vertices' box.
    const double minx = std::min({p0.x, p1.x, p2.x}), maxx = std::max({p0.x, p1.x, p2.x});
    const double miny = std::min({p0.y, p1.y, p2.y}), maxy = std::max({p0.y, p1.y, p2.y});
    // (Clamped as doubles first: guard-band coordinates may be huge.)
    auto clamp = [](double v, int hi) { return int(std::clamp(v, -1.0, double(hi))); };
    t.x0 = std::max(0, clamp(std::floor(minx - 0.5), width));
    t.y0 = std::max(0, clamp(std::floor(miny - 0.5), height));
    t.x1 = std::min(width - 1, clamp(std::ceil(maxx - 0.5), width));
    t.y1 = std::min(height - 1, clamp(std::ceil(maxy - 0.5), height));
    t.empty = t.x0 > t.x1 || t.y0 > t.y1;
    return t;
}

}  // namespace texkit
