// Small helpers shared by the unit tests.
#pragma once

#include "texkit/env/envmap.h"
#include "texkit/core/image.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

namespace texkit_test {

// A fresh scratch folder for one test.
inline std::string scratch(const std::string& name) {
    const char* env = std::getenv("TEXKIT_TEST_TMP");
    std::filesystem::path base = env ? env : std::filesystem::temp_directory_path() / "texkit-unit";
    std::filesystem::path dir = base / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir.string();
}

// A file's bytes ("" when it cannot be read), as a string and as octets.
inline std::string file_bytes(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(f), {});
}
inline std::vector<unsigned char> file_octets(const std::string& path) {
    const std::string s = file_bytes(path);
    return std::vector<unsigned char>(s.begin(), s.end());
}

// Deterministic noise image in [0, 1).
inline texkit::Image noise_image(int w, int h, int c, unsigned seed = 1) {
    texkit::Image img(w, h, c);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    for (auto& v : img.pixels)
        v = u(rng);
    return img;
}

// Horizontal ramp: every texel holds its own s coordinate (i + 0.5) / w.
inline texkit::Image ramp_s(int w, int h) {
    texkit::Image img(w, h, 1);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            img.at(x, y)[0] = (float(x) + 0.5f) / float(w);
    return img;
}

// f(d) = 1 + 0.5 dx + 0.25 dy + 0.125 dz: a smooth environment, different
// along every axis.
inline float smooth_env(const Imath::V3d& d) {
    return float(1.0 + 0.5 * d.x + 0.25 * d.y + 0.125 * d.z);
}

// smooth_env as a w x h lat-long map and as a cube map of n x n faces.
inline texkit::Image smooth_latlong(int w, int h) {
    texkit::Image img(w, h, 1);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            img.at(x, y)[0] = smooth_env(texkit::latlong_direction(Imath::V2d(x, y), w, h));
    return img;
}

inline texkit::Image smooth_cube(int n) {
    texkit::Image img(n, 6 * n, 1);
    for (int y = 0; y < 6 * n; ++y)
        for (int x = 0; x < n; ++x) {
            texkit::CubeFace face;
            Imath::V2d pos;
            texkit::cube_face_of_pixel(Imath::V2d(x, y), n, face, pos);
            img.at(x, y)[0] = smooth_env(texkit::cube_direction(face, pos, n).normalized());
        }
    return img;
}

}  // namespace texkit_test
