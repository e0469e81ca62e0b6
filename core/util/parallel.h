#pragma once
/// @file Runs one worker function on several threads (the calling thread is one of them).

#include <algorithm>
#include <cstddef>
#include <exception>
#include <mutex>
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
/// An exception thrown by `work` on any thread (std::bad_alloc, say) is thrown again here,
/// once every thread has returned: the first one, the others dropped.
template <class Work>
void runOnThreads(unsigned threads, Work&& work)
{
    std::exception_ptr failure;
    std::mutex failureMutex;
    auto guarded = [&]() {
        try {
            work();
        } catch (...) {
            std::lock_guard<std::mutex> lock(failureMutex);
            if (!failure)
                failure = std::current_exception();
        }
    };
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t)
        pool.emplace_back(guarded);
    guarded();
    for (auto& t : pool)
        t.join();
    if (failure)
        std::rethrow_exception(failure);
}

} // namespace sp::util
