#include "texkit/imaging/cascade.h"
#include "texkit/core/parallel.h"

#include "texkit/core/error.h"


#include <algorithm>

namespace texkit {

// Level `level` made from the rows of level-1 as they arrive.
struct MipCascade::Stage {
    int level = 0;
    int in_w = 0, in_h = 0, out_w = 0, out_h = 0, nc = 0;
    AxisWeights wx, wy;
    std::vector<std::vector<int>> taps;     // output row -> distinct input rows it taps
    std::vector<std::vector<int>> readers;  // input row -> output rows that tap it
    std::vector<int> missing;               // output row -> tapped rows not yet here
    std::vector<int> users;                 // input row -> output rows not yet done
    std::vector<std::vector<float>> held;   // input rows that are here and still needed
    int done = 0;                           // output rows computed
    ChannelRange clamp;                     // the range every value is put back into

    Stage(int lvl, LevelSize in, LevelSize out, int nchannels, FilterKind f, WrapModes wrap)
        : level(lvl), in_w(in.width), in_h(in.height), out_w(out.width), out_h(out.height),
          nc(nchannels), wx(axis_weights(f, in.width, out.width, wrap.s)),
          wy(axis_weights(f, in.height, out.height, wrap.t)) {
        taps.resize(size_t(out_h));
        readers.resize(size_t(in_h));
        missing.resize(size_t(out_h));
        users.assign(size_t(in_h), 0);
        held.resize(size_t(in_h));
        for (int y = 0; y < out_h; ++y) {
            std::vector<int>& t = taps[size_t(y)];
            t.assign(wy.index.begin() + wy.offset[size_t(y)], wy.index.begin() + wy.offset[size_t(y) + 1]);
            std::sort(t.begin(), t.end());
            t.erase(std::unique(t.begin(), t.end()), t.end());
            missing[size_t(y)] = int(t.size());
            for (int i : t) {
                readers[size_t(i)].push_back(y);
                ++users[size_t(i)];
            }
        }
    }

    // Output rows whose last tap this input brings, ascending.
    std::vector<int> take(LevelRows& input) {
        std::vector<int> ready;
        for (size_t i = 0; i < input.ys.size(); ++i) {
            const int y = input.ys[i];
            if (users[size_t(y)] > 0)
                held[size_t(y)] = std::move(input.rows[i]);
            for (int r : readers[size_t(y)])
                if (--missing[size_t(r)] == 0)
                    ready.push_back(r);
        }
        std::sort(ready.begin(), ready.end());
        return ready;
    }

    // resample()'s arithmetic for one output row (filter_row()).
    void compute(int y, std::vector<float>& out, std::vector<float>& tmp) const {
        out.resize(size_t(out_w) * size_t(nc));
        filter_row(wx, wy, y, in_w, nc, [&](int i) { return held[size_t(i)].data(); }, out.data(), tmp);
        clamp_to_range(out.data(), out.size(), nc, clamp);
    }

    // Drops the input rows that no output row still needs.
    void release(const std::vector<int>& computed) {
        for (int y : computed)
            for (int i : taps[size_t(y)])
                if (--users[size_t(i)] == 0)
                    std::vector<float>().swap(held[size_t(i)]);
        done += int(computed.size());
    }
};

MipCascade::MipCascade(const std::vector<LevelSize>& sizes, int nchannels, FilterKind f,
                       WrapModes wrap, const ChannelRange& clamp, CascadeSink& sink, int threads)
    : sink_(sink), threads_(threads) {
    for (size_t k = 1; k < sizes.size(); ++k) {
        stages_.push_back(std::make_unique<Stage>(int(k), sizes[k - 1], sizes[k], nchannels, f, wrap));
        stages_.back()->clamp = clamp;
    }
}

MipCascade::~MipCascade() = default;

void MipCascade::push_level0(int y0, int y1, const float* rows) {
    TEXKIT_CHECK_EQ(y0, next_row_);
    next_row_ = y1;
    if (stages_.empty())
        return;
    const size_t row_values = size_t(stages_[0]->in_w) * size_t(stages_[0]->nc);
    LevelRows input;
    input.level = 0;
    input.width = stages_[0]->in_w;
    input.nchannels = stages_[0]->nc;
    for (int y = y0; y < y1; ++y) {
        input.ys.push_back(y);
        const float* r = rows + size_t(y - y0) * row_values;
        input.rows.emplace_back(r, r + row_values);
    }
    push(0, std::move(input));
}

void MipCascade::push(size_t s, LevelRows&& input) {
    Stage& st = *stages_[s];
    const std::vector<int> ready = st.take(input);
    if (ready.empty())
        return;
    LevelRows out;
    out.level = st.level;
    out.width = st.out_w;
    out.nchannels = st.nc;
    out.ys = ready;
    out.rows.resize(ready.size());
    texkit::parallel_for_chunked(
        int64_t(0), int64_t(ready.size()), 0,
        [&](int64_t i0, int64_t i1) {
            std::vector<float> tmp;
            for (int64_t i = i0; i < i1; ++i)
                st.compute(ready[size_t(i)], out.rows[size_t(i)], tmp);
        },
        parallel_options(threads_));
    st.release(ready);
    sink_.put_rows(out);
    if (s + 1 < stages_.size())
        push(s + 1, std::move(out));
}

void MipCascade::finish() const {
    TEXKIT_CHECK(stages_.empty() || next_row_ == stages_[0]->in_h);
    for (const auto& st : stages_)
        TEXKIT_CHECK_EQ(st->done, st->out_h);
}

}  // namespace texkit
