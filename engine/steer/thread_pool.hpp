#pragma once
// A small fork-join pool for the steering step. parallel_for splits [0, n) into chunks taken by
// the calling thread and the workers; each call of fn gets (begin, end, worker) where worker in
// [0, size()) selects that thread's scratch buffers. Work is per agent and reads only shared
// immutable state, so results do not depend on how the range was split.
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace matrvo {

class ThreadPool {
  public:
    using Task = std::function<void(std::size_t begin, std::size_t end, std::size_t worker)>;

    explicit ThreadPool(std::size_t threads = 1);  // threads counts the caller; >= 1
    ~ThreadPool();
    ThreadPool(const ThreadPool&) = delete;
    ThreadPool& operator=(const ThreadPool&) = delete;

    std::size_t size() const { return workers_.size() + 1; }
    // Runs fn over [0, n) in chunks of about `grain` items; returns when all are done.
    void parallel_for(std::size_t n, std::size_t grain, const Task& fn);

  private:
    void worker_loop(std::size_t worker);
    void run_chunks(std::size_t worker);

    std::vector<std::jthread> workers_;
    std::mutex mutex_;
    std::condition_variable wake_, done_;
    const Task* task_ = nullptr;
    std::size_t n_ = 0, grain_ = 1;
    std::size_t next_ = 0;        // next chunk start (under mutex_)
    std::size_t busy_ = 0;        // workers still inside the current job
    std::size_t generation_ = 0;  // incremented per job
    bool stop_ = false;
};

}  // namespace matrvo
