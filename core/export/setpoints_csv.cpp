#include "core/export/setpoints_csv.h"

#include <cmath>
#include <cstdint>
#include <cstdio>

namespace sp::exporting {

namespace {

// Appends v rounded to `decimals` decimals in fixed notation, as printf's "%.*f" prints the
// rounded value, without a "-0.00…" for values that round to zero (so the same motion always
// prints the same text). Digits are made from the rounded integer: printf costs more than the
// whole interpolation of a setpoint.
char* fixed(char* out, double v, int decimals, double scale)
{
    const double r = std::round(v * scale);
    if (!(std::abs(r) < 9e15)) { // beyond an exact integer (or not finite): printf's rounding
        const double w = r / scale;
        return out + std::snprintf(out, 64, "%.*f", decimals, w == 0.0 ? 0.0 : w);
    }
    std::int64_t k = static_cast<std::int64_t>(r);
    if (k < 0) {
        *out++ = '-';
        k = -k;
    }
    char digits[24];
    int n = 0;
    do {
        digits[n++] = static_cast<char>('0' + k % 10);
        k /= 10;
    } while (k > 0 || n <= decimals);
    for (int i = n - 1; i >= 0; --i) {
        *out++ = digits[i];
        if (i == decimals && decimals > 0)
            *out++ = '.';
    }
    return out;
}

} // namespace

SetpointsWritten writeSetpointsCsv(const planning::Plan& plan, double period,
                                   const std::function<bool(std::string_view)>& sink,
                                   const util::CancelToken* cancel)
{
    SetpointsWritten result;
    constexpr std::size_t kChunk = 1 << 16;
    std::string buf;
    buf.reserve(kChunk + 512);
    buf = "t,x,y,z,speed,ax,ay,az\n";
    interpolation::SetpointStream stream(plan, period);
    interpolation::Setpoint s;
    char row[512];
    std::size_t rows = 0;
    while (stream.next(s)) {
        char* p = row;
        p = fixed(p, s.t, 6, 1e6);
        *p++ = ',';
        for (int i = 0; i < 3; ++i) {
            p = fixed(p, s.position[i], 6, 1e6);
            *p++ = ',';
        }
        p = fixed(p, s.speed, 4, 1e4);
        for (int i = 0; i < 3; ++i) {
            *p++ = ',';
            p = fixed(p, s.acceleration[i], 2, 1e2);
        }
        *p++ = '\n';
        buf.append(row, static_cast<std::size_t>(p - row));
        if (buf.size() >= kChunk) {
            if (!sink(buf))
                return result;
            buf.clear();
        }
        if ((++rows & 0xffff) == 0 && cancel != nullptr && cancel->cancelled())
            return result;
    }
    if (!buf.empty() && !sink(buf))
        return result;
    result.stats = stream.stats();
    result.complete = true;
    return result;
}

std::string setpointsToCsv(const planning::Plan& plan, double period)
{
    std::string out;
    out.reserve(static_cast<std::size_t>(plan.time / period + 2) * 72);
    writeSetpointsCsv(plan, period, [&](std::string_view piece) {
        out.append(piece);
        return true;
    });
    return out;
}

} // namespace sp::exporting
