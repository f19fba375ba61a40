// ThreadPool::parallel_for: every index of [0, n) is visited exactly once, by chunks of at most
// `grain` items, each worker index used by one chunk at a time; results do not depend on the
// thread count; one pool serves thousands of calls of any size.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include "steer/thread_pool.hpp"

namespace matrvo {
namespace {

// Visits [0, n) on `pool` and checks every chunk; returns the visit count of each index.
std::vector<int> visit(ThreadPool& pool, std::size_t n, std::size_t grain) {
    std::vector<std::atomic<int>> count(n);
    // in_use[w]: a chunk of worker w is running (two at once would share its scratch buffers).
    std::vector<std::atomic<bool>> in_use(pool.size());
    std::atomic<int> bad_chunks{0}, shared_worker{0};
    const bool split = pool.size() > 1 && n > grain;  // otherwise one call covers [0, n)
    pool.parallel_for(n, grain, [&](std::size_t b, std::size_t e, std::size_t w) {
        if (w >= pool.size()) {
            ++bad_chunks;
            return;
        }
        if (in_use[w].exchange(true)) ++shared_worker;
        if (!(b < e && e <= n) || (split && e - b > std::max<std::size_t>(grain, 1))) ++bad_chunks;
        for (std::size_t i = b; i < e && i < n; ++i) ++count[i];
        in_use[w] = false;
    });
    EXPECT_EQ(bad_chunks.load(), 0) << "n " << n << " grain " << grain;
    EXPECT_EQ(shared_worker.load(), 0) << "n " << n << " grain " << grain;
    std::vector<int> out(n);
    for (std::size_t i = 0; i < n; ++i) out[i] = count[i].load();
    return out;
}

TEST(ThreadPool, SizeCountsTheCaller) {
    EXPECT_EQ(ThreadPool(0).size(), 1u);
    EXPECT_EQ(ThreadPool(1).size(), 1u);
    EXPECT_EQ(ThreadPool(3).size(), 3u);
}

TEST(ThreadPool, EveryIndexExactlyOnce) {
    // Sizes around the grain and the thread count, 0 and 1 included.
    const std::size_t sizes[] = {0, 1, 2, 3, 4, 5, 7, 8, 9, 63, 64, 65, 127, 128, 129, 1000, 4097};
    for (std::size_t threads : {1u, 2u, 3u, 4u, 8u}) {
        ThreadPool pool(threads);
        for (std::size_t grain : {0u, 1u, 3u, 64u, 1000u})
            for (std::size_t n : sizes) {
                const std::vector<int> c = visit(pool, n, grain);
                for (std::size_t i = 0; i < n; ++i)
                    ASSERT_EQ(c[i], 1) << "threads " << threads << " grain " << grain << " n " << n
                                       << " index " << i;
            }
    }
}

TEST(ThreadPool, NoCallForAnEmptyRange) {
    ThreadPool pool(4);
    int calls = 0;
    pool.parallel_for(0, 1, [&](std::size_t, std::size_t, std::size_t) { ++calls; });
    EXPECT_EQ(calls, 0);
}

// Per-index results written by whichever thread, and per-worker partial sums (integers, so any
// split gives the same total): the same for 1, 2, 3 and 7 threads.
TEST(ThreadPool, ResultsIndependentOfThreadCount) {
    constexpr std::size_t n = 10007;
    auto run = [&](std::size_t threads) {
        ThreadPool pool(threads);
        std::vector<std::uint64_t> value(n, 0);
        std::vector<std::uint64_t> partial(pool.size(), 0);
        pool.parallel_for(n, 16, [&](std::size_t b, std::size_t e, std::size_t w) {
            for (std::size_t i = b; i < e; ++i) {
                std::uint64_t x = i * 0x9e3779b97f4a7c15ull;  // a mixing function of i alone
                x ^= x >> 31;
                value[i] = x;
                partial[w] += x % 1000;
            }
        });
        std::uint64_t total = 0;
        for (std::uint64_t p : partial) total += p;
        return std::make_pair(value, total);
    };
    const auto one = run(1);
    std::uint64_t want = 0;
    for (std::size_t i = 0; i < n; ++i) want += one.first[i] % 1000;
    EXPECT_EQ(one.second, want);
    for (std::size_t threads : {2u, 3u, 7u}) {
        const auto other = run(threads);
        EXPECT_EQ(other.first, one.first) << threads << " threads";
        EXPECT_EQ(other.second, one.second) << threads << " threads";
    }
}

// One pool, many jobs back to back (the simulation calls it every step): sizes cycle through
// small and large, and each job sees only its own range.
TEST(ThreadPool, ReusedForThousandsOfCalls) {
    ThreadPool pool(3);
    std::vector<std::atomic<int>> count(700);
    for (int call = 0; call < 3000; ++call) {
        const std::size_t n = static_cast<std::size_t>((call * 37) % 700);
        for (std::size_t i = 0; i < n; ++i) count[i] = 0;
        std::atomic<int> outside{0};
        pool.parallel_for(n, 1 + static_cast<std::size_t>(call % 5),
                          [&](std::size_t b, std::size_t e, std::size_t) {
                              if (e > n) ++outside;
                              for (std::size_t i = b; i < e && i < n; ++i) ++count[i];
                          });
        ASSERT_EQ(outside.load(), 0) << "call " << call;
        for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(count[i].load(), 1) << "call " << call;
    }
}

// Pools created and destroyed in a row, some never used: no hang, no lost worker.
TEST(ThreadPool, CreateUseDestroy) {
    for (int k = 0; k < 50; ++k) {
        auto pool = std::make_unique<ThreadPool>(1 + k % 4);
        if (k % 3 == 0) continue;  // destroyed without a job
        const std::vector<int> c = visit(*pool, 100 + static_cast<std::size_t>(k), 7);
        for (int v : c) ASSERT_EQ(v, 1);
    }
}

}  // namespace
}  // namespace matrvo
