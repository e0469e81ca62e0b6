#pragma once
/// @file The setpoint stream as CSV: `t,x,y,z,speed,ax,ay,az` (s, mm, mm/s, mm/s²), one row
/// per sampling period from t = 0 to the end.

#include "core/planning/planner.h"

#include <string>

namespace sp::exporting {

std::string setpointsToCsv(const planning::Plan& plan, double period);

} // namespace sp::exporting
