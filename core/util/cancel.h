#pragma once
/// @file Cooperative cancellation and progress reporting for long core loops.

#include <atomic>
#include <functional>
#include <string_view>

namespace sp::util {

/// Set from any thread; core polls it inside its loops. An atomic, never a plain bool.
class CancelToken {
public:
    void cancel() { m_cancelled.store(true, std::memory_order_relaxed); }
    bool cancelled() const { return m_cancelled.load(std::memory_order_relaxed); }

private:
    std::atomic<bool> m_cancelled{false};
};

/// Receives (stage, fraction in [0, 1]). Called from the working thread; keep it cheap. Core
/// throttles its calls (about every 1% of the work), so the sink need not.
using ProgressSink = std::function<void(std::string_view stage, double fraction)>;

/// Helper that forwards progress at most every `step` of the fraction.
class ProgressThrottle {
public:
    ProgressThrottle(const ProgressSink* sink, std::string_view stage, double step = 0.01)
        : m_sink(sink), m_stage(stage), m_step(step) {}
    void report(double fraction)
    {
        if (m_sink == nullptr || !*m_sink)
            return;
        if (fraction >= m_next || fraction >= 1.0) {
            (*m_sink)(m_stage, fraction > 1.0 ? 1.0 : fraction);
            m_next = fraction + m_step;
        }
    }

private:
    const ProgressSink* m_sink;
    std::string_view m_stage;
    double m_step;
    double m_next = 0.0;
};

} // namespace sp::util
