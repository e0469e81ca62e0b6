#pragma once
/// @file The setpoint stream as CSV: `t,x,y,z,speed,ax,ay,az` (s, mm, mm/s, mm/s²), one row
/// per sampling period from t = 0 to the end.

#include "core/interpolation/interpolator.h"
#include "core/util/cancel.h"

#include <functional>
#include <string>
#include <string_view>

namespace sp::exporting {

/// Writes the CSV of the stream to `sink` in pieces of about 64 KB, as the stream is computed
/// (a long stream is never held whole). `sink` returns false to stop (a write failed); so does
/// `cancel`. Returns the stream's statistics and whether every row was given to the sink.
struct SetpointsWritten {
    interpolation::InterpolationStats stats;
    bool complete = false;
};
SetpointsWritten writeSetpointsCsv(const planning::Plan& plan, double period,
                                   const std::function<bool(std::string_view)>& sink,
                                   const util::CancelToken* cancel = nullptr);

/// The whole CSV as one string (small streams, tests).
std::string setpointsToCsv(const planning::Plan& plan, double period);

} // namespace sp::exporting
