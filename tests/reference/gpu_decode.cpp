// texkit_gpu_decode --codes IN OUT.png: level 0 as the file's own codes
// (sRGB codes stay sRGB), 8-bit, for PSNR in the format's space
// (bench/gpu_vs_peers.sh).
// texkit_gpu_decode IN.ktx2|IN.dds OUT.exr: the levels of a GPU texture as
// texkit's reader decodes them (io/gputexture.h), written as a float
// OpenEXR pyramid of the same levels in linear light, with the texture's
// texkit:* attributes: the "same asset decoded" that texrender's KTX2
// rendering is compared with (tests/cli/texrender/gpu_assets.sh).
#include "texkit/core/error.h"
#include "texkit/imaging/color.h"
#include "texkit/io/imageio.h"

#include <cstdio>
#include <string>

int main(int argc, char** argv) {
    using namespace texkit;
    const bool codes = argc == 4 && std::string(argv[1]) == "--codes";
    if (argc != 3 && !codes) {
        std::fprintf(stderr, "usage: texkit_gpu_decode [--codes] IN.ktx2|IN.dds OUT\n");
        return 2;
    }
    try {
        const ColorConfig config;
        if (codes) {
            ReadOptions ro;
            ro.data = true;  // the codes as they are
            Image level0 = read_image(argv[2], config, ro);
            if (level0.nchannels == 2) {  // (a PNG of two channels would be grey and alpha)
                Image rgb(level0.width, level0.height, 3);
                for (size_t i = 0; i < size_t(level0.width) * size_t(level0.height); ++i)
                    rgb.pixels[3 * i] = level0.pixels[2 * i], rgb.pixels[3 * i + 1] = level0.pixels[2 * i + 1];
                level0 = std::move(rgb);
            }
            write_flat(argv[3], argv[3], level0, config, TypeDesc::UINT8, "", true);
            return 0;
        }
        const ImageSpec spec = read_spec(argv[1]);
        ReadOptions ro;
        ro.data = spec.get_string_attribute("oiio:ColorSpace") == "raw";
        const Pyramid levels = read_pyramid(argv[1], config, ro);
        TextureWriteOptions wo;
        wo.type = TypeDesc::FLOAT;
        wo.colorspace = config.linear();
        wo.data = ro.data;
        wo.format = "openexr";
        // (Its pixels are linear now, whatever space the blocks were in.)
        for (const auto& p : spec.extra_attribs)
            if ((p.name().rfind("texkit:", 0) == 0 && p.name() != "texkit:colorspace") || p.name() == "wrapmodes" ||
                p.name() == "textureformat")
                wo.attributes.attribute(p.name(), p.type(), p.data());
        wo.attributes.attribute("texkit:colorspace", ro.data ? std::string("raw") : config.linear());
        write_texture(argv[2], argv[2], levels, config, wo);
    } catch (const Error& e) {
        std::fprintf(stderr, "texkit_gpu_decode: %s\n", e.message().c_str());
        return 1;
    }
    return 0;
}
