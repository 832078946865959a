// The thread pool behind parallel.h: workers that take tasks from the loops
// in flight, newest first, and single tasks from run_async().
#include "texkit/core/parallel.h"

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <memory>
#include <thread>
#include <vector>

namespace texkit {

int hardware_threads() {
    static const int n = std::max(1, int(std::thread::hardware_concurrency()));
    return n;
}

namespace {

// One loop: ntasks tasks, taken by index; at most `helpers` workers join it.
struct Loop {
    const std::function<void(int64_t)>* task = nullptr;
    int64_t ntasks = 0;
    std::atomic<int64_t> next{0};
    std::atomic<int64_t> done{0};
    int helpers = 0;   // workers still allowed to join (guarded by the pool's mutex)
    int inside = 0;    // workers in work() (guarded by mutex)
    std::mutex mutex;
    std::condition_variable finished;

    // Takes and runs tasks until none is left; true if this thread ran the last.
    void work() {
        for (int64_t i; (i = next.fetch_add(1)) < ntasks;) {
            (*task)(i);
            if (done.fetch_add(1) + 1 == ntasks) {
                std::lock_guard<std::mutex> lock(mutex);
                finished.notify_all();
            }
        }
    }
    bool exhausted() const { return next.load() >= ntasks; }
    // A worker's turn: the loop lives until every worker that joined has left.
    void help() {
        work();
        std::lock_guard<std::mutex> lock(mutex);
        --inside;
        finished.notify_all();
    }
};

class Pool {
public:
    static Pool& instance() {
        static Pool* pool = new Pool;  // never destroyed: workers may outlive main's statics
        return *pool;
    }

    void run(Loop& loop, int threads) {
        loop.helpers = std::min<int64_t>(threads - 1, loop.ntasks - 1);
        const bool shared = loop.helpers > 0;
        if (shared) {
            std::unique_lock<std::mutex> lock(mutex_);
            grow(loop.helpers, lock);
            loops_.push_back(&loop);
            wake_.notify_all();
        }
        loop.work();
        if (shared) {
            std::lock_guard<std::mutex> lock(mutex_);
            loops_.erase(std::remove(loops_.begin(), loops_.end(), &loop), loops_.end());
        }
        std::unique_lock<std::mutex> lock(loop.mutex);
        loop.finished.wait(lock, [&] { return loop.done.load() == loop.ntasks && loop.inside == 0; });
    }

    std::future<void> push(std::function<void()> task) {
        auto job = std::make_shared<std::packaged_task<void()>>(std::move(task));
        std::future<void> f = job->get_future();
        std::unique_lock<std::mutex> lock(mutex_);
        grow(1, lock);
        singles_.push_back([job] { (*job)(); });
        wake_.notify_one();
        return f;
    }

    bool run_one() {
        std::function<void()> job;
        {
            std::lock_guard<std::mutex> lock(mutex_);
            if (singles_.empty())
                return false;
            job = std::move(singles_.front());
            singles_.pop_front();
        }
        job();
        return true;
    }

private:
    // Enough workers for `want` helpers (called with mutex_ held). It returns
    // once each new worker is running: a process that exits right after its
    // first loop then never ends while a thread is still being born (the leak
    // checker reports the half-made thread's attributes as leaked).
    void grow(int want, std::unique_lock<std::mutex>& lock) {
        want = std::min(want, 255);
        if (int(workers_.size()) >= want)
            return;
        while (int(workers_.size()) < want)
            workers_.emplace_back([this] { serve(); }).detach();
        started_.wait(lock, [&] { return running_ == workers_.size(); });
    }

    void serve() {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            ++running_;
        }
        started_.notify_all();
        for (;;) {
            Loop* loop = nullptr;
            std::function<void()> single;
            {
                std::unique_lock<std::mutex> lock(mutex_);
                wake_.wait(lock, [&] { return pick(loop) || !singles_.empty(); });
                if (!loop) {
                    single = std::move(singles_.front());
                    singles_.pop_front();
                }
            }
            if (loop)
                loop->help();
            else
                single();
        }
    }

    // The newest loop with tasks left and room for a helper (mutex_ held).
    bool pick(Loop*& out) {
        for (auto it = loops_.rbegin(); it != loops_.rend(); ++it) {
            Loop* l = *it;
            if (l->helpers > 0 && !l->exhausted()) {
                --l->helpers;
                std::lock_guard<std::mutex> lock(l->mutex);
                ++l->inside;
                out = l;
                return true;
            }
        }
        return false;
    }

    std::mutex mutex_;
    std::condition_variable wake_;
    std::condition_variable started_;
    size_t running_ = 0;  // workers that have entered serve()
    std::vector<std::thread> workers_;
    std::vector<Loop*> loops_;
    std::deque<std::function<void()>> singles_;
};

void run_tasks(int64_t ntasks, int threads, const std::function<void(int64_t)>& task) {
    if (ntasks <= 0)
        return;
    threads = resolve_threads(threads);
    if (threads == 1 || ntasks == 1) {
        for (int64_t i = 0; i < ntasks; ++i)
            task(i);
        return;
    }
    Loop loop;
    loop.task = &task;
    loop.ntasks = ntasks;
    Pool::instance().run(loop, threads);
}

}  // namespace

void parallel_for(int64_t begin, int64_t end, const std::function<void(int64_t)>& task,
                  ParallelOptions opt) {
    FirstException first;
    run_tasks(end - begin, opt.threads, [&](int64_t i) { first.run([&] { task(begin + i); }); });
    first.rethrow();
}

void parallel_for_chunked(int64_t begin, int64_t end, int64_t chunksize,
                          const std::function<void(int64_t, int64_t)>& task, ParallelOptions opt) {
    const int64_t n = end - begin;
    if (n <= 0)
        return;
    if (chunksize <= 0)
        chunksize = std::max<int64_t>(1, n / (4 * int64_t(resolve_threads(opt.threads))));
    const int64_t nchunks = (n + chunksize - 1) / chunksize;
    FirstException first;
    run_tasks(nchunks, opt.threads, [&](int64_t c) {
        const int64_t b = begin + c * chunksize;
        first.run([&] { task(b, std::min(end, b + chunksize)); });
    });
    first.rethrow();
}

std::future<void> run_async(std::function<void()> task) { return Pool::instance().push(std::move(task)); }

bool help_pool() { return Pool::instance().run_one(); }

}  // namespace texkit
