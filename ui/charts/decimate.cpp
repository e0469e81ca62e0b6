#include "ui/charts/decimate.h"

#include <algorithm>
#include <cmath>

namespace sp::ui {

QVector<QPointF> decimateMinMax(const std::vector<double>& x, const std::vector<double>& y, double x0,
                                double x1, int buckets, double clip)
{
    QVector<QPointF> out;
    const std::size_t n = std::min(x.size(), y.size());
    if (n == 0 || !(x1 >= x0) || buckets < 1)
        return out;
    const std::size_t begin = static_cast<std::size_t>(std::lower_bound(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(n), x0) - x.begin());
    const std::size_t end = static_cast<std::size_t>(std::upper_bound(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(n), x1) - x.begin());
    // One point either side of the range, so lines run to the edges of the plot.
    const std::size_t a = begin > 0 ? begin - 1 : 0;
    const std::size_t b = std::min(n, end + 1);
    auto value = [&](std::size_t i) { return std::min(y[i], clip); };
    if (b - a <= static_cast<std::size_t>(4 * buckets)) {
        out.reserve(static_cast<int>(b - a));
        for (std::size_t i = a; i < b; ++i)
            if (std::isfinite(value(i)))
                out.append(QPointF(x[i], value(i)));
        return out;
    }
    out.reserve(4 * buckets + 2);
    const double width = (x1 - x0) / buckets;
    std::size_t i = a;
    while (i < b) {
        const int k = width > 0 ? static_cast<int>(std::floor((x[i] - x0) / width)) : 0;
        std::size_t j = i, lo = i, hi = i, first = b, last = b;
        for (; j < b; ++j) {
            const int kj = width > 0 ? static_cast<int>(std::floor((x[j] - x0) / width)) : 0;
            if (kj != k)
                break;
            const double v = value(j);
            if (!std::isfinite(v))
                continue;
            if (first == b)
                first = lo = hi = j;
            last = j;
            if (v < value(lo))
                lo = j;
            if (v > value(hi))
                hi = j;
        }
        if (first != b) {
            std::size_t idx[4] = {first, lo, hi, last};
            std::sort(idx, idx + 4);
            for (int t = 0; t < 4; ++t)
                if (t == 0 || idx[t] != idx[t - 1])
                    out.append(QPointF(x[idx[t]], value(idx[t])));
        }
        i = j;
    }
    return out;
}

} // namespace sp::ui
