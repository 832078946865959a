// texkit's parallel loops: OpenImageIO's, with the options and the
// exceptions texkit needs.
//
// OpenImageIO's paropt(n) runs a loop of fewer than 1024 items (its default
// minitems) as one task, on one thread. texkit's loops are over rows, tiles
// and bands, each of them already worth a task of its own: a band of 128
// tiles must be spread over every core. parallel_options() keeps the thread
// count and takes the minimum task size down to one item.
//
// OpenImageIO 2.4's parallel_for drops an exception thrown on one of its
// worker threads (its task_set waits for the futures but never get()s them):
// the loop would end as if it had succeeded, with part of the work undone,
// and a std::bad_alloc under `ulimit -v` would give a wrong file instead of
// an error. texkit::parallel_for and texkit::parallel_for_chunked keep the
// first exception of any task, skip the tasks not yet started, and rethrow it
// on the calling thread when the loop is over. Call them qualified
// (texkit::parallel_for), so that argument-dependent lookup does not find
// OpenImageIO's.
#pragma once

#include <OpenImageIO/parallel.h>

#include <atomic>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>

namespace texkit {

inline OIIO::paropt parallel_options(int threads) {
    return OIIO::paropt(threads, OIIO::paropt::SplitDir::Y, 1);
}

// The first exception that the tasks of one loop threw.
class FirstException {
public:
    template <class F>
    void run(F&& task) {
        if (failed_.load(std::memory_order_relaxed))
            return;
        try {
            task();
        } catch (...) {
            std::lock_guard<std::mutex> lock(mutex_);
            if (!first_)
                first_ = std::current_exception();
            failed_.store(true);
        }
    }
    void rethrow() {
        if (first_)
            std::rethrow_exception(first_);
    }

private:
    std::atomic<bool> failed_{false};
    std::mutex mutex_;
    std::exception_ptr first_;
};

inline void parallel_for(int64_t begin, int64_t end, const std::function<void(int64_t)>& task,
                         OIIO::paropt opt = OIIO::paropt(0)) {
    FirstException first;
    OIIO::parallel_for(begin, end, [&](int64_t i) { first.run([&] { task(i); }); }, opt);
    first.rethrow();
}

inline void parallel_for_chunked(int64_t begin, int64_t end, int64_t chunksize,
                                 const std::function<void(int64_t, int64_t)>& task,
                                 OIIO::paropt opt = OIIO::paropt(0)) {
    FirstException first;
    OIIO::parallel_for_chunked(
        begin, end, chunksize, [&](int64_t b, int64_t e) { first.run([&] { task(b, e); }); }, opt);
    first.rethrow();
}

}  // namespace texkit
