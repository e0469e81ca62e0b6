// LinuxCNC's tool table format (core/gcode/tool_table.cpp).
#include "core/gcode/tool_table.h"

#include <gtest/gtest.h>

TEST(ToolTable, ReadsEachToolsDiameterInTheTablesUnits)
{
    const std::string text = "T1 P1 D6.35 Z0 ;quarter inch\n\nt2 p3 z-1.5 d3 q0\n; a comment line\nT10 P10 X0 Y0 Z0\n";
    auto mm = sp::gcode::parseToolTable(text, "tools.tbl", 1.0);
    ASSERT_TRUE(mm.ok());
    EXPECT_EQ(mm->diameters.size(), 3u);
    EXPECT_DOUBLE_EQ(mm->diameters.at(1), 6.35);
    EXPECT_DOUBLE_EQ(mm->diameters.at(2), 3.0);
    EXPECT_DOUBLE_EQ(mm->diameters.at(10), 0.0);
    auto inch = sp::gcode::parseToolTable("T1 P1 D0.25\n", "tools.tbl", 25.4);
    ASSERT_TRUE(inch.ok());
    EXPECT_DOUBLE_EQ(inch->diameters.at(1), 6.35);
}

TEST(ToolTable, ABadWordIsAnErrorAtItsLineAndColumn)
{
    auto t = sp::gcode::parseToolTable("T1 P1 D2\nT2 P2 Dx\n", "tools.tbl", 1.0);
    ASSERT_FALSE(t.ok());
    const auto& d = t.error().diagnostics.front();
    EXPECT_EQ(d.line, 2u);
    EXPECT_EQ(d.column, 7u);
    EXPECT_EQ(d.file, "tools.tbl");
    EXPECT_FALSE(sp::gcode::parseToolTable("T1 P1 G2\n", "t", 1.0).ok());
    EXPECT_FALSE(sp::gcode::parseToolTable("P1 D2\n", "t", 1.0).ok());
    EXPECT_EQ(sp::gcode::readToolTable("/nonexistent/tools.tbl", 1.0).error().code, sp::util::ErrorCode::InputMissing);
}
