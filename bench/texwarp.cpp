// texkit's lookups on testtex's own mapping, for bench/filtering_study.sh:
// OpenImageIO's testtex renders a texture through a fixed plane-to-image
// homography (its default "warp": scale 0.3, rotate 25 degrees, translate
// (0.75, 0.25), a perspective of (2, 0, 0; 0, 0.8, -0.55; 0, 0, 1), inverted,
// applied to (x + 0.5) / width, (y + 0.5) / height, its derivatives the
// differences to the next pixel right and down). This renders the same
// pixels through texkit::sample, so that texkit's filters and
// OpenImageIO's TextureSystem are measured on the same footprints of the
// same .tx. OpenImageIO's t runs down the image and texkit's up: t is
// flipped.
//
//   texkit_bench_texwarp TEXTURE OUT.exr MODE WIDTH HEIGHT
//
// MODE: nearest, bilinear, trilinear, anisotropic, ewa, or truthN (the mean
// of N x N bilinear lookups of level 0 across each pixel's own homography,
// not its linear footprint). Prints the time of the lookups alone (one
// thread, the median of five runs) in ns a pixel.
#include "texkit/core/error.h"
#include "texkit/imaging/color.h"
#include "texkit/imaging/sampler.h"
#include "texkit/io/imageio.h"

#include <Imath/ImathMatrix.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

Imath::M33f warp_matrix() {
    Imath::M33f scale, rot, trans;
    scale.scale(Imath::V2f(0.3f, 0.3f));
    rot.rotate(float(25.0 * M_PI / 180.0));
    trans.translate(Imath::V2f(0.75f, 0.25f));
    const Imath::M33f persp(2, 0, 0, 0, 0.8f, -0.55f, 0, 0, 1);
    Imath::M33f m = persp * rot * trans * scale;
    m.invert();
    return m;
}

// OpenImageIO's (s, t) at image position (x, y) in pixels.
Imath::V2f warp(const Imath::M33f& m, float x, float y, int w, int h) {
    Imath::V2f c(x / float(w), y / float(h)), out;
    m.multVecMatrix(c, out);
    return out;
}

// The image through the warp: each pixel's lookup, or its truth.
void render(const texkit::Pyramid& pyr, const Imath::M33f& m, const texkit::SampleOptions& o, int truth_n, int w,
            int h, float* out) {
    const int nc = pyr[0].nchannels;
    std::vector<float> px(static_cast<size_t>(nc));
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float* dst = &out[(size_t(y) * size_t(w) + size_t(x)) * size_t(nc)];
            if (truth_n) {
                for (int j = 0; j < truth_n; ++j)
                    for (int i = 0; i < truth_n; ++i) {
                        const Imath::V2f c = warp(m, float(x) + (float(i) + 0.5f) / float(truth_n),
                                                  float(y) + (float(j) + 0.5f) / float(truth_n), w, h);
                        texkit::sample_bilinear(pyr[0], c.x, 1.0f - c.y, o.wrap, px.data());
                        for (int k = 0; k < nc; ++k)
                            dst[k] += px[size_t(k)] / float(truth_n * truth_n);
                    }
                continue;
            }
            const Imath::V2f c = warp(m, float(x) + 0.5f, float(y) + 0.5f, w, h);
            const Imath::V2f cx = warp(m, float(x) + 1.5f, float(y) + 0.5f, w, h) - c;
            const Imath::V2f cy = warp(m, float(x) + 0.5f, float(y) + 1.5f, w, h) - c;
            const texkit::Footprint fp{cx.x, -cx.y, cy.x, -cy.y};
            texkit::sample(pyr, c.x, 1.0f - c.y, fp, o, dst);
        }
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 6) {
        std::fprintf(stderr, "usage: texkit_bench_texwarp TEXTURE OUT.exr MODE WIDTH HEIGHT\n");
        return 2;
    }
    try {
        const std::string mode = argv[3];
        const int w = std::stoi(argv[4]), h = std::stoi(argv[5]);
        texkit::ColorConfig config;
        const texkit::Pyramid pyr = texkit::read_pyramid(argv[1], config, texkit::ReadOptions{});
        const int nc = pyr[0].nchannels;
        texkit::SampleOptions o;
        o.wrap = {texkit::Wrap::Periodic, texkit::Wrap::Periodic};
        const int truth_n = mode.rfind("truth", 0) == 0 ? std::stoi(mode.substr(5)) : 0;
        if (!truth_n)
            o.mode = texkit::parse_samplemode(mode);
        const Imath::M33f m = warp_matrix();
        std::vector<float> out(size_t(w) * size_t(h) * size_t(nc));
        // The lookups five times (the output rewritten), the median time.
        std::vector<double> times;
        for (int rep = 0; rep < 5; ++rep) {
            std::fill(out.begin(), out.end(), 0.0f);
            const auto t0 = std::chrono::steady_clock::now();
            render(pyr, m, o, truth_n, w, h, out.data());
            times.push_back(std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count());
        }
        std::sort(times.begin(), times.end());
        const double ns = times[2];
        std::printf("%s %dx%d: %.1f ns a pixel\n", mode.c_str(), w, h, ns / (double(w) * h));
        auto file = OIIO::ImageOutput::create(argv[2]);
        OIIO::ImageSpec spec(w, h, nc, OIIO::TypeDesc::FLOAT);
        if (!file || !file->open(argv[2], spec) || !file->write_image(OIIO::TypeDesc::FLOAT, out.data()) ||
            !file->close()) {
            std::fprintf(stderr, "texkit_bench_texwarp: cannot write %s\n", argv[2]);
            return 1;
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "texkit_bench_texwarp: %s\n", e.what());
        return 1;
    }
    return 0;
}
