// The quality figures of bench/gpu_vs_peers.sh: level 0 of two images,
// read through OpenImageIO (PNG, OpenEXR, DDS of the formats bcdec knows).
//   gpu_quality psnr A B CHANNELS       PSNR over the first CHANNELS, peak 1
//   gpu_quality angle SOURCE DECODED    mean angle (degrees) between the
//       normals of a normal map (RGB = n/2 + 1/2) and of its decoded blocks,
//       whose z is rebuilt from x and y (BC5 keeps only those)
//   gpu_quality tonemapped A B EXPOSURE PSNR of clamp(x 2^EXPOSURE) in sRGB
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

std::vector<float> level0(const char* path, int& w, int& h, int& nc) {
    OIIO::ImageBuf b(path, 0, 0);
    if (!b.read(0, 0, true, OIIO::TypeDesc::FLOAT)) {
        std::fprintf(stderr, "gpu_quality: %s: %s\n", path, b.geterror().c_str());
        std::exit(1);
    }
    w = b.spec().width, h = b.spec().height, nc = b.spec().nchannels;
    std::vector<float> px(size_t(w) * size_t(h) * size_t(nc));
    b.get_pixels(b.roi(), OIIO::TypeDesc::FLOAT, px.data());
    return px;
}

float srgb(float v) {
    v = std::min(1.0f, std::max(0.0f, v));
    return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1 / 2.4f) - 0.055f;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 4) {
        std::fprintf(stderr, "usage: gpu_quality psnr|angle|tonemapped A B [CHANNELS|EXPOSURE]\n");
        return 2;
    }
    const std::string what = argv[1];
    int wa, ha, na, wb, hb, nb;
    const std::vector<float> a = level0(argv[2], wa, ha, na), b = level0(argv[3], wb, hb, nb);
    if (wa != wb || ha != hb) {
        std::fprintf(stderr, "gpu_quality: sizes differ\n");
        return 1;
    }
    const size_t n = size_t(wa) * size_t(ha);
    double sum = 0;
    size_t count = 0;
    if (what == "angle") {
        for (size_t i = 0; i < n; ++i) {
            double s[3], d[3];
            for (int c = 0; c < 3; ++c)
                s[c] = 2.0 * a[i * size_t(na) + size_t(c)] - 1.0;
            d[0] = 2.0 * b[i * size_t(nb)] - 1.0, d[1] = 2.0 * b[i * size_t(nb) + 1] - 1.0;
            d[2] = std::sqrt(std::max(0.0, 1 - d[0] * d[0] - d[1] * d[1]));
            const double ls = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
            const double ld = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
            const double cosine = (s[0] * d[0] + s[1] * d[1] + s[2] * d[2]) / (ls * ld);
            sum += std::acos(std::min(1.0, std::max(-1.0, cosine))) * 180 / M_PI, ++count;
        }
        std::printf("%.4f\n", sum / double(count));
        return 0;
    }
    const int channels = what == "psnr" ? std::atoi(argv[4]) : 3;
    const float scale = what == "tonemapped" ? std::exp2(std::atof(argv[4])) : 1.0f;
    for (size_t i = 0; i < n; ++i)
        for (int c = 0; c < channels; ++c) {
            float x = a[i * size_t(na) + size_t(c)], y = b[i * size_t(nb) + size_t(c)];
            if (what == "tonemapped")
                x = srgb(x * scale), y = srgb(y * scale);
            sum += double(x - y) * double(x - y), ++count;
        }
    std::printf("%.3f\n", 10 * std::log10(double(count) / std::max(sum, 1e-30)));
    return 0;
}
