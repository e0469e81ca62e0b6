// grbl's and RepRapFirmware's export (grbl.cpp, printer.cpp): arcs, no splines.
#include "tests/core/export/export_test.h"
#include "tests/core/extrusion_check.h"

#include <gtest/gtest.h>

using namespace sp;
using namespace sp::test;

TEST(Grbl, WritesArcsAndNoSplinesAsRepRapFirmwareDoes)
{
    for (OutputFormat f : {pipeline::formatOf(GcodeDialect::Grbl), pipeline::formatOf(GcodeDialect::RepRapFirmware)}) {
        const Export e = exportAs(circleProgram(8.0, 3.0, 150), f);
        const std::string& t = e.out.text;
        EXPECT_GT(count(t, "\nG2 ") + count(t, "\nG3 "), 0u) << t;
        for (const char* code : {"G06.2", "G5", "POLY", "G64"})
            EXPECT_EQ(count(t, code), 0u) << code << "\n" << t;
        EXPECT_EQ(e.out.blocksBy.spline, 0u);
        EXPECT_LT(e.out.blocks, 20u) << t;
        readsBackWithin(e);
    }
}
