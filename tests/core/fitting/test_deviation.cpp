#include "tests/core/fitting/fitting_test.h"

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
