// What a render writes at each sample (texrender --aov): the AOVs, their
// words and channels, and the miplevel AOV's values where no level is.
#pragma once

#include "texkit/core/words.h"

namespace texkit {

enum class Aov { Beauty, Depth, Normal, Uv, MipLevel };
inline constexpr Word<Aov> kAovWords[] = {{Aov::Beauty, "beauty"},
                                          {Aov::Depth, "depth"},
                                          {Aov::Normal, "normal"},
                                          {Aov::Uv, "uv"},
                                          {Aov::MipLevel, "miplevel"}};
// The miplevel AOV where nothing is drawn, and on a surface drawn without a
// colour texture.
inline constexpr float kLodNothing = -1.0f, kLodUntextured = -2.0f;

// Channels of an AOV: 3 (beauty, normal), 2 (uv) or 1 (depth, miplevel).
inline int aov_channels(Aov aov) {
    return aov == Aov::Depth || aov == Aov::MipLevel ? 1 : aov == Aov::Uv ? 2 : 3;
}

}  // namespace texkit
