#include "exrpixels.h"

#include <Imath/half.h>

#include <algorithm>
#include <cstring>

namespace texkit {

bool make_exr_layout(const ImageSpec& s, int chbegin, int chend, TypeDesc format, ExrLayout& L) {
    std::vector<size_t> offset;
    for (int c = 0; c < s.nchannels; ++c) {
        offset.push_back(L.from_pixel);
        L.from_pixel += s.channelformat(c).size();
    }
    L.from_offset.assign(offset.begin() + chbegin, offset.begin() + chend);
    L.copy = L.halves = chbegin == 0 && chend == s.nchannels;
    for (int c = chbegin; c < chend; ++c) {
        const TypeDesc from = s.channelformat(c), to = format.is_unknown() ? from : format;
        if (from != to && !(to == TypeFloat && (from == TypeHalf || from == TypeUInt)))
            return false;
        L.from.push_back(from);
        L.to.push_back(to);
        L.to_offset.push_back(L.to_pixel);
        L.to_pixel += to.size();
        L.copy &= from == to;
        L.halves &= from == TypeHalf && to == TypeFloat;
    }
    return true;
}

namespace {

template <class T>
void copy_values(const unsigned char* s, size_t ss, unsigned char* d, size_t ds, int n) {
    for (int i = 0; i < n; ++i, s += ss, d += ds)
        std::memcpy(d, s, sizeof(T));
}

// n values of one channel, strided, converted as convert_values() does.
void convert_channel(TypeDesc from, const unsigned char* s, size_t ss, TypeDesc to, unsigned char* d, size_t ds,
                     int n) {
    if (from == to) {
        if (from.size() == 2)
            copy_values<uint16_t>(s, ss, d, ds, n);
        else
            copy_values<uint32_t>(s, ss, d, ds, n);
        return;
    }
    for (int i = 0; i < n; ++i, s += ss, d += ds) {
        float f;
        if (from == TypeHalf) {
            Imath::half h;
            std::memcpy(&h, s, 2);
            f = float(h);
        } else {
            uint32_t u;
            std::memcpy(&u, s, 4);
            f = float(u) * (1.0f / 4294967295.0f);
        }
        std::memcpy(d, &f, 4);
    }
}

}  // namespace

void put_exr_block(const ExrBlock& b, const ExrLayout& L, int r0, int r1, int width, unsigned char* dst) {
    for (int y = std::max(b.y, r0); y < std::min(b.y + b.h, r1); ++y) {
        const unsigned char* s = b.pixels + size_t(y - b.y) * size_t(b.w) * L.from_pixel;
        unsigned char* d = dst + (size_t(y - r0) * size_t(width) + size_t(b.x)) * L.to_pixel;
        if (L.copy) {
            std::memcpy(d, s, size_t(b.w) * L.from_pixel);
            continue;
        }
        if (L.halves) {  // the common case, a contiguous run
            const size_t n = size_t(b.w) * L.from.size();
            for (size_t i = 0; i < n; ++i) {
                Imath::half h;
                std::memcpy(&h, s + 2 * i, 2);
                const float f = float(h);
                std::memcpy(d + 4 * i, &f, 4);
            }
            continue;
        }
        for (size_t c = 0; c < L.from.size(); ++c)
            convert_channel(L.from[c], s + L.from_offset[c], L.from_pixel, L.to[c], d + L.to_offset[c], L.to_pixel,
                            b.w);
    }
}

}  // namespace texkit
