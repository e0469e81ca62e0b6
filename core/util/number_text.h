#pragma once
/// @file Numbers as G-code words: fixed notation (controllers read no exponents), rounded to a
/// number of decimals, trailing zeros dropped, never "-0".

#include <cmath>
#include <cstdio>
#include <string>

namespace sp::util {

/// 10^d, exact: a table for the decimals written (0 to 9, --precision's range), where std::pow
/// would be called for every number of an export.
inline double powerOfTen(int d)
{
    static constexpr double kPow10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9};
    return d >= 0 && d <= 9 ? kPow10[d] : std::pow(10.0, d);
}

/// `v` rounded to `decimals` decimals: "12.5000" → "12.5", "-0.00001" → "0". `keepPoint` keeps
/// the decimal point of a whole number ("3.", as Fanuc-style programs write coordinates);
/// otherwise it goes too ("3").
inline std::string fixedDecimals(double v, int decimals, bool keepPoint)
{
    const double scale = powerOfTen(decimals);
    const double scaled = std::round(v * scale);
    if (decimals >= 0 && decimals <= 9 && std::abs(scaled) < 1e15) {
        // The digits of the rounded value as a whole number of 10^-decimals: what printf of
        // scaled / scale with `decimals` decimals writes, without its cost.
        long long q = static_cast<long long>(scaled);
        char buf[32];
        char* end = buf + sizeof buf;
        char* p = end;
        const bool negative = q < 0;
        if (negative)
            q = -q;
        int d = decimals;
        bool digitsAfterPoint = false;
        for (; d > 0; --d, q /= 10) { // the decimals, trailing zeros dropped
            const char c = static_cast<char>('0' + q % 10);
            if (c != '0' || digitsAfterPoint) {
                *--p = c;
                digitsAfterPoint = true;
            }
        }
        if (digitsAfterPoint || (keepPoint && decimals > 0)) // as printf: no point for 0 decimals
            *--p = '.';
        do {
            *--p = static_cast<char>('0' + q % 10);
            q /= 10;
        } while (q > 0);
        if (negative && !(p[0] == '0' && (p + 1 == end || (p[1] == '.' && p + 2 == end))))
            *--p = '-'; // never "-0"
        return std::string(p, end);
    }
    double r = scaled / scale;
    if (r == 0.0)
        r = 0.0; // no "-0"
    char buf[400];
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
