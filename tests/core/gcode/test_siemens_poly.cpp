// Sinumerik's POLY block (siemens_poly.cpp): which lines are one, and its words as written.
#include "core/gcode/line_parser.h"
#include "core/gcode/siemens_poly.h"

#include <gtest/gtest.h>

using namespace sp::gcode;

namespace {

bool isPoly(const std::string& text)
{
    NormalizedLine line;
    line.normalize(text);
    return isPolyBlock(line, 0);
}

} // namespace

TEST(SiemensPoly, APolyBlockBeginsWithPolyAfterItsNumber)
{
    EXPECT_TRUE(isPoly("POLY PO[X]=(1,2) PL=1"));
    EXPECT_TRUE(isPoly("N120 poly PO[X]=(1,2)"));
    EXPECT_FALSE(isPoly("G1 X1 POLY"));
    EXPECT_FALSE(isPoly("N POLY"));
    EXPECT_FALSE(isPoly("G1 X1"));
}

// Each axis: PO[…]=(end, a2[, a3]) or a plain end; F and PL; a `;` comment after them.
TEST(SiemensPoly, TheWordsAreReadAsWritten)
{
    PolyWords w;
    std::string problem;
    std::uint32_t column = 0;
    bool comment = false;
    ASSERT_TRUE(parsePolyBlock("N5 POLY PO[X]=(10.5, -2.25) PO[Y]=(3,1,0.5) Z-1 F1200 PL=2.5 ; span 1", w, problem,
                               column, comment))
        << problem;
    EXPECT_TRUE(comment);
    EXPECT_TRUE(w.axis[0] && w.axis[1] && w.axis[2]);
    EXPECT_EQ(w.end[0], 10.5);
    EXPECT_EQ(w.a2[0], -2.25);
    EXPECT_EQ(w.a3[0], 0.0);
    EXPECT_EQ(w.end[1], 3.0);
    EXPECT_EQ(w.a2[1], 1.0);
    EXPECT_EQ(w.a3[1], 0.5);
    EXPECT_EQ(w.end[2], -1.0);
    EXPECT_EQ(w.a2[2], 0.0);
    EXPECT_TRUE(w.hasFeed);
    EXPECT_EQ(w.feed, 1200.0);
    EXPECT_EQ(w.pl, 2.5);
}

// What is not a plain number in that form is refused, at its column.
TEST(SiemensPoly, AnythingElseIsRefusedAtItsColumn)
{
    for (const char* bad : {"POLY PO[X]=(1+2, 3)", "POLY PO[X]=(1 2)", "POLY PO[X]=(1, 2,)", "POLY PO[X]=(1, 2, 3, 4)",
                            "POLY PO[Q]=(1, 2)", "POLY PO[X]=(1, 2"}) {
        PolyWords w;
        std::string problem;
        std::uint32_t column = 0;
        bool comment = false;
        EXPECT_FALSE(parsePolyBlock(bad, w, problem, column, comment)) << bad;
        EXPECT_FALSE(problem.empty()) << bad;
        EXPECT_GT(column, 5u) << bad << ": " << problem;
    }
}
