// BC7's encoder: which modes and partitions each quality tries, and the
// Block each fit makes. Every try is a full fit whose exact squared error is
// compared; the block keeps the least (the first tried on a tie).
#include "texkit/gpu/bc7.h"

#include "bc7_internal.h"

#include <algorithm>
#include <cstdlib>
#include <utility>

namespace texkit::bc7 {
namespace {

// How hard each quality works: least-squares rounds, nearest-entry search,
// and the partitions each partitioned mode fits, best estimates first (0:
// the mode is not tried).
struct Plan {
    int iterations = 1;
    bool exhaustive = false, all_pbits = false;
    int mode1 = 0, mode3 = 0, mode2 = 0, mode0 = 0, mode7 = 0;
    bool mode4 = false;      // mode 4 (rotation 0, both index sets) for alpha
    bool rotations = false;  // modes 4 and 5 with every rotation
    int good_enough = 0;     // a squared error a texel under which no further mode is tried
    int three_above = 0;     // and over which the three-subset modes are tried
};

// Chosen by measures on photos: mode 6 takes most blocks, mode 1 most of
// the rest; trying every p-bit pair pays at quality 1 (+0.1 dB for a third
// more time), the exhaustive search for the nearest palette entry and the
// rotations of modes 4 and 5 (on opaque blocks) only at quality 2 (+0.1 dB
// each, for twice the time); modes 2 and 0 pay only on the blocks that two
// subsets leave far off.
Plan plan_for(int quality, bool opaque) {
    Plan p;
    if (quality <= 0) {
        p.mode1 = opaque ? 1 : 0;
        p.good_enough = 4;
    } else if (quality == 1) {
        p.iterations = 2;
        p.all_pbits = true;
        if (opaque)
            p.mode1 = 2, p.mode3 = 1, p.mode2 = 1, p.mode0 = 1;
        else
            p.mode7 = 2, p.mode4 = true;
        p.good_enough = 2;
        p.three_above = 30;
    } else {
        p.iterations = 4;
        p.exhaustive = p.all_pbits = true;
        if (opaque)
            p.mode1 = 8, p.mode3 = 6, p.mode2 = 6, p.mode0 = 4, p.mode7 = 2;
        else
            p.mode7 = 8;
        p.mode4 = p.rotations = true;
    }
    return p;
}

struct Encoder {
    Texels px;
    bool opaque = true;
    Plan plan;
    int best_error = kHugeError;
    Block best;

    Encoder(const uint8_t rgba[64], const Bc7Options& options) {
        static constexpr int kPerceptual[4] = {3, 6, 1, 3};
        for (int t = 0; t < 16; ++t)
            for (int c = 0; c < 4; ++c)
                px.v[t][c] = rgba[4 * t + c];
        for (int c = 0; c < 4; ++c)
            px.w[c] = options.perceptual ? kPerceptual[c] : 1;
        for (int t = 0; t < 16; ++t)
            opaque = opaque && rgba[4 * t + 3] == 255;
        plan = plan_for(options.quality, opaque);
    }

    void offer(const Block& b, int error) {
        if (error < best_error)
            best_error = error, best = b;
    }
    bool good_enough() const { return best_error <= 16 * plan.good_enough; }

    FitSpec spec_for(const ModeInfo& m) const {
        FitSpec s;
        s.channels = m.alpha_bits && !opaque ? 4 : 3;
        s.bits[0] = s.bits[1] = s.bits[2] = m.color_bits;
        s.bits[3] = m.alpha_bits;
        s.pbits = m.pbits;
        s.pbit_one = opaque && m.alpha_bits;
        s.index_bits = m.index_bits;
        s.iterations = plan.iterations;
        s.exhaustive = plan.exhaustive;
        s.all_pbits = plan.all_pbits;
        return s;
    }

    // Modes 0, 1, 2, 3, 6 and 7: one set of indices for all channels.
    void try_partitioned(int mode, int partition) {
        const ModeInfo& m = kModes[mode];
        const FitSpec spec = spec_for(m);
        const uint16_t* masks = m.subsets == 3 ? kMasks3.mask[partition] : kMasks2.mask[partition];
        Block b;
        b.mode = mode;
        b.partition = partition;
        int total = 0;
        for (int s = 0; s < m.subsets; ++s) {
            uint8_t members[16];
            int n = 0;
            for (int t = 0; t < 16; ++t)
                if (m.subsets == 1 || (masks[s] >> t) & 1)
                    members[n++] = uint8_t(t);
            const SubsetFit f = fit_subset(px, members, n, spec);
            total += f.error;
            if (total >= best_error)
                return;
            for (int e = 0; e < 2; ++e) {
                for (int c = 0; c < 4; ++c)
                    b.endpoint[s][e][c] = f.code[e][c];
                if (spec.pbit_one)
                    b.endpoint[s][e][3] = uint8_t((1 << m.alpha_bits) - 1);
                b.pbit[s][e] = f.pbit[e];
            }
            for (int i = 0; i < n; ++i)
                b.index[members[i]] = f.index[i];
        }
        fix_anchors(b);
        offer(b, total);
    }

    // Each subset's anchor index below half its range: else the subset's
    // endpoints swap and its indices turn round.
    static void fix_anchors(Block& b) {
        const ModeInfo& m = kModes[b.mode];
        const int top = (1 << m.index_bits) - 1;
        for (int s = 0; s < m.subsets; ++s) {
            if (b.index[anchor_of(m.subsets, b.partition, s)] <= top / 2)
                continue;
            std::swap(b.endpoint[s][0], b.endpoint[s][1]);
            std::swap(b.pbit[s][0], b.pbit[s][1]);
            for (int t = 0; t < 16; ++t)
                if (subset_of(m.subsets, b.partition, t) == s)
                    b.index[t] = uint8_t(top - b.index[t]);
        }
    }

    // Modes 4 and 5: colour and alpha apart, after channel rotation-1 and
    // alpha swap places (rotation > 0).
    void try_rotated(int mode, int rotation, int isb) {
        const ModeInfo& m = kModes[mode];
        Texels r = px;
        if (rotation) {
            for (int t = 0; t < 16; ++t)
                std::swap(r.v[t][rotation - 1], r.v[t][3]);
            std::swap(r.w[rotation - 1], r.w[3]);
        }
        uint8_t all[16];
        for (int t = 0; t < 16; ++t)
            all[t] = uint8_t(t);
        FitSpec cs;
        cs.channels = 3;
        cs.bits[0] = cs.bits[1] = cs.bits[2] = m.color_bits;
        cs.index_bits = isb ? m.index2_bits : m.index_bits;
        cs.iterations = plan.iterations;
        cs.exhaustive = plan.exhaustive;
        FitSpec as = cs;
        as.first = 3;
        as.channels = 1;
        as.bits[0] = m.alpha_bits;
        as.index_bits = isb ? m.index_bits : m.index2_bits;
        const SubsetFit fc = fit_subset(r, all, 16, cs);
        if (fc.error >= best_error)
            return;
        const SubsetFit fa = fit_subset(r, all, 16, as);
        Block b;
        b.mode = mode;
        b.rotation = rotation;
        b.isb = isb;
        for (int e = 0; e < 2; ++e) {
            for (int c = 0; c < 3; ++c)
                b.endpoint[0][e][c] = fc.code[e][c];
            b.endpoint[0][e][3] = fa.code[e][3];
        }
        uint8_t* color = isb ? b.index2 : b.index;
        uint8_t* alpha = isb ? b.index : b.index2;
        turn_round(b, 0, 3, fc.index, (1 << cs.index_bits) - 1, color);
        turn_round(b, 3, 4, fa.index, (1 << as.index_bits) - 1, alpha);
        offer(b, fc.error + fa.error);
    }

    // One set of modes 4 and 5's indices, with texel 0's below half its range
    // (else channels [from, to) swap endpoints).
    static void turn_round(Block& b, int from, int to, const uint8_t* index, int top, uint8_t* out) {
        const bool flip = index[0] > top / 2;
        for (int t = 0; t < 16; ++t)
            out[t] = uint8_t(flip ? top - index[t] : index[t]);
        if (flip)
            for (int c = from; c < to; ++c)
                std::swap(b.endpoint[0][0][c], b.endpoint[0][1][c]);
    }

    // A block of one colour, exactly: mode 5, each colour channel between two
    // 7-bit endpoints a third of the way, alpha in 8 bits.
    void solid() {
        Block b;
        b.mode = 5;
        for (int c = 0; c < 3; ++c) {
            const int v = px.v[0][c], q = (v * 127 + 127) / 255;
            int best_d = 1 << 30;
            for (int c0 = std::max(0, q - 2); c0 <= std::min(127, q + 2); ++c0)
                for (int c1 = std::max(0, q - 2); c1 <= std::min(127, q + 2); ++c1) {
                    const int d = std::abs(interpolate(expand(c0, 7), expand(c1, 7), kWeights2[1]) - v);
                    if (d < best_d)
                        best_d = d, b.endpoint[0][0][c] = uint8_t(c0), b.endpoint[0][1][c] = uint8_t(c1);
                }
        }
        b.endpoint[0][0][3] = b.endpoint[0][1][3] = uint8_t(px.v[0][3]);
        for (int t = 0; t < 16; ++t)
            b.index[t] = 1;
        best = b;
        best_error = 0;
    }

    bool is_solid() const {
        for (int t = 1; t < 16; ++t)
            for (int c = 0; c < 4; ++c)
                if (px.v[t][c] != px.v[0][c])
                    return false;
        return true;
    }

    void run();
    void run_opaque();
    void run_alpha();
    void partitioned(int mode, const PartitionEstimates& est, int count, int k);
};

void Encoder::partitioned(int mode, const PartitionEstimates& est, int count, int k) {
    if (k <= 0 || good_enough())
        return;
    int parts[64];
    best_partitions(est, count, kModes[mode].index_bits, k, parts);
    for (int i = 0; i < k; ++i)
        try_partitioned(mode, parts[i]);
}

void Encoder::run_opaque() {
    try_partitioned(6, 0);
    if (plan.rotations)
        for (int rot = 0; rot < 4; ++rot) {
            try_rotated(5, rot, 0);
            for (int isb = 0; isb < 2; ++isb)
                try_rotated(4, rot, isb);
        }
    if (good_enough())
        return;
    const PartitionEstimates two = estimate_partitions(px, 3, 2);
    partitioned(1, two, 64, plan.mode1);
    partitioned(3, two, 64, plan.mode3);
    partitioned(7, two, 64, plan.mode7);
    if (plan.mode2 + plan.mode0 == 0 || best_error <= 16 * plan.three_above)
        return;
    const PartitionEstimates three = estimate_partitions(px, 3, 3);
    partitioned(2, three, 64, plan.mode2);
    partitioned(0, three, 16, plan.mode0);
}

void Encoder::run_alpha() {
    try_partitioned(6, 0);
    try_rotated(5, 0, 0);
    if (plan.mode4)
        for (int isb = 0; isb < 2; ++isb)
            try_rotated(4, 0, isb);
    if (plan.rotations)
        for (int rot = 1; rot < 4; ++rot) {
            try_rotated(5, rot, 0);
            for (int isb = 0; isb < 2; ++isb)
                try_rotated(4, rot, isb);
        }
    if (plan.mode7 && !good_enough())
        partitioned(7, estimate_partitions(px, 4, 2), 64, plan.mode7);
}

void Encoder::run() {
    if (is_solid())
        return solid();
    if (opaque)
        run_opaque();
    else
        run_alpha();
}

}  // namespace
}  // namespace texkit::bc7

namespace texkit {

void encode_bc7_block(const uint8_t rgba[64], uint8_t out[16], const Bc7Options& options) {
    bc7::Encoder enc(rgba, options);
    enc.run();
    bc7::pack(enc.best, out);
}

}  // namespace texkit
