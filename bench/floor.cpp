// The floor for mipgen's benchmark: the time any tool must spend to decode
// the input and encode the output, with no filtering and no colour work.
// Decodes INPUT in its own pixel type, then writes a tiled zip TIFF of it
// plus every ROUND_DOWN level made by plain decimation (every other texel),
// all in the input's type, through OpenImageIO (as maketx does), or with
// WRITER "texkit" through texkit's TiledTiffWriter (tiles deflated in
// parallel by libdeflate: the floor after issue 10). No overlap of the two.
//   texkit_bench_floor INPUT OUTPUT.tx [oiio|texkit]
#include "texkit/io/oiioconvert.h"
#include "texkit/core/error.h"
#include "texkit/io/tiffwrite.h"

#include <OpenImageIO/imageio.h>
#include <OpenImageIO/timer.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace {

// One level through either writer.
class LevelWriter {
public:
    LevelWriter(const char* path, bool texkit)
        : path_(path), texkit_(texkit), oiio_(OIIO::ImageOutput::create("tiff")),
          ours_(path, path, 0) {}
    bool write(const OIIO::ImageSpec& spec, const unsigned char* px, bool first) {
        if (!texkit_)
            return oiio_->open(path_, spec, first ? OIIO::ImageOutput::Create : OIIO::ImageOutput::AppendSubimage) &&
                   oiio_->write_image(spec.format, px);
        ours_.begin_level(texkit::from_oiio(spec));
        for (int y = 0; y < spec.height; y += 256)
            ours_.write_band(y, std::min(spec.height, y + 256), px + size_t(y) * spec.scanline_bytes());
        ours_.end_level();
        return true;
    }
    bool close() {
        if (!texkit_)
            return oiio_->close();
        ours_.close();
        return true;
    }

private:
    std::string path_;
    bool texkit_;
    std::unique_ptr<OIIO::ImageOutput> oiio_;
    texkit::TiledTiffWriter ours_;
};

}  // namespace

int main(int argc, char** argv) try {
    if (argc < 3 || argc > 4) {
        std::fprintf(stderr, "usage: texkit_bench_floor INPUT OUTPUT.tx [oiio|texkit]\n");
        return 2;
    }
    const bool texkit = argc == 4 && std::string(argv[3]) == "texkit";
    OIIO::Timer timer;
    auto in = OIIO::ImageInput::open(argv[1]);
    if (!in) {
        std::fprintf(stderr, "texkit_bench_floor: %s\n", OIIO::geterror().c_str());
        return 1;
    }
    const OIIO::ImageSpec spec = in->spec();
    const OIIO::TypeDesc type = spec.format;
    const size_t px = type.size() * size_t(spec.nchannels);
    std::vector<unsigned char> level(size_t(spec.width) * spec.height * px);
    for (int y = 0; y < spec.height; y += 256)
        if (!in->read_scanlines(0, 0, y, std::min(spec.height, y + 256), 0, 0, spec.nchannels,
                                type, level.data() + size_t(y) * spec.width * px))
            return 1;
    in.reset();
    const double decode = timer.lap();
    LevelWriter out(argv[2], texkit);
    int w = spec.width, h = spec.height;
    for (int k = 0;; ++k) {
        OIIO::ImageSpec os(w, h, spec.nchannels, type);
        os.tile_width = os.tile_height = 64;
        os.attribute("compression", "zip");
        os.attribute("textureformat", "Plain Texture");
        if (!out.write(os, level.data(), k == 0))
            return 1;
        if (w == 1 && h == 1)
            break;
        const int nw = std::max(1, w / 2), nh = std::max(1, h / 2);
        std::vector<unsigned char> next(size_t(nw) * nh * px);
        for (int y = 0; y < nh; ++y)
            for (int x = 0; x < nw; ++x)
                std::memcpy(&next[(size_t(y) * nw + x) * px],
                            &level[(size_t(std::min(2 * y, h - 1)) * w + std::min(2 * x, w - 1)) * px], px);
        level.swap(next);
        w = nw;
        h = nh;
    }
    if (!out.close())
        return 1;
    std::printf("decode %.2f s, encode %.2f s\n", decode, timer.lap());
    return 0;
} catch (const texkit::Error& e) {
    std::fprintf(stderr, "texkit_bench_floor: %s\n", e.message().c_str());
    return 1;
}
