#include "steer/thread_pool.hpp"

#include <algorithm>

namespace matrvo {

ThreadPool::ThreadPool(std::size_t threads) {
    const std::size_t extra = threads > 1 ? threads - 1 : 0;
    workers_.reserve(extra);
    for (std::size_t w = 0; w < extra; ++w)
        workers_.emplace_back([this, w] { worker_loop(w + 1); });
}

ThreadPool::~ThreadPool() {
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    // jthread joins on destruction.
}

void ThreadPool::run_chunks(std::size_t worker) {
    for (;;) {
        std::size_t begin;
        {
            std::lock_guard lock(mutex_);
            if (next_ >= n_) return;
            begin = next_;
            next_ = std::min(n_, next_ + grain_);
        }
        (*task_)(begin, std::min(n_, begin + grain_), worker);
    }
}

void ThreadPool::worker_loop(std::size_t worker) {
    std::size_t seen = 0;
    for (;;) {
        {
            std::unique_lock lock(mutex_);
            wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
            if (stop_) return;
            seen = generation_;
        }
        run_chunks(worker);
        {
            std::lock_guard lock(mutex_);
            --busy_;
        }
        done_.notify_one();
    }
}

void ThreadPool::parallel_for(std::size_t n, std::size_t grain, const Task& fn) {
    if (n == 0) return;
    grain = std::max<std::size_t>(grain, 1);
    if (workers_.empty() || n <= grain) {
        fn(0, n, 0);
        return;
    }
    {
        std::lock_guard lock(mutex_);
        task_ = &fn;
        n_ = n;
        grain_ = grain;
        next_ = 0;
        busy_ = workers_.size();
        ++generation_;
    }
    wake_.notify_all();
    run_chunks(0);
    std::unique_lock lock(mutex_);
    done_.wait(lock, [&] { return busy_ == 0; });
    task_ = nullptr;
}

}  // namespace matrvo
