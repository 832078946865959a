// The environment as a pyramid of lat-long cells, and its spherical
// harmonics (prefilter.h).
#include "texkit/env/prefilter.h"

#include "texkit/core/error.h"
#include "texkit/core/parallel.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace texkit {

namespace {

constexpr double kPi = 3.14159265358979323846;

// A_l of the clamped cosine's zonal harmonics, over pi (prefilter.h).
constexpr double kBandScale[9] = {1, 2.0 / 3, 2.0 / 3, 2.0 / 3, 0.25, 0.25, 0.25, 0.25, 0.25};

Imath::V3d unit(double lat, double lon) {
    return {std::sin(lon) * std::cos(lat), std::sin(lat), std::cos(lon) * std::cos(lat)};
}

// A level's geometry: rows x 2 rows cells from latitude +pi/2 down and
// longitude -pi eastward.
SphereCells::Level cell_geometry(int rows) {
    SphereCells::Level l;
    l.rows = rows, l.cols = 2 * rows;
    const double d = kPi / rows;  // a cell's height and width, in radians of latitude and longitude
    for (int j = 0; j < rows; ++j) {
        const double top = kPi / 2 - j * d, bottom = top - d, lat = top - d / 2;
        l.sin_lat.push_back(std::sin(lat));
        l.cos_lat.push_back(std::cos(lat));
        l.solid_angle.push_back(d * (std::sin(top) - std::sin(bottom)));
        const Imath::V3d c = unit(lat, 0);
        double cos_far = 1;
        for (double corner : {top, bottom})
            cos_far = std::min(cos_far, c.dot(unit(corner, d / 2)));
        l.radius.push_back(std::acos(std::clamp(cos_far, -1.0, 1.0)));
    }
    for (int i = 0; i < l.cols; ++i) {
        const double lon = -kPi + (i + 0.5) * d;
        l.sin_lon.push_back(std::sin(lon));
        l.cos_lon.push_back(std::cos(lon));
    }
    return l;
}

// A cell's radiance centroid: level 0's is its centre.
Imath::V3d centroid_of(const SphereCells::Level& l, int row, int col) {
    if (l.centroid.empty())
        return l.direction(row, col);
    const float* c = &l.centroid[3 * (size_t(row) * size_t(l.cols) + size_t(col))];
    return {c[0], c[1], c[2]};
}

// A coarser level's values: each cell the solid-angle mean of its four,
// and their centroids' mean weighted by radiance and solid angle (the
// cell's centre when it is black).
void average_children(const SphereCells::Level& fine, SphereCells::Level& coarse, int nc) {
    coarse.value.assign(size_t(coarse.rows) * size_t(coarse.cols) * size_t(nc), 0.0f);
    coarse.centroid.assign(size_t(coarse.rows) * size_t(coarse.cols) * 3, 0.0f);
    for (int j = 0; j < coarse.rows; ++j)
        for (int i = 0; i < coarse.cols; ++i) {
            const size_t at = size_t(j) * size_t(coarse.cols) + size_t(i);
            double omega = 0;
            Imath::V3d centre(0, 0, 0);
            for (int fj = 2 * j; fj < 2 * j + 2; ++fj)
                for (int fi = 2 * i; fi < 2 * i + 2; ++fi) {
                    const double w = fine.solid_angle[size_t(fj)];
                    const float* v = fine.at(fj, fi, nc);
                    double radiance = 0;
                    for (int c = 0; c < nc; ++c) {
                        coarse.value[at * size_t(nc) + size_t(c)] += float(w * v[c]);
                        radiance += std::max(0.0f, v[c]);
                    }
                    centre += centroid_of(fine, fj, fi) * (w * radiance);
                    omega += w;
                }
            for (int c = 0; c < nc; ++c)
                coarse.value[at * size_t(nc) + size_t(c)] = float(coarse.value[at * size_t(nc) + size_t(c)] / omega);
            if (centre.length() == 0)
                centre = coarse.direction(j, i);
            centre.normalize();
            coarse.centroid[3 * at] = float(centre.x);
            coarse.centroid[3 * at + 1] = float(centre.y);
            coarse.centroid[3 * at + 2] = float(centre.z);
        }
}

}  // namespace

SphereCells::SphereCells(const EnvironmentMap& env, int rows, int threads) : nchannels_(env.nchannels()) {
    if (rows < 4 || rows > 4096 || (rows & (rows - 1)) != 0)
        throw Error("", "sphere cells need a power of two of rows from 4 to 4096");
    Level l0 = cell_geometry(rows);
    l0.value.resize(size_t(l0.rows) * size_t(l0.cols) * size_t(nchannels_));
    const double lod = env.lod_for(kPi / rows);  // each cell filtered over its size
    texkit::parallel_for(
        0, l0.rows,
        [&](int64_t j) {
            for (int i = 0; i < l0.cols; ++i)
                env.lookup_lod(l0.direction(int(j), i), lod,
                               &l0.value[(size_t(j) * size_t(l0.cols) + size_t(i)) * size_t(nchannels_)]);
        },
        parallel_options(threads));
    levels_.push_back(std::move(l0));
    for (int r = rows / 2; r >= 4; r /= 2) {
        Level coarse = cell_geometry(r);
        average_children(levels_.back(), coarse, nchannels_);
        levels_.push_back(std::move(coarse));
    }
}

int sphere_cell_rows(const EnvironmentMap& env, int at_most) {
    int rows = 4;
    while (rows < at_most && kPi / rows > env.texel_angle())
        rows *= 2;
    return rows;
}

std::array<double, 9> sh9_basis(const Imath::V3d& d) {
    const double x = d.x, y = d.y, z = d.z;
    return {0.282095,     0.488603 * y,     0.488603 * z,
            0.488603 * x, 1.092548 * x * y, 1.092548 * y * z,
            0.315392 * (3 * z * z - 1), 1.092548 * x * z, 0.546274 * (x * x - y * y)};
}

SphericalHarmonics9 project_sh9(const SphereCells& cells) {
    int l = 0;
    while (l + 1 < cells.levels() && cells.level(l).rows > 256)
        ++l;
    const SphereCells::Level& level = cells.level(l);
    const int nc = cells.nchannels();
    SphericalHarmonics9 sh;
    sh.nchannels = nc;
    sh.coefficients.assign(9 * size_t(nc), 0.0);
    // Each cell's value times the basis integrated over the cell: the
    // midpoint rule is exact in longitude for these low frequencies, and
    // each row is split into kBands bands of latitude for the rest.
    constexpr int kBands = 8;
    const double d = kPi / level.rows;
    for (int j = 0; j < level.rows; ++j)
        for (int b = 0; b < kBands; ++b) {
            const double top = kPi / 2 - j * d - b * d / kBands, bottom = top - d / kBands;
            const double lat = (top + bottom) / 2, omega = d * (std::sin(top) - std::sin(bottom));
            for (int i = 0; i < level.cols; ++i) {
                const double lon = -kPi + (i + 0.5) * d;
                const std::array<double, 9> y = sh9_basis(unit(lat, lon));
                const float* v = level.at(j, i, nc);
                for (int c = 0; c < nc; ++c)
                    for (int k = 0; k < 9; ++k)
                        sh.coefficients[9 * size_t(c) + size_t(k)] += v[c] * omega * y[size_t(k)];
            }
        }
    return sh;
}

void sh9_irradiance(const SphericalHarmonics9& sh, const Imath::V3d& dir, float* out) {
    const std::array<double, 9> y = sh9_basis(dir.normalized());
    for (int c = 0; c < sh.nchannels; ++c) {
        double e = 0;
        for (int b = 0; b < 9; ++b)
            e += kBandScale[b] * sh.coefficients[9 * size_t(c) + size_t(b)] * y[size_t(b)];
        out[c] = float(e);
    }
}

std::string sh9_json(const SphericalHarmonics9& sh, const std::string& source) {
    nlohmann::ordered_json j;
    j["source"] = source;
    j["basis"] = "real spherical harmonics, bands 0-2 (Ramamoorthi and Hanrahan 2001), texkit's world axes (+y up)";
    j["order"] = {"0,0", "1,-1", "1,0", "1,1", "2,-2", "2,-1", "2,0", "2,1", "2,2"};
    j["irradiance"] = "E(n) = (1/pi) sum_l A_l sum_m L_lm Y_lm(n), A = pi, 2pi/3, pi/4";
    j["channels"] = sh.nchannels;
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    for (int k = 0; k < 9; ++k) {
        nlohmann::ordered_json row = nlohmann::ordered_json::array();
        for (int c = 0; c < sh.nchannels; ++c)
            row.push_back(sh.coefficients[9 * size_t(c) + size_t(k)]);
        rows.push_back(row);
    }
    j["coefficients"] = rows;
    return j.dump(2) + "\n";
}

SphericalHarmonics9 parse_sh9_json(const std::string& text) {
    const char* what = "not a spherical-harmonics file of spheremap --sh (9 rows of \"coefficients\", one value "
                       "a channel)";
    const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
    if (!j.is_object() || !j.contains("channels") || !j["channels"].is_number_integer() ||
        !j.contains("coefficients") || !j["coefficients"].is_array() || j["coefficients"].size() != 9)
        throw Error("", what);
    SphericalHarmonics9 sh;
    sh.nchannels = j["channels"].get<int>();
    if (sh.nchannels < 1 || sh.nchannels > 16)
        throw Error("", what);
    sh.coefficients.resize(9 * size_t(sh.nchannels));
    for (size_t k = 0; k < 9; ++k) {
        const nlohmann::json& row = j["coefficients"][k];
        if (!row.is_array() || row.size() != size_t(sh.nchannels))
            throw Error("", what);
        for (int c = 0; c < sh.nchannels; ++c) {
            if (!row[size_t(c)].is_number())
                throw Error("", what);
            sh.coefficients[9 * size_t(c) + k] = row[size_t(c)].get<double>();
        }
    }
    return sh;
}

}  // namespace texkit
