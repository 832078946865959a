// Ear clipping (obj.h's triangulate_polygon) on one face of N corners, for
// the default of --limit face-vertices (issue 21): a convex ring, a star
// (every other corner reflex) and a comb (long thin teeth). Prints the
// median wall time of ROUNDS runs of each.
//   texkit_bench_earclip [N [ROUNDS]]
#include "texkit/scene/obj.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace {

std::vector<Imath::V3d> ring(uint32_t n) {
    std::vector<Imath::V3d> p;
    for (uint32_t k = 0; k < n; ++k)
        p.emplace_back(std::cos(2 * M_PI * k / n), std::sin(2 * M_PI * k / n), 0);
    return p;
}

std::vector<Imath::V3d> star(uint32_t n) {
    std::vector<Imath::V3d> p;
    for (uint32_t k = 0; k < n; ++k) {
        const double r = k % 2 ? 0.5 : 1.0;
        p.emplace_back(r * std::cos(2 * M_PI * k / n), r * std::sin(2 * M_PI * k / n), 0);
    }
    return p;
}

std::vector<Imath::V3d> comb(uint32_t n) {
    const uint32_t teeth = std::max<uint32_t>(1, (n - 2) / 4);
    std::vector<Imath::V3d> p = {{0, -1, 0}, {2.0 * teeth, -1, 0}};
    for (int k = int(teeth) - 1; k >= 0; --k) {
        p.emplace_back(2 * k + 2, 3, 0);
        p.emplace_back(2 * k + 1, 3, 0);
        p.emplace_back(2 * k + 1, 0, 0);
        p.emplace_back(2 * k, 0, 0);
    }
    return p;
}

double median_seconds(const std::vector<Imath::V3d>& p, int rounds) {
    std::vector<double> t;
    for (int r = 0; r < rounds; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        const auto tris = texkit::triangulate_polygon(p);
        t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        if (tris.size() != p.size() - 2)
            std::fprintf(stderr, "%zu triangles of %zu corners\n", tris.size(), p.size());
    }
    std::sort(t.begin(), t.end());
    return t[t.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
    const uint32_t n = argc > 1 ? uint32_t(std::strtoul(argv[1], nullptr, 10)) : 100000;
    const int rounds = argc > 2 ? std::atoi(argv[2]) : 3;
    std::printf("%u corners, median of %d: ring %.3f s, star %.3f s, comb %.3f s\n", n, rounds,
                median_seconds(ring(n), rounds), median_seconds(star(n), rounds), median_seconds(comb(n), rounds));
    return 0;
}
