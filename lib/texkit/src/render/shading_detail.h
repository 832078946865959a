// What shading.cpp and reflection.cpp share of FragmentShader: a triangle
// and a fragment as its stages see them, and small colour helpers. Private
// to src/render/.
#pragma once

#include "texkit/render/shading.h"

#include <Imath/ImathVec.h>

#include <algorithm>
#include <array>
#include <vector>

namespace texkit {

namespace shading_detail {

inline Imath::V3d to_d(const Imath::V3f& v) { return {v.x, v.y, v.z}; }

inline Imath::V3d clamp01(const Imath::V3d& c) {
    return {std::clamp(c.x, 0.0, 1.0), std::clamp(c.y, 0.0, 1.0), std::clamp(c.z, 0.0, 1.0)};
}

inline Imath::V3d mul(const Imath::V3d& a, const Imath::V3d& b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }

}  // namespace shading_detail

// A triangle as its fragments see it: the draw list's indices resolved.
struct FragmentShader::Triangle {
    const TriangleSetup& setup;
    const std::array<Corner, 3>& v;
    const SceneObject* object;
    const MaterialAssets* assets;
    const FaceShading& face;
};

// A fragment's interpolation: perspective-correct weights, texture
// coordinates and their exact screen derivatives (lane i of a batch's).
struct FragmentShader::Fragment {
    PerspectiveInterpolator in;
    std::array<double, 3> wv;
    double S = 0, T = 0;
    Footprint fp;
    Imath::V3d P{0, 0, 0};  // world position (where something needs it)
    std::vector<float>* scratch;

    Fragment(const TriangleSetup& t, const double* l, const std::array<simd::D4, 3>& w,
             const LaneTexcoords& tc, int i, std::vector<float>* s)
        : in(t, l), wv{w[0][i], w[1][i], w[2][i]}, S(tc.s[i]), T(tc.t[i]), scratch(s) {
        fp.dsdx = tc.dsdx[i], fp.dsdy = tc.dsdy[i], fp.dtdx = tc.dtdx[i], fp.dtdy = tc.dtdy[i];
    }
    template <class Get>
    Imath::V3d attr(const Triangle& d, Get get) const {
        return get(d.v[0]) * wv[0] + get(d.v[1]) * wv[1] + get(d.v[2]) * wv[2];
    }
    float* texel(int channels) const {
        if (size_t(channels) > scratch->size())
            scratch->resize(size_t(channels));
        return scratch->data();
    }
};

}  // namespace texkit
