#pragma once
/// @file Numbers as G-code words: fixed notation (controllers read no exponents), rounded to a
/// number of decimals, trailing zeros dropped, never "-0".

#include <cmath>
#include <cstdio>
#include <string>

namespace sp::util {

/// `v` rounded to `decimals` decimals: "12.5000" → "12.5", "-0.00001" → "0". `keepPoint` keeps
/// the decimal point of a whole number ("3.", as Fanuc-style programs write coordinates);
/// otherwise it goes too ("3").
inline std::string fixedDecimals(double v, int decimals, bool keepPoint)
{
    const double scale = std::pow(10.0, decimals);
    double r = std::round(v * scale) / scale;
    if (r == 0.0)
        r = 0.0; // no "-0"
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, r);
    std::string s(buf);
    if (s.find('.') != std::string::npos) {
        while (s.back() == '0')
            s.pop_back();
        if (!keepPoint && s.back() == '.')
            s.pop_back();
    }
    return s;
}

} // namespace sp::util
