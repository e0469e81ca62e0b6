// The fit's options (fit_options.h): the corner tolerance in force, eq. (2)'s κmax, and the
// options a fit refuses.
#include "core/fitting/fit_options.h"
#include "core/fitting/fitter.h"
#include "core/gcode/reader.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace sp::fitting;

// The corner tolerance given, at most the fitting tolerance; none given: the fitting tolerance.
TEST(FitOptions, TheCornerToleranceInForce)
{
    EXPECT_EQ(effectiveCornerTolerance(0.0, 0.01), 0.01);
    EXPECT_EQ(effectiveCornerTolerance(0.004, 0.01), 0.004);
    EXPECT_EQ(effectiveCornerTolerance(0.02, 0.01), 0.01);
    FitOptions o;
    o.tolerance = 0.02;
    o.cornerTolerance = 0.005;
    EXPECT_EQ(o.blendTolerance(), 0.005);
}

// eq. (2): κmax = α·|A|/F², |A| the norm of the axis bounds.
TEST(FitOptions, KappaMaxIsEquationTwo)
{
    sp::machine::MachineProfile m;
    m.alpha = 0.5;
    m.acceleration = {3000, 4000, 0};
    m.maxFeed = 100.0;
    EXPECT_DOUBLE_EQ(kappaMax(m), 0.5 * 5000.0 / 1e4);
}

// Each bad option is named; several are all named; a fit with them, or for a machine that is
// not valid, is refused before anything is fitted.
TEST(FitOptions, BadOptionsAreNamedAndTheFitRefused)
{
    FitOptions o;
    EXPECT_EQ(o.validate(), "");
    o.tolerance = -1.0;
    EXPECT_NE(o.validate().find("tolerance must be a positive number"), std::string::npos);
    o.tolerance = 1e-7;
    EXPECT_NE(o.validate().find("beneath any machine's resolution"), std::string::npos);
    o.tolerance = 0.01;
    o.cornerTolerance = 0.02;
    EXPECT_NE(o.validate().find("must not exceed the fitting tolerance"), std::string::npos);
    o.curvatureWindow = NAN;
    EXPECT_NE(o.validate().find("; "), std::string::npos) << o.validate();

    auto program = sp::gcode::readProgram("G1 X1 F100\nX2 Y0.1\nX3 Y0\n", {});
    ASSERT_TRUE(program.ok());
    auto refused = fitProgram(*program, sp::machine::MachineProfile{}, o);
    ASSERT_FALSE(refused.ok());
    EXPECT_EQ(refused.error().code, sp::util::ErrorCode::InvalidOptions);
    sp::machine::MachineProfile bad;
    bad.alpha = 0.0;
    auto noMachine = fitProgram(*program, bad, FitOptions{});
    ASSERT_FALSE(noMachine.ok());
    EXPECT_NE(noMachine.error().message.find("alpha must be positive"), std::string::npos);
    EXPECT_TRUE(fitProgram(*program, sp::machine::MachineProfile{}, FitOptions{}).ok());
}
