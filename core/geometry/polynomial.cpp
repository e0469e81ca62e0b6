#include "core/geometry/polynomial.h"

#include <algorithm>
#include <cmath>

namespace sp::geometry {

int solveQuadratic(double a, double b, double c, std::array<double, 3>& roots)
{
    const double scale = std::max({std::abs(a), std::abs(b), std::abs(c)});
    if (scale == 0.0)
        return 0;
    if (std::abs(a) <= 1e-14 * scale) {
        if (std::abs(b) <= 1e-14 * scale)
            return 0;
        roots[0] = -c / b;
        return 1;
    }
    const double disc = b * b - 4.0 * a * c;
    if (disc < 0.0)
        return 0;
    // Numerically stable form: avoid cancellation between -b and sqrt(disc).
    const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
    roots[0] = q / a;
    if (q != 0.0) {
        roots[1] = c / q;
        return 2;
    }
    return 1;
}

int solveCubic(double a, double b, double c, double d, std::array<double, 3>& roots)
{
    const double scale = std::max({std::abs(a), std::abs(b), std::abs(c), std::abs(d)});
    if (scale == 0.0)
        return 0;
    if (std::abs(a) <= 1e-12 * scale)
        return solveQuadratic(b, c, d, roots);
    // Normalise to x³ + A x² + B x + C and depress with x = t − A/3.
    const double A = b / a, B = c / a, C = d / a;
    const double Q = (A * A - 3.0 * B) / 9.0;
    const double R = (2.0 * A * A * A - 9.0 * A * B + 27.0 * C) / 54.0;
    const double Q3 = Q * Q * Q;
    int n = 0;
    if (R * R < Q3) {
        const double theta = std::acos(std::clamp(R / std::sqrt(Q3), -1.0, 1.0));
        const double m = -2.0 * std::sqrt(Q);
        constexpr double kTwoPi = 6.283185307179586476925;
        roots[0] = m * std::cos(theta / 3.0) - A / 3.0;
        roots[1] = m * std::cos((theta + kTwoPi) / 3.0) - A / 3.0;
        roots[2] = m * std::cos((theta - kTwoPi) / 3.0) - A / 3.0;
        n = 3;
    } else {
        const double S = -std::copysign(std::cbrt(std::abs(R) + std::sqrt(R * R - Q3)), R);
        const double T = S == 0.0 ? 0.0 : Q / S;
        roots[0] = (S + T) - A / 3.0;
        n = 1;
    }
    // One Newton polish per root against the original coefficients.
    for (int i = 0; i < n; ++i) {
        double x = roots[i];
        const double f = ((a * x + b) * x + c) * x + d;
        const double df = (3.0 * a * x + 2.0 * b) * x + c;
        if (df != 0.0) {
            const double x1 = x - f / df;
            if (std::isfinite(x1) && std::abs(((a * x1 + b) * x1 + c) * x1 + d) <= std::abs(f))
                roots[i] = x1;
        }
    }
    return n;
}

bool cubicRootFreeOn(double a, double b, double c, double d, double lo, double hi)
{
    // p(lo + h·s) = e0 + e1 s + e2 s² + e3 s³ on s ∈ [0, 1] (Taylor at lo), then to Bernstein.
    const double h = hi - lo;
    const double e0 = ((a * lo + b) * lo + c) * lo + d;
    const double e1 = ((3.0 * a * lo + 2.0 * b) * lo + c) * h;
    const double e2 = (3.0 * a * lo + b) * h * h;
    const double e3 = a * h * h * h;
    const double b0 = e0, b1 = e0 + e1 / 3.0, b2 = e0 + (2.0 * e1 + e2) / 3.0, b3 = e0 + e1 + e2 + e3;
    // What rounding can make of each: a small multiple of the magnitude of the terms summed.
    const double m = std::max({1.0, std::abs(lo), std::abs(hi)});
    const double clear = 1e-9 * (((std::abs(a) * m + std::abs(b)) * m + std::abs(c)) * m + std::abs(d));
    if (b0 > clear)
        return b1 > clear && b2 > clear && b3 > clear;
    if (b0 < -clear)
        return b1 < -clear && b2 < -clear && b3 < -clear;
    return false;
}

namespace {

// The search of signChangesOn(): the polynomial as p(t) = Σ a_k t^k on t ∈ [0, 1], where
// x = lo + w·t.
class SignChangeSearch {
public:
    SignChangeSearch(const std::array<double, 5>& a, int n, double lo, double w, double tRes,
                     std::array<SignChange, 4>& out)
        : m_a(a), m_n(n), m_lo(lo), m_w(w), m_tRes(tRes), m_out(out)
    {
    }

    // On [t0, t1], whose Bernstein coefficients are b: no change where they are all of one sign,
    // one where they change sign once, else the halves (de Casteljau at 1/2).
    void isolate(const std::array<double, 5>& b, double t0, double t1)
    {
        int changes = 0;
        for (int k = 0; k < m_n; ++k)
            changes += nonNegative(b[k]) != nonNegative(b[k + 1]);
        if (changes == 0 || m_overflow)
            return;
        const double tm = 0.5 * (t0 + t1);
        if (changes == 1 || !(tm > t0 && tm < t1) || t1 - t0 <= m_tRes) {
            locate(t0, t1, nonNegative(b[0]), nonNegative(b[static_cast<std::size_t>(m_n)]));
            return;
        }
        std::array<double, 5> left{}, right{}, level = b;
        for (int r = 0; r <= m_n; ++r) {
            left[r] = level[0];
            right[m_n - r] = level[m_n - r];
            for (int j = 0; j < m_n - r; ++j)
                level[j] = 0.5 * (level[j] + level[j + 1]);
        }
        isolate(left, t0, tm);
        isolate(right, tm, t1);
    }

    int count() const { return m_overflow ? -1 : m_count; }

private:
    static bool nonNegative(double v) { return !(v < 0.0); }

    double eval(double t) const
    {
        double v = m_a[m_n];
        for (int k = m_n - 1; k >= 0; --k)
            v = v * t + m_a[k];
        return v;
    }

    // The change between t0 and t1, whose sides are side0 and side1 (the signs of the end
    // Bernstein coefficients, the polynomial's values there: an end that is itself a root, to
    // rounding, then counts as the side its interval says, and the change is found at it),
    // by false position on s·p, s chosen so that it is ≤ 0 on t0's side, with the Illinois
    // correction, and a bisection after three steps in a row that do not halve the bracket.
    void locate(double t0, double t1, bool side0, bool side1)
    {
        if (side0 == side1)
            return;
        const double s = side0 ? -1.0 : 1.0;
        double tk = t0, tc = t1, hk = -std::abs(eval(t0)), hc = std::abs(eval(t1));
        int lastMoved = 0, slow = 0;
        for (int it = 0; it < 200 && tc - tk > m_tRes; ++it) {
            const double width = tc - tk;
            double m = 0.5 * (tk + tc);
            if (slow < 3 && hc > hk) {
                const double fp = tk + hk / (hk - hc) * width;
                m = std::clamp(fp, tk + 0.5 * m_tRes, tc - 0.5 * m_tRes);
            }
            if (!(m > tk && m < tc))
                break;
            const double hm = s * eval(m);
            if (nonNegative(s * hm) == side0) {
                tk = m;
                hk = hm;
                if (lastMoved == -1)
                    hc *= 0.5;
                lastMoved = -1;
            } else {
                tc = m;
                hc = hm;
                if (lastMoved == 1)
                    hk *= 0.5;
                lastMoved = 1;
            }
            slow = tc - tk > 0.5 * width ? slow + 1 : 0;
        }
        // A change at a split point can be found from both sides: once.
        if (m_count > 0 && tk <= m_last + m_tRes)
            return;
        m_last = tc;
        if (m_count == static_cast<int>(m_out.size())) {
            m_overflow = true; // more than a polynomial of degree 4 can have: rounding
            return;
        }
        m_out[static_cast<std::size_t>(m_count++)] = {m_lo + m_w * tk, m_lo + m_w * tc};
    }

    const std::array<double, 5>& m_a;
    const int m_n;
    const double m_lo, m_w, m_tRes;
    std::array<SignChange, 4>& m_out;
    int m_count = 0;
    double m_last = 0.0; // t of the last change's `changed`
    bool m_overflow = false;
};

} // namespace

int signChangesOn(const std::array<double, 5>& c, int n, double lo, double hi, double resolution,
                  std::array<SignChange, 4>& out)
{
    n = std::clamp(n, 0, 4);
    const double w = hi - lo;
    if (!(w > 0.0))
        return 0;
    // p(lo + w·t) = Σ a_k t^k: Taylor shift to lo (repeated synthetic division), then scale.
    std::array<double, 5> a = c;
    for (int i = 0; i < n; ++i)
        for (int j = n - 1; j >= i; --j)
            a[j] += lo * a[j + 1];
    double wk = 1.0;
    for (int k = 0; k <= n; ++k, wk *= w)
        a[k] *= wk;
    // Power basis on [0, 1] to Bernstein: b_i = Σ_{k ≤ i} C(i, k)/C(n, k) · a_k.
    constexpr double kBinom[5][5] = {
        {1, 0, 0, 0, 0}, {1, 1, 0, 0, 0}, {1, 2, 1, 0, 0}, {1, 3, 3, 1, 0}, {1, 4, 6, 4, 1}};
    std::array<double, 5> b{};
    for (int i = 0; i <= n; ++i)
        for (int k = 0; k <= i; ++k)
            b[i] += kBinom[i][k] / kBinom[n][k] * a[k];
    SignChangeSearch search(a, n, lo, w, resolution / w, out);
    search.isolate(b, 0.0, 1.0);
    return search.count();
}

} // namespace sp::geometry
