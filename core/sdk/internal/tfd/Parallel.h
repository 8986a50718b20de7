#pragma once
// Splitting a loop over the cores: the one helper the core's slab-parallel algorithms share.
// (The CPU renderer hands out rows dynamically instead, since rays cost unevenly.)

#include <algorithm>
#include <thread>
#include <vector>

// Hot kernels are compiled for AVX2 as well as the baseline and chosen at load time, so packages
// stay portable and machines that have wide vectors use them.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__SANITIZE_ADDRESS__)
#define TFD_WIDE __attribute__((target_clones("avx2", "default")))
// Also AVX-512, for the few kernels measured faster with it (twice the registers, mask compares).
#define TFD_WIDE512 __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define TFD_WIDE
#define TFD_WIDE512
#endif

namespace tfd::detail {

inline int threadCount(int requested = 0) { return requested > 0 ? requested : int(std::clamp(std::thread::hardware_concurrency(), 1u, 64u)); }

// Calls fn(begin, end) on `threads` contiguous, equal parts of [0, n), the first on this thread.
template <class F>
void parallelFor(int n, int threads, F&& fn) {
    threads = std::clamp(threads, 1, std::max(1, n));
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back([&, t] { fn(n * t / threads, n * (t + 1) / threads); });
    fn(0, n / threads);
    for (auto& th : pool) th.join();
}

}  // namespace tfd::detail
