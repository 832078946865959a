// A MIP pyramid as a cascade of bands: memory that does not grow with the
// image.
//
// Level 0 arrives as bands of rows, top to bottom. Stage k makes level k
// from level k-1: it keeps only the rows of level k-1 that its filter's taps
// still need, computes each row of level k as soon as all of its taps have
// arrived, hands it to the sink and to stage k+1, and drops an input row
// once every output row that taps it is done.
//
//   level 0 band ──► stage 1 ──► rows of level 1 ──► stage 2 ──► ...
//                       │                               │
//                       └──────► sink(1, rows)          └──► sink(2, rows)
//
// Rows need not come out top to bottom: with periodic wrap the first rows of
// level k tap the last rows of level k-1, so they wait for them (and the
// first rows of level k-1 are kept until the last rows of level k are done).
// The arithmetic is resample()'s (filter.h): the same taps summed in the same
// order, so every level is bit for bit the in-memory one.
#pragma once

#include "texkit/imaging/filter.h"
#include "texkit/imaging/mipmap.h"

#include <memory>
#include <vector>

namespace texkit {

// Rows of one level, in the order they were computed.
struct LevelRows {
    int level = 0;
    int width = 0, nchannels = 0;
    std::vector<int> ys;                   // row numbers, ascending
    std::vector<std::vector<float>> rows;  // rows[i] is row ys[i]
};

class CascadeSink {
public:
    virtual ~CascadeSink() = default;
    virtual void put_rows(const LevelRows& rows) = 0;
};

class MipCascade {
public:
    // sizes: every level, level 0 first (level_sizes()). The levels 1..n-1
    // are made with filter f and wrap modes wrap, each from the one before,
    // and clamped to clamp (image.h; empty: not clamped).
    MipCascade(const std::vector<LevelSize>& sizes, int nchannels, FilterKind f, WrapModes wrap,
               const ChannelRange& clamp, CascadeSink& sink, int threads = 0);
    ~MipCascade();
    // Rows [y0, y1) of level 0, linear premultiplied floats one row after
    // another, in order, each band after the one before.
    void push_level0(int y0, int y1, const float* rows);
    // Checks that every row of every level came out.
    void finish() const;

private:
    struct Stage;
    std::vector<std::unique_ptr<Stage>> stages_;
    CascadeSink& sink_;
    int threads_;
    int next_row_ = 0;
    void push(size_t stage, LevelRows&& input);
};

}  // namespace texkit
