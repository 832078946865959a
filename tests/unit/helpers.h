// Small helpers shared by the unit tests.
#pragma once

#include "texkit/image.h"

#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>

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

}  // namespace texkit_test
