#include "core/fitting/curvature.h"

#include <algorithm>

namespace sp::fitting {

std::vector<double> cumulativeLength(const std::vector<Vec3>& points)
{
    std::vector<double> s(points.size(), 0.0);
    for (std::size_t i = 1; i < points.size(); ++i)
        s[i] = s[i - 1] + (points[i] - points[i - 1]).norm();
    return s;
}

double mengerCurvature(const Vec3& a, const Vec3& b, const Vec3& c)
{
    const double ab = (b - a).norm(), bc = (c - b).norm(), ac = (c - a).norm();
    const double denom = ab * bc * ac;
    if (denom <= 0.0)
        return ab > 0.0 && bc > 0.0 ? 2.0 / std::min(ab, bc) : 0.0; // a reversal (a == c)
    return 2.0 * (b - a).cross(c - b).norm() / denom;
}

std::vector<double> discreteCurvature(const std::vector<Vec3>& points, const std::vector<double>& s,
                                      double window)
{
    const std::size_t n = points.size();
    std::vector<double> kappa(n, 0.0);
    if (n < 3)
        return kappa;
    // Two pointers: back(i) = largest j < i with s[i] − s[j] ≥ window (else 0), and
    // fwd(i) = smallest j > i with s[j] − s[i] ≥ window (else n − 1); both are monotone in i.
    std::size_t back = 0, fwd = 1;
    for (std::size_t i = 1; i + 1 < n; ++i) {
        while (back + 1 < i && s[i] - s[back + 1] >= window)
            ++back;
        if (fwd <= i)
            fwd = i + 1;
        while (fwd + 1 < n && s[fwd] - s[i] < window)
            ++fwd;
        kappa[i] = mengerCurvature(points[back], points[i], points[fwd]);
    }
    // Within one window of an end the chord on that side is short and the estimate is noise:
    // use the value of the nearest point with a full window on both sides.
    std::size_t first = 1;
    while (first + 1 < n && s[first] - s[0] < window)
        ++first;
    std::size_t last = n - 2;
    while (last > 0 && s[n - 1] - s[last] < window)
        --last;
    if (first <= last) {
        for (std::size_t i = 1; i < first; ++i)
            kappa[i] = kappa[first];
        for (std::size_t i = last + 1; i + 1 < n; ++i)
            kappa[i] = kappa[last];
    }
    return kappa;
}

std::vector<std::size_t> curvatureExtrema(const std::vector<double>& kappa, std::size_t first,
                                          std::size_t last, double floor)
{
    std::vector<std::size_t> peaks;
    if (last < first + 2)
        return peaks;
    // Local maxima (plateaus count once, at their first point).
    std::vector<std::size_t> cand;
    for (std::size_t i = first + 1; i < last; ++i) {
        if (kappa[i] > kappa[i - 1] || (kappa[i] == kappa[i - 1] && cand.empty())) {
            std::size_t j = i;
            while (j + 1 < last && kappa[j + 1] == kappa[i])
                ++j;
            if (j + 1 <= last && kappa[i] > kappa[j + 1] && kappa[i] > kappa[i - 1])
                cand.push_back(i);
            i = j;
        }
    }
    // Prominence against the minima between neighbouring candidates (ends count as bounds).
    for (std::size_t c = 0; c < cand.size(); ++c) {
        const std::size_t i = cand[c];
        if (kappa[i] <= floor)
            continue;
        const std::size_t lo = c == 0 ? first : cand[c - 1];
        const std::size_t hi = c + 1 == cand.size() ? last : cand[c + 1];
        double leftMin = kappa[i], rightMin = kappa[i];
        for (std::size_t j = lo; j < i; ++j)
            leftMin = std::min(leftMin, kappa[j]);
        for (std::size_t j = i + 1; j <= hi; ++j)
            rightMin = std::min(rightMin, kappa[j]);
        if (kappa[i] >= 2.0 * leftMin && kappa[i] >= 2.0 * rightMin)
            peaks.push_back(i);
    }
    return peaks;
}

} // namespace sp::fitting
