// texkit's parallel loops, on a thread pool of texkit's own (threadpool.cpp).
//
// A loop is split into tasks (single items, or chunks of items); the
// calling thread takes tasks too, and up to threads - 1 of the pool's
// workers help (threads 0: every core). A loop called from inside a task
// runs the same way, so nested loops never wait for a worker that is busy.
// The pool starts its threads on the first loop that can use them, never
// at start-up.
//
// The first exception of any task is kept, the tasks not yet started are
// skipped, and it is rethrown on the calling thread when the loop is over:
// a std::bad_alloc under `ulimit -v` gives an error, never a file with part
// of the work undone.
#pragma once

#include <atomic>
#include <cstdint>
#include <exception>
#include <functional>
#include <future>
#include <mutex>

namespace texkit {

// How many threads a loop may use, the caller's included (0: every core).
struct ParallelOptions {
    int threads = 0;
};

inline ParallelOptions parallel_options(int threads) { return ParallelOptions{threads}; }

// The number of hardware threads (at least 1): what threads = 0 means.
int hardware_threads();
// threads, or hardware_threads() for 0.
inline int resolve_threads(int threads) { return threads > 0 ? threads : hardware_threads(); }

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

// task(i) for every i in [begin, end).
void parallel_for(int64_t begin, int64_t end, const std::function<void(int64_t)>& task,
                  ParallelOptions opt = {});

// task(b, e) for consecutive ranges of chunksize items covering [begin, end)
// (chunksize 0: a few ranges a thread).
void parallel_for_chunked(int64_t begin, int64_t end, int64_t chunksize,
                          const std::function<void(int64_t, int64_t)>& task,
                          ParallelOptions opt = {});

// One task for the pool's workers, for a pipeline that overlaps its stages
// (exrwrite.cpp): the future is ready when it has run; help_pool() runs a
// queued task on the calling thread, false when none is queued.
std::future<void> run_async(std::function<void()> task);
bool help_pool();

}  // namespace texkit
