// The G01 export (g01.cpp): the fit as lines, in the program's own distance mode.
#include "tests/core/export/export_test.h"
#include "tests/core/extrusion_check.h"

#include <gtest/gtest.h>

using namespace sp;
using namespace sp::test;

// The g01 format writes every plain G1 in absolute words; inside incremental code (G91) it
// asks for G90 before them and for the program's G91 again before the next block written as it
// was (an arc here), so that the export moves where the program moves.
TEST(G01, InIncrementalCodeMovesWhereTheProgramMoves)
{
    const std::string text = "G21 G90 G17\nG0 X0 Y0 Z0\nG91\nG0 X2 Y1 Z1\nG1 X1 Y0 F100\n(between)\nG1 X1 Y1\nG2 X1 Y-1 I1 J0\n"
                             "G1 X-0.5 Y0.25\nG1 X0.25 Y0.125\nG90\nG1 X0 Y0\nG91\nG1 X0.5\nM2\n";
    const Exported e = exportProgram(text, GcodeDialect::G01);
    auto back = gcode::readProgram(e.out.text, {});
    ASSERT_TRUE(back.ok());
    ASSERT_EQ(back->motions.size(), e.program.motions.size()) << e.out.text;
    for (std::size_t i = 0; i < e.program.motions.size(); ++i)
        EXPECT_LT((back->motions[i].end - e.program.motions[i].end).norm(), 1e-9) << "motion " << i << "\n"
                                                                                    << e.out.text;
    // One G90 for the two absolute lines together, not one per line.
    EXPECT_NE(e.out.text.find("G91\nG2 X1 Y-1 I1 J0\nG90\nG1 X4.5 Y1.25 Z1.\nG1 X4.75 Y1.375 Z1.\nG90\n"), std::string::npos)
        << e.out.text;
}
