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

TEST(DouglasPeucker, KeepsEndsAndCorners)
{
    const std::vector<Vec3> p{{0, 0, 0}, {1, 0.001, 0}, {2, 0, 0}, {2, 1, 0}, {2, 2, 0}};
    const auto keep = douglasPeucker(p, 0.01);
    EXPECT_EQ(keep, (std::vector<std::size_t>{0, 2, 4}));
}
