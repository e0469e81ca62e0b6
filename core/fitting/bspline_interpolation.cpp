#include "core/fitting/bspline_interpolation.h"

#include <cassert>

namespace sp::fitting {

void interpolationRow(const std::vector<double>& u, std::size_t k, double t, double w[3])
{
    // Data point k lies in the span [u_i, u_{i+1}] with i = k + 1, which uses control points
    // k−1, k, k+1. In Bézier form b0 = a Q_{k−1} + (1−a) Q_k, b1 = Q_k, b2 = b Q_k + (1−b) Q_{k+1}.
    const std::size_t i = k + 1;
    const double a = (u[i + 1] - u[i]) / (u[i + 1] - u[i - 1]);
    const double b = (u[i + 2] - u[i + 1]) / (u[i + 2] - u[i]);
    const double s = (t - u[i]) / (u[i + 1] - u[i]);
    const double r = 1.0 - s;
    w[0] = r * r * a;
    w[1] = r * r * (1.0 - a) + 2.0 * s * r + s * s * b;
    w[2] = s * s * (1.0 - b);
}

QuadraticBSpline interpolateQuadratic(const std::vector<Vec3>& points,
                                      const std::vector<double>& params)
{
    const std::size_t count = points.size();
    assert(count >= 2 && params.size() == count);
    QuadraticBSpline spline;
    if (count == 2) {
        spline.knots = {params[0], params[0], params[0], params[1], params[1], params[1]};
        spline.controlPoints = {points[0], 0.5 * (points[0] + points[1]), points[1]};
        return spline;
    }
    const std::size_t m = count - 1;
    auto& u = spline.knots;
    u.reserve(m + 4);
    u.insert(u.end(), 3, params[0]);
    for (std::size_t k = 1; k + 1 < m; ++k)
        u.push_back(0.5 * (params[k] + params[k + 1]));
    u.insert(u.end(), 3, params[m]);

    // Thomas algorithm on rows 0..m; rows 0 and m are Q_0 = P_0 and Q_m = P_m.
    std::vector<double> cPrime(count, 0.0);
    std::vector<Vec3> dPrime(count);
    cPrime[0] = 0.0;
    dPrime[0] = points[0];
    for (std::size_t k = 1; k < m; ++k) {
        double w[3];
        interpolationRow(u, k, params[k], w);
        const double denom = w[1] - w[0] * cPrime[k - 1];
        cPrime[k] = w[2] / denom;
        dPrime[k] = (points[k] - w[0] * dPrime[k - 1]) / denom;
    }
    auto& Q = spline.controlPoints;
    Q.resize(count);
    Q[m] = points[m];
    for (std::size_t k = m; k-- > 0;)
        Q[k] = dPrime[k] - cPrime[k] * Q[k + 1];
    Q[0] = points[0];
    return spline;
}

} // namespace sp::fitting
