// The supersampled truth of a mirror sphere's reflection (reflection_truth.h),
// and the error of rendered images against it:
//   texkit_reflection_truth SCENE.json TRUTH.exr [IMAGE.exr ...]
// writes the truth (linear float RGB) for the scene's first sphere with an
// environment, then prints one line per image:
//   IMAGE disc_rms D rim_rms R disc_pixels N rim_pixels M
// Images are read as linear (texrender -d float, texkit_glref).
#include "reflection_truth.h"

#include "texkit/io/imageio.h"

#include <OpenImageIO/imageio.h>

#include <cstdio>

using namespace texkit;

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: texkit_reflection_truth SCENE.json TRUTH.exr [IMAGE.exr ...]\n");
        return 2;
    }
    try {
        const Scene sc = load_scene(argv[1]);
        size_t index = sc.objects.size();
        for (size_t i = 0; i < sc.objects.size() && index == sc.objects.size(); ++i)
            if (sc.objects[i].kind == SceneObject::Kind::Sphere && !sc.objects[i].material.environment.empty())
                index = i;
        if (index == sc.objects.size())
            throw Error(argv[1], "no sphere with an environment");
        const ColorConfig config;
        const texkit_ref::ReflectionTruth t = texkit_ref::reflection_truth(sc, index, config);
        OIIO::ImageSpec spec(t.image.width, t.image.height, 3, OIIO::TypeDesc::FLOAT);
        auto out = OIIO::ImageOutput::create(argv[2]);
        if (!out || !out->open(argv[2], spec) || !out->write_image(OIIO::TypeDesc::FLOAT, t.image.pixels.data()) ||
            !out->close())
            throw Error(argv[2], "cannot write");
        for (int i = 3; i < argc; ++i) {
            const Image img = read_image(argv[i], config, ReadOptions{});
            const texkit_ref::RegionRms r = texkit_ref::region_rms(t, img);
            std::printf("%s disc_rms %.6f rim_rms %.6f disc_pixels %lld rim_pixels %lld\n", argv[i], r.disc, r.rim,
                        r.disc_pixels, r.rim_pixels);
        }
    } catch (const Error& e) {
        std::fprintf(stderr, "texkit_reflection_truth: %s\n", e.message().c_str());
        return 1;
    }
    return 0;
}
