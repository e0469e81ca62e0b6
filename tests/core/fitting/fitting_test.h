#pragma once
// What the fitting tests split from one file share: the fitting stage's headers, the sample
// paths, the two-sided checker and the names they use.

#include "core/fitting/bspline_interpolation.h"
#include "core/fitting/curvature.h"
#include "core/fitting/deviation.h"
#include "core/fitting/feature_points.h"
#include "core/fitting/fitter.h"
#include "core/gcode/reader.h"
#include "core/geometry/douglas_peucker.h"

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
