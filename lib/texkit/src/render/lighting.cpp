// Blinn-Phong sums over the scene's lights (lighting.h).
#include "texkit/render/lighting.h"

#include "shading_detail.h"

#include <algorithm>
#include <cmath>

namespace texkit {

using Imath::V3d;
using shading_detail::clamp01;
using shading_detail::mul;
using shading_detail::to_d;

namespace {

// The direction toward light l from p and its attenuation (intensity,
// spot cone); false where the light does not reach p.
bool light_direction(const SceneLight& l, const V3d& p, V3d& L, double& atten) {
    atten = l.intensity;
    if (l.kind == SceneLight::Kind::Directional) {
        L = -l.direction.normalized();
        return true;
    }
    L = (l.position - p);
    const double d = L.length();
    if (d == 0)
        return false;
    L /= d;
    if (l.kind == SceneLight::Kind::Spot) {
        const double cosang = (-L).dot(l.direction.normalized());
        if (cosang < std::cos(l.cone * M_PI / 180.0))
            return false;
        atten *= std::pow(std::max(0.0, cosang), l.falloff);
    }
    return true;
}

}  // namespace

V3d light_sum(const Scene& sc, const SceneMaterial& m, const V3d& p, V3d n, const V3d& eye, LightSet set,
              const ShadowContext& shadows, const V3d* diffuse) {
    n = n.length() > 0 ? n.normalized() : n;
    const V3d kd = diffuse ? *diffuse : to_d(m.diffuse), ks = to_d(m.specular);
    if (sc.lights.empty())
        return set == LightSet::Shadowed ? V3d(0, 0, 0) : kd;  // no lights: unlit, as OpenGL with lighting off
    V3d c(0, 0, 0);
    if (set != LightSet::Shadowed)
        c = mul(to_d(sc.ambient), kd);
    const V3d v = (eye - p).normalized();
    for (size_t li = 0; li < sc.lights.size(); ++li) {
        const SceneLight& l = sc.lights[li];
        const ShadowMap* sm = shadows.maps && li < shadows.maps->size() ? (*shadows.maps)[li] : nullptr;
        const bool baked = int(li) == shadows.texture_light;
        const bool shadowed = sm || baked;
        if ((set == LightSet::Unshadowed && shadowed) || (set == LightSet::Shadowed && !shadowed))
            continue;
        V3d L(0, 0, 0);
        double atten = 0;
        if (!light_direction(l, p, L, atten))
            continue;
        const double ndl = n.dot(L);
        if (ndl <= 0)
            continue;
        if (baked) {
            atten *= shadows.texture_visibility;
        } else if (sm) {
            ShadowQuery q;
            q.p = p, q.dpdx = shadows.dpdx, q.dpdy = shadows.dpdy;
            q.bias = l.shadow_bias, q.softness = l.shadow_softness;
            q.tan_theta = std::sqrt(std::max(0.0, 1 - ndl * ndl)) / ndl;
            atten *= sm->visibility(q);
        }
        if (shadowed && atten == 0)
            continue;
        const V3d hv = (L + v).normalized();
        const double spec = std::pow(std::max(0.0, n.dot(hv)), m.shininess);
        const V3d lc = to_d(l.color) * atten;
        c += V3d(lc.x * (kd.x * ndl + ks.x * spec), lc.y * (kd.y * ndl + ks.y * spec),
                 lc.z * (kd.z * ndl + ks.z * spec));
    }
    return c;
}

V3d light(const Scene& sc, const SceneMaterial& m, const V3d& p, const V3d& n, const V3d& eye, LightSet set,
          const ShadowContext& shadows, const V3d* diffuse) {
    return clamp01(light_sum(sc, m, p, n, eye, set, shadows, diffuse));
}

}  // namespace texkit
