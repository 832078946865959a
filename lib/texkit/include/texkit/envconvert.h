// Making environment maps of any layout from an EnvironmentMap (issue 4,
// library part): sphere maps for one viewing frame (chapter 12.1.4, the
// chapter's third way: each texel gets the environment seen along its
// reflection ray), lat-long maps and cube maps.
//
// Every output texel integrates its own footprint: n x n stratified
// sub-texel directions, each an EnvironmentMap lookup filtered over its
// share of the texel's angular size (measured from the mapping itself, so the
// sphere map's stretched rim gets wide lookups). Sphere-map texels outside
// the unit disc are black with alpha 0; texels the rim crosses get the
// covered fraction as alpha.
#pragma once

#include "texkit/envsample.h"

#include <Imath/ImathVec.h>

#include <functional>

namespace texkit {

// The eye-space frame of a sphere map: the viewer looks along `look` with
// `up` toward +y (DESIGN.md: eye space looks down -z). Defaults: the
// identity frame, looking down -z with +y up.
struct ViewFrame {
    Imath::V3d look{0, 0, -1};
    Imath::V3d up{0, 1, 0};
    // World direction of an eye-space direction. Throws Error when look and
    // up are parallel or zero.
    Imath::V3d to_world(const Imath::V3d& eye) const;
};

struct EnvConvertOptions {
    EnvLayout layout = EnvLayout::Sphere;
    int size = 512;      // sphere: size x size; lat-long: 2 size x size; cube: size x 6 size
    ViewFrame view;      // sphere maps only
    int samples = 2;     // n: n x n sub-texel samples per texel
    int threads = 0;
    // Called now and then with the rows done so far (from worker threads,
    // one call at a time).
    std::function<void(int done, int rows)> progress;
};

// The output image: the environment's channels, plus alpha for sphere maps.
// Deterministic: every texel is a pure function of its position.
Image render_environment(const EnvironmentMap& env, const EnvConvertOptions& opts);

}  // namespace texkit
