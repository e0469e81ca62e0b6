#include "core/fitting/bspline_interpolation.h"
#include "core/fitting/curvature.h"
#include "core/fitting/deviation.h"
#include "core/geometry/douglas_peucker.h"
#include "core/fitting/feature_points.h"
#include "core/fitting/fitter.h"
#include "core/gcode/reader.h"

#include "tests/core/fit_checker.h"
#include "tests/core/fitting/sample_paths.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace sp::fitting;
using sp::geometry::QuadraticBezier;
using sp::geometry::Vec3;
using sp::geometry::douglasPeucker;
using namespace sp::testing;

TEST(SpanCheck, CertifiesAndRejects)
{
    const std::vector<Vec3> poly{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
    const QuadraticBezier inside{{0, 0, 0}, {1, 0.015, 0}, {2, 0, 0}}; // peak 0.0075
    const QuadraticBezier outside{{0, 0, 0}, {1, 0.03, 0}, {2, 0, 0}}; // peak 0.015
    EXPECT_TRUE(checkSpanAgainstPolyline(inside, poly, 0, 2, 0.01).ok);
    const SpanCheck bad = checkSpanAgainstPolyline(outside, poly, 0, 2, 0.01);
    EXPECT_FALSE(bad.ok);
    EXPECT_GT(bad.measured, 0.01);
}
