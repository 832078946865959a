// The two ways of writing OpenEXR in parallel that issue 10 names, side by
// side in one run, on the same pixels:
//   oiio-bands   OpenImageIO as texkit wrote before: 256-row bands
//   oiio-whole   OpenImageIO given whole levels, OpenEXR's own thread pool
//                (OIIO::attribute("exr_threads", cores)) compressing the
//                chunks of each call in parallel
//   texkit       ExrChunkWriter (exrwrite.h): OpenEXR's C core, the chunks
//                deflated by libdeflate on OpenImageIO's pool
// Two files: a 1024x6144 half scanline zip EXR (spheremap's cube) and a
// 2048x2048 six-channel float tiled MIP zip EXR (bumpnormal's slopes).
// Pixels: a smooth gradient plus noise. Prints the median wall time of
// ROUNDS rounds and the file size of each.
//   texkit_bench_exrwrite OUTDIR [ROUNDS]
#include "texkit/io/oiioconvert.h"
#include "texkit/io/exrwrite.h"

#include <OpenImageIO/imageio.h>
#include <OpenImageIO/sysutil.h>
#include <OpenImageIO/timer.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <sys/stat.h>
#include <vector>

namespace {

struct Level {
    int w, h;
    std::vector<float> px;
};

std::vector<Level> make_levels(int w, int h, int nc, bool mip) {
    std::vector<Level> levels;
    std::mt19937 rng(1);
    std::normal_distribution<float> noise(0.0f, 0.02f);
    levels.push_back({w, h, std::vector<float>(size_t(w) * h * nc)});
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < nc; ++c)
                levels[0].px[(size_t(y) * w + x) * nc + c] =
                    0.2f + 0.6f * float(y) / h + 0.1f * float(c) * x / w + noise(rng);
    while (mip && (levels.back().w > 1 || levels.back().h > 1)) {
        const Level& a = levels.back();
        Level b{std::max(1, a.w / 2), std::max(1, a.h / 2), {}};
        b.px.resize(size_t(b.w) * b.h * nc);
        for (int y = 0; y < b.h; ++y)
            for (int x = 0; x < b.w; ++x)
                for (int c = 0; c < nc; ++c)
                    b.px[(size_t(y) * b.w + x) * nc + c] =
                        a.px[(size_t(std::min(2 * y, a.h - 1)) * a.w + std::min(2 * x, a.w - 1)) * nc + c];
        levels.push_back(std::move(b));
    }
    return levels;
}

OIIO::ImageSpec spec_of(const Level& l, int nc, OIIO::TypeDesc t, bool tiled) {
    OIIO::ImageSpec s(l.w, l.h, nc, t);
    s.attribute("compression", "zip");
    if (tiled) {
        s.tile_width = s.tile_height = 64;
        s.attribute("openexr:levelmode", 1);
        s.attribute("openexr:roundingmode", 0);
        s.attribute("textureformat", "Plain Texture");
    }
    return s;
}

bool write_oiio(const std::string& path, const std::vector<Level>& levels, int nc,
                OIIO::TypeDesc t, bool tiled, bool whole) {
    auto out = OIIO::ImageOutput::create(path);
    for (size_t l = 0; l < levels.size(); ++l) {
        const Level& L = levels[l];
        if (!out->open(path, spec_of(L, nc, t, tiled),
                       l ? OIIO::ImageOutput::AppendMIPLevel : OIIO::ImageOutput::Create))
            return false;
        const int band = whole ? L.h : 256;
        for (int y0 = 0; y0 < L.h; y0 += band) {
            const int y1 = std::min(L.h, y0 + band);
            const float* p = L.px.data() + size_t(y0) * L.w * nc;
            const bool ok = tiled ? out->write_tiles(0, L.w, y0, y1, 0, 1, OIIO::TypeFloat, p)
                                  : out->write_scanlines(y0, y1, 0, OIIO::TypeFloat, p);
            if (!ok)
                return false;
        }
    }
    return out->close();
}

void write_texkit(const std::string& path, const std::vector<Level>& levels, int nc,
                  OIIO::TypeDesc t, bool tiled) {
    auto out = texkit::ExrChunkWriter::create(path, path, {texkit::from_oiio(spec_of(levels[0], nc, t, tiled))}, 0);
    for (size_t l = 0; l < levels.size(); ++l)
        for (int y0 = 0; y0 < levels[l].h; y0 += 256)
            out->add_rows(0, int(l), y0, std::min(levels[l].h, y0 + 256),
                          levels[l].px.data() + size_t(y0) * levels[l].w * nc);
    out->finish();
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

long file_size(const std::string& p) {
    struct stat st;
    return ::stat(p.c_str(), &st) == 0 ? long(st.st_size) : -1;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: texkit_bench_exrwrite OUTDIR [ROUNDS]\n");
        return 2;
    }
    const std::string dir = argv[1];
    const int rounds = argc > 2 ? std::atoi(argv[2]) : 3;
    const int cores = int(OIIO::Sysutil::hardware_concurrency());
    int default_exr_threads = 0;
    OIIO::getattribute("exr_threads", default_exr_threads);
    std::printf("OpenImageIO's default exr_threads: %d; cores: %d\n", default_exr_threads, cores);
    struct Case {
        const char* name;
        int w, h, nc;
        OIIO::TypeDesc t;
        bool tiled;
    };
    for (const Case& c : {Case{"scanline 1024x6144 half RGB", 1024, 6144, 3, OIIO::TypeDesc::HALF, false},
                          Case{"tiled MIP 2048^2 float x6", 2048, 2048, 6, OIIO::TypeDesc::FLOAT, true}}) {
        const std::vector<Level> levels = make_levels(c.w, c.h, c.nc, c.tiled);
        std::vector<double> t[3];
        for (int r = 0; r < rounds; ++r)
            for (int way = 0; way < 3; ++way) {
                const std::string path = dir + "/way" + std::to_string(way) + ".exr";
                OIIO::attribute("exr_threads", way == 1 ? cores : default_exr_threads);
                OIIO::Timer timer;
                if (way == 2)
                    write_texkit(path, levels, c.nc, c.t, c.tiled);
                else if (!write_oiio(path, levels, c.nc, c.t, c.tiled, way == 1))
                    return 1;
                t[way].push_back(timer());
            }
        std::printf("%s (%d rounds, medians):\n", c.name, rounds);
        const char* names[3] = {"oiio-bands (before)", "oiio-whole + exr_threads", "texkit ExrChunkWriter"};
        for (int way = 0; way < 3; ++way)
            std::printf("  %-26s %6.3f s  %9ld bytes\n", names[way], median(t[way]),
                        file_size(dir + "/way" + std::to_string(way) + ".exr"));
    }
    return 0;
}
