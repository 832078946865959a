#include "texkit/resolve.h"

#include <algorithm>
#include <limits>

namespace texkit {

SampleBuffer::SampleBuffer(int width, int height, Aov aov, const Imath::V3f& background)
    // Uninitialised: each band clears its own rows, in parallel, before it
    // draws (one pass over the memory, not three).
    : samples(Image::uninitialized(width, height, aov_channels(aov))), z(new float[size_t(width) * height]) {
    const int nc = samples.nchannels;
    if (nc == 3)
        samples.channelnames = {"R", "G", "B"};
    if (aov == Aov::Depth)
        samples.channelnames = {"Z"};
    else if (aov == Aov::Uv)
        samples.channelnames = {"s", "t"};
    else if (aov == Aov::MipLevel)
        samples.channelnames = {"Y"};
    samples.alpha_channel = -1;
    if (aov == Aov::Beauty)
        clear[0] = background.x, clear[1] = background.y, clear[2] = background.z;
    else if (aov == Aov::MipLevel)
        clear[0] = -1;
    else if (aov == Aov::Depth)
        clear[0] = std::numeric_limits<float>::infinity();  // nothing: as far as can be
}

void SampleBuffer::clear_rows(int y0, int y1) {
    const int W = samples.width, nc = samples.nchannels;
    std::fill(z.get() + size_t(y0) * W, z.get() + size_t(y1 + 1) * W, std::numeric_limits<float>::infinity());
    for (int y = y0; y <= y1; ++y)
        for (int x = 0; x < W; ++x)
            std::copy(clear, clear + nc, samples.at(x, y));
}

namespace {

// One pixel's value of one channel from its n x n samples.
float resolve_pixel(const Image& fine, int x, int y, int c, int ns, Aov aov) {
    double sum = 0, lsum = 0;
    int count = 0;
    float nearest = std::numeric_limits<float>::infinity();
    for (int j = 0; j < ns; ++j)
        for (int i = 0; i < ns; ++i) {
            const float v = fine.at(x * ns + i, y * ns + j)[c];
            sum += v;
            nearest = std::min(nearest, v);
            if (v >= 0)
                lsum += v, ++count;
        }
    if (aov == Aov::MipLevel)
        return count ? float(lsum / count) : -1.0f;
    return aov == Aov::Depth ? nearest : float(sum / (ns * ns));
}

}  // namespace

Image resolve(Image fine, int ns, Aov aov) {
    if (ns == 1)
        return fine;
    Image out(fine.width / ns, fine.height / ns, fine.nchannels);
    out.channelnames = fine.channelnames;
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x)
            for (int c = 0; c < out.nchannels; ++c)
                out.at(x, y)[c] = resolve_pixel(fine, x, y, c, ns, aov);
    return out;
}

Image miplevel_heatmap(const Image& lod) {
    static const float kColours[8][3] = {{0, 0, 1},   {0, 1, 1},   {0, 1, 0}, {1, 1, 0},
                                         {1, 0.5, 0}, {1, 0, 0},   {1, 0, 1}, {1, 1, 1}};
    Image out(lod.width, lod.height, 3);
    for (size_t i = 0; i < lod.npixels(); ++i) {
        const float l = lod.pixels[i * size_t(lod.nchannels)];
        float* p = &out.pixels[3 * i];
        if (!(l >= 0)) {
            p[0] = p[1] = p[2] = 0;
            continue;
        }
        const float c = std::min(l, 7.0f);
        const int a = int(c), b = std::min(a + 1, 7);
        const float f = c - float(a);
        for (int k = 0; k < 3; ++k)
            p[k] = kColours[a][k] * (1 - f) + kColours[b][k] * f;
    }
    return out;
}

}  // namespace texkit
