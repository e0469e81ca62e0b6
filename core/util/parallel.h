#pragma once
/// @file Runs one worker function on several threads (the calling thread is one of them).

#include <algorithm>
#include <cstddef>
#include <thread>
#include <vector>

namespace sp::util {

/// Threads to use for `items` independent items: `requested` (0 = every core), at most one per
/// item, at least one.
inline unsigned threadCount(unsigned requested, std::size_t items)
{
    const unsigned cores = requested > 0 ? requested : std::max(1u, std::thread::hardware_concurrency());
    return static_cast<unsigned>(std::max<std::size_t>(1, std::min<std::size_t>(cores, items)));
}

/// Calls `work` on `threads` threads at once and returns when every call has returned. `work`
/// takes its items itself (an atomic counter), so the split follows the items' real cost.
template <class Work>
void runOnThreads(unsigned threads, Work&& work)
{
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t)
        pool.emplace_back([&work]() { work(); });
    work();
    for (auto& t : pool)
        t.join();
}

} // namespace sp::util
