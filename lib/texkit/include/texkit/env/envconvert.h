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

#include "texkit/env/envsample.h"
#include "texkit/core/rows.h"

#include <Imath/ImathVec.h>

#include <atomic>
#include <functional>
#include <map>
#include <mutex>

namespace texkit {

class DirectionFilter;  // prefilter.h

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

// "0,0,-1" or "0,0,-1:0,1,0" (spheremap --view, a sphere map's texkit:view)
// -> a ViewFrame. Throws UsageError("--view").
ViewFrame parse_view(const std::string& spec);

struct EnvConvertOptions {
    EnvLayout layout = EnvLayout::Sphere;
    int size = 512;      // sphere: size x size; lat-long: 2 size x size; cube: size x 6 size
    ViewFrame view;      // sphere maps only
    int samples = 2;     // n: n x n sub-texel samples per texel
    // A prefiltered map (prefilter.h): each texel is the filter's value at
    // its centre direction (the lobe is wider than the texel), not n x n
    // footprint lookups. Not owned; nullptr for the mirror's map.
    const DirectionFilter* filter = nullptr;
    int threads = 0;
    // Called now and then with the rows done so far (from worker threads,
    // one call at a time).
    std::function<void(int done, int rows)> progress;
};

// The output image: the environment's channels, plus alpha for sphere maps.
// Deterministic: every texel is a pure function of its position.
Image render_environment(const EnvironmentMap& env, const EnvConvertOptions& opts);
// The same image through opts.filter alone (a prefiltered level needs no
// lookups of the environment's own).
Image render_filtered(const EnvConvertOptions& opts);

// Rows [y0, y1) of that image into pixels (y1 - y0 rows); rows_done counts
// the rows rendered, for opts.progress.
void render_environment_rows(const EnvironmentMap& env, const EnvConvertOptions& opts, int y0,
                             int y1, float* pixels, std::atomic<int>* rows_done);

// The same image as rows (rows.h) rendered a band at a time when a writer
// first asks for one of them, and dropped once the writer is past the band
// (done_before): a streamed output holds a band or two, never the image.
// The same texels as render_environment(). row() renders on OpenImageIO's
// pool while it holds the band cache: ask it from one thread at a time,
// never from inside a parallel loop (a float writer's band copy is fine;
// integer codes made in parallel are not).
class EnvironmentRows final : public RowSource {
public:
    EnvironmentRows(const EnvironmentMap& env, const EnvConvertOptions& opts, int band_rows = 64);
    int width() const override { return shape_.width; }
    int height() const override { return shape_.height; }
    int nchannels() const override { return shape_.nchannels; }
    int alpha_channel() const override { return shape_.alpha_channel; }
    const std::vector<std::string>& channelnames() const override { return shape_.channelnames; }
    const float* row(int y, std::vector<float>& scratch) const override;
    void done_before(int y, Consumer who) const override;
    void prepare(int y0, int y1) const override;

private:
    const EnvironmentMap& env_;
    EnvConvertOptions opts_;
    Image shape_;  // no pixels: the size and channels
    int band_rows_;
    mutable std::mutex mutex_;
    mutable std::map<int, std::vector<float>> bands_;
    mutable std::atomic<int> rows_done_{0};
};

}  // namespace texkit
