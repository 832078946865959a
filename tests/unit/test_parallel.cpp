#include "texkit/core/parallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <new>
#include <stdexcept>
#include <thread>

// OpenImageIO 2.4's own loops drop an exception thrown on a worker thread;
// texkit's rethrow it on the caller, whichever thread threw.
namespace {

const std::thread::id kCaller = std::this_thread::get_id();

template <class Loop>
void expect_worker_exception_rethrown(Loop&& loop) {
    std::atomic<int> on_workers{0};
    bool caught = false;
    try {
        loop([&] {
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
            if (std::this_thread::get_id() != kCaller && on_workers++ == 0)
                throw std::bad_alloc();
        });
    } catch (const std::bad_alloc&) {
        caught = true;
    }
    ASSERT_GT(on_workers.load(), 0) << "no task ran on a worker thread: nothing was tested";
    EXPECT_TRUE(caught) << "a worker's std::bad_alloc was dropped";
}

}  // namespace

TEST(Parallel, ForRethrowsAWorkersException) {
    expect_worker_exception_rethrown([](const auto& task) {
        texkit::parallel_for(0, 200, [&](int64_t) { task(); }, texkit::parallel_options(2));
    });
}

TEST(Parallel, ForChunkedRethrowsAWorkersException) {
    expect_worker_exception_rethrown([](const auto& task) {
        texkit::parallel_for_chunked(0, 200, 1, [&](int64_t, int64_t) { task(); }, texkit::parallel_options(2));
    });
}

TEST(Parallel, TheFirstExceptionIsKeptAndTheRestSkipped) {
    std::atomic<int> ran{0};
    try {
        texkit::parallel_for(
            0, 1000,
            [&](int64_t i) {
                ++ran;
                if (i == 0)
                    throw std::runtime_error("first");
                std::this_thread::sleep_for(std::chrono::milliseconds(1));
            },
            texkit::parallel_options(1));
        FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
        EXPECT_STREQ(e.what(), "first");
    }
    EXPECT_LT(ran.load(), 1000) << "the tasks after the failure were not skipped";
}

TEST(Parallel, NoExceptionRunsEveryTask) {
    std::atomic<int64_t> sum{0};
    texkit::parallel_for_chunked(0, 1000, 7, [&](int64_t b, int64_t e) {
        for (int64_t i = b; i < e; ++i)
            sum += i;
    }, texkit::parallel_options(2));
    EXPECT_EQ(sum.load(), 999 * 1000 / 2);
}
