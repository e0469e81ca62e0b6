#include "core/util/parallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <new>
#include <thread>

using namespace sp::util;

// What a worker throws on another thread (memory running out in one file of a batch, say)
// reaches the caller once every thread is done, instead of ending the process.
TEST(Parallel, AWorkersExceptionReachesTheCallerAfterEveryThreadIsDone)
{
    std::atomic<int> started{0}, finished{0};
    const std::thread::id caller = std::this_thread::get_id();
    auto work = [&]() {
        ++started;
        if (std::this_thread::get_id() != caller)
            throw std::bad_alloc();
        ++finished;
    };
    EXPECT_THROW(runOnThreads(4, work), std::bad_alloc);
    EXPECT_EQ(started.load(), 4);
    EXPECT_EQ(finished.load(), 1) << "the caller's own share ran to its end";
    int calls = 0;
    EXPECT_NO_THROW(runOnThreads(1, [&]() { ++calls; }));
    EXPECT_EQ(calls, 1);
}
