// The options of texkit's parallel loops.
//
// OpenImageIO's paropt(n) runs a loop of fewer than 1024 items (its default
// minitems) as one task, on one thread. texkit's loops are over rows, tiles
// and bands, each of them already worth a task of its own: a band of 128
// tiles must be spread over every core. parallel_options() keeps the thread
// count and takes the minimum task size down to one item.
#pragma once

#include <OpenImageIO/parallel.h>

namespace texkit {

inline OIIO::paropt parallel_options(int threads) {
    return OIIO::paropt(threads, OIIO::paropt::SplitDir::Y, 1);
}

}  // namespace texkit
