// The OpenGL reference's own environment lookups, without texkit's
// EnvironmentMap (the code under test): a direction to a position in the
// map's level 0, then a plain bilinear lookup between the four pixels around
// it, clamped to the image (lat-long, sphere map) or to the face (cube).
//   lat-long, cube  OpenEXR's direction-to-pixel mappings (ImfEnvmap.h:
//                   LatLongMap, CubeMap; a cube is N x 6N, OpenEXR's faces);
//   sphere map      GL_SPHERE_MAP's (the OpenGL 2.1 specification, 2.11.4):
//                   for the eye-space reflection r, m = 2 sqrt(rx^2 + ry^2 +
//                   (rz + 1)^2), s = rx / m + 1/2, t = ry / m + 1/2, t = 0 at
//                   the image's bottom row, as GL's texture images.
// Used by texkit_glref (to fill GL's cube faces) and by the reflection truth
// (reflection_truth.h), which looks every sub-ray up here.
#pragma once

#include "texkit/env/envmap.h"
#include "texkit/core/image.h"

#include <OpenEXR/ImfEnvmap.h>

#include <algorithm>
#include <cmath>

namespace texkit_ref {

class PlainEnvironment {
public:
    // rgb: linear, three channels; a sphere map is looked up with eye-space
    // directions, the others with world-space ones.
    PlainEnvironment(texkit::Image rgb, texkit::EnvLayout layout) : img_(std::move(rgb)), layout_(layout) {}

    void lookup(const Imath::V3f& dir, float* rgb) const {
        if (layout_ == texkit::EnvLayout::Sphere) {
            const double rx = dir.x, ry = dir.y, rz = dir.z;
            const double len = std::sqrt(rx * rx + ry * ry + rz * rz);
            const double ux = rx / len, uy = ry / len, uz = rz / len;
            const double m = 2 * std::sqrt(ux * ux + uy * uy + (uz + 1) * (uz + 1));
            // (Straight behind, m = 0: the rim, on +x's side.)
            const double s = m > 0 ? ux / m + 0.5 : 1.0, t = m > 0 ? uy / m + 0.5 : 0.5;
            // Pixel centres at whole numbers, rows from the top.
            const Imath::V2f p(float(s * img_.width - 0.5), float((1 - t) * img_.height - 0.5));
            bilinear(p, Imath::Box2i({0, 0}, {img_.width - 1, img_.height - 1}), rgb);
            return;
        }
        if (layout_ == texkit::EnvLayout::LatLong) {
            const Imath::Box2i dw({0, 0}, {img_.width - 1, img_.height - 1});
            bilinear(Imf::LatLongMap::pixelPosition(dw, dir), dw, rgb);
            return;
        }
        const int n = img_.width;
        const Imath::Box2i dw({0, 0}, {n - 1, 6 * n - 1});
        Imf::CubeMapFace face;
        Imath::V2f pos;
        Imf::CubeMap::faceAndPixelPosition(dir, dw, face, pos);
        const Imath::V2f lo = Imf::CubeMap::pixelPosition(face, dw, {0, 0});
        const Imath::V2f hi = Imf::CubeMap::pixelPosition(face, dw, {float(n - 1), float(n - 1)});
        const Imath::Box2i fw({int(std::min(lo.x, hi.x)), int(std::min(lo.y, hi.y))},
                              {int(std::max(lo.x, hi.x)), int(std::max(lo.y, hi.y))});
        bilinear(Imf::CubeMap::pixelPosition(face, dw, pos), fw, rgb);
    }

private:
    // Pixel centres at whole numbers (OpenEXR's pixel positions), rows from
    // the top (file order, as Image keeps them).
    void bilinear(const Imath::V2f& p, const Imath::Box2i& box, float* rgb) const {
        const float x = std::clamp(p.x, float(box.min.x), float(box.max.x));
        const float y = std::clamp(p.y, float(box.min.y), float(box.max.y));
        const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
        const int x1 = std::min(x0 + 1, box.max.x), y1 = std::min(y0 + 1, box.max.y);
        const float fx = x - float(x0), fy = y - float(y0);
        for (int c = 0; c < 3; ++c)
            rgb[c] = (1 - fy) * ((1 - fx) * img_.at(x0, y0)[c] + fx * img_.at(x1, y0)[c]) +
                     fy * ((1 - fx) * img_.at(x0, y1)[c] + fx * img_.at(x1, y1)[c]);
    }

    texkit::Image img_;
    texkit::EnvLayout layout_;
};

// The first three channels of in (a grey image's one channel three times).
inline texkit::Image rgb_of(const texkit::Image& in) {
    texkit::Image rgb(in.width, in.height, 3);
    for (size_t i = 0; i < rgb.npixels(); ++i)
        for (size_t k = 0; k < 3; ++k)
            rgb.pixels[3 * i + k] = in.pixels[size_t(in.nchannels) * i + (in.nchannels >= 3 ? k : 0)];
    return rgb;
}

}  // namespace texkit_ref
