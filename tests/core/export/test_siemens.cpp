// Siemens' export (siemens.cpp): POLY blocks that the reader reads back as the quadratics written.
#include "tests/core/export/export_test.h"
#include "tests/core/extrusion_check.h"

#include <gtest/gtest.h>

using namespace sp;
using namespace sp::test;

TEST(Siemens, WritesPolySpansThatReadBack)
{
    const Export e = exportAs(circleProgram(20.0, 2.5, 120, 0.02), pipeline::formatOf(GcodeDialect::Siemens));
    const std::string& t = e.out.text;
    EXPECT_GT(count(t, "\nPOLY PO[X]=("), 0u) << t;
    EXPECT_GT(count(t, "PO[Z]=("), 0u) << "a helix moves Z in its spans\n" << t;
    EXPECT_EQ(count(t, "\nG642\n"), 1u) << t;
    EXPECT_LT(t.find("\nG642\n"), t.find("\nG1")) << "before the first motion";
    EXPECT_EQ(e.out.blocksBy.spline, count(t, "\nPOLY"));
    EXPECT_LT(e.out.blocks, 30u) << t;
    readsBackWithin(e);
}

TEST(Siemens, ThePolyBlockReadsAsTheQuadraticItWrites)
{
    // x(p) = a0 + a1 p + a2 p², end given: the control point is (p0 + p2 − a2 PL²) / 2.
    auto p = gcode::readProgram("G21 G90\nG0 X0 Y0 Z0\nPOLY PO[X]=(10,-2) PO[Y]=(5,3) F600 ; c\n"
                                "POLY PO[X]=(20,0) PO[Y]=(0,1) PO[Z]=(-1,0.5) PL=2\nG1 X30\nM30\n",
                                {});
    ASSERT_TRUE(p.ok()) << p.error().diagnostics.front().format();
    ASSERT_EQ(p->splines.size(), 2u);
    const auto& a = p->splines[0].controlPoints;
    EXPECT_NEAR((a[1] - geometry::Vec3(6, 1, 0)).norm(), 0.0, 1e-12);
    EXPECT_NEAR((a[2] - geometry::Vec3(10, 5, 0)).norm(), 0.0, 1e-12);
    const auto& b = p->splines[1].controlPoints;
    EXPECT_NEAR((b[1] - geometry::Vec3(15, 0.5, -1.5)).norm(), 0.0, 1e-12);
    EXPECT_TRUE(p->blocks[2].flags & gcode::kHasComment) << "the ; comment, not the coefficients";
    EXPECT_FALSE(p->blocks[3].flags & gcode::kHasComment);
    auto bad = gcode::readProgram("G21 G90\nG0 X0 Y0\nPOLY PO[X]=(10,1,2) F600\n", {});
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.error().diagnostics.front().format().find("cubic"), std::string::npos);
    auto noFeed = gcode::readProgram("G21 G90\nG0 X0 Y0\nPOLY PO[X]=(10,1)\n", {});
    EXPECT_FALSE(noFeed.ok());
}
