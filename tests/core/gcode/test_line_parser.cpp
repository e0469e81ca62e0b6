// One G-code line (line_parser.cpp): comments and white space taken out with each character's
// column kept, the words, their errors and LinuxCNC's expressions.
#include "core/gcode/line_parser.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace sp::gcode;

namespace {

double evaluate(const std::string& expr, ParameterStore& params, bool* ok = nullptr)
{
    NormalizedLine line;
    line.normalize(expr);
    LineParser p(params);
    double v = NAN;
    const bool good = p.evaluate(line, v);
    if (ok != nullptr)
        *ok = good;
    return v;
}


struct Parsed {
    bool ok = false;
    Words words;
    std::uint32_t errorColumn = 0;
    std::string error;
};

Parsed parse(const std::string& text, bool flagWords = false)
{
    static ParameterStore params;
    NormalizedLine line;
    line.normalize(text);
    LineParser p(params);
    Parsed out;
    out.ok = p.parse(line, 0, out.words, flagWords);
    out.errorColumn = p.errorColumn();
    out.error = p.errorMessage();
    return out;
}

} // namespace

// White space and case do not count outside comments; each character keeps its source column,
// and the comments LinuxCNC acts on are told from the others.
TEST(LineParser, NormalizingKeepsColumnsAndTellsExecutedComments)
{
    NormalizedLine line;
    line.normalize("g1 x 1 . 5 (note) y2");
    EXPECT_EQ(line.chars, "G1X1.5Y2");
    ASSERT_EQ(line.columns.size(), line.chars.size());
    EXPECT_EQ(line.columns[2], 4u);  // X
    EXPECT_EQ(line.columns[6], 19u); // Y
    EXPECT_TRUE(line.hasComment);
    EXPECT_FALSE(line.executedComment);
    line.normalize("G0 X0 (MSG, change the tool)");
    EXPECT_TRUE(line.executedComment);
    line.normalize("G0 X0 (unclosed");
    EXPECT_EQ(line.unclosedCommentColumn, 7u);
}

// G and M codes may repeat, as numbers × 10; any other letter once, with its column.
TEST(LineParser, WordsCodesAndTheirColumns)
{
    const Parsed p = parse("N10 G17 G38.2 M3 M8 X-1.5 Y[2*3] F#1");
    ASSERT_TRUE(p.ok) << p.error;
    ASSERT_EQ(p.words.gCount, 2);
    EXPECT_EQ(p.words.gCodes[0], 170);
    EXPECT_EQ(p.words.gCodes[1], 382);
    ASSERT_EQ(p.words.mCount, 2);
    EXPECT_EQ(p.words.mCodes[1], 8);
    EXPECT_TRUE(p.words.has('X'));
    EXPECT_EQ(p.words.get('X'), -1.5);
    EXPECT_EQ(p.words.get('Y'), 6.0);
    EXPECT_EQ(p.words.col('Y'), 27u);
    EXPECT_FALSE(p.words.has('Z'));
}

// A letter given twice, a letter without a value, a value without a letter: each an error at
// its column. A printer's flag word (`M84 X Y`) reads as 0 where flags are allowed.
TEST(LineParser, BadWordsAreErrorsAtTheirColumn)
{
    const Parsed twice = parse("G1 X1 X2");
    EXPECT_FALSE(twice.ok);
    EXPECT_EQ(twice.errorColumn, 7u) << twice.error;
    const Parsed bare = parse("M84 X Y");
    EXPECT_FALSE(bare.ok);
    EXPECT_GE(bare.errorColumn, 5u) << bare.error;
    const Parsed flags = parse("M84 X Y", true);
    ASSERT_TRUE(flags.ok) << flags.error;
    EXPECT_TRUE(flags.words.has('X') && flags.words.has('Y'));
    EXPECT_EQ(flags.words.get('X'), 0.0);
}

TEST(LineParser, ExpressionsOperatorsPrecedenceAndFunctions)
{
    ParameterStore params;
    struct Case {
        const char* expr;
        double value;
    } cases[] = {
        {"[1+2*3]", 7},          {"[[1+2]*3]", 9},      {"[2**3**2]", 64}, // left to right
        {"[7 MOD 3]", 1},        {"[-7 MOD 3]", 2},     {"[10/4]", 2.5},
        {"[1 LT 2]", 1},         {"[2 EQ 2.0000001]", 1}, {"[1 AND 0]", 0},
        {"[1 OR 0]", 1},         {"[1 XOR 1]", 0},      {"SIN[30]", 0.5},
        {"COS[60]", 0.5},        {"ABS[-2]", 2},        {"SQRT[16]", 4},
        {"FIX[-2.5]", -3},       {"FUP[2.1]", 3},       {"ROUND[2.5]", 3},
        {"ATAN[1]/[-1]", 135},   {"LN[EXP[2]]", 2},     {"-[2+3]", -5},
        {"[1 + 2 GT 2]", 1},     {"ACOS[0]", 90},       {"ASIN[1]", 90},
        {"TAN[45]", 1},
    };
    for (const auto& c : cases) {
        bool ok = false;
        const double v = evaluate(c.expr, params, &ok);
        ASSERT_TRUE(ok) << c.expr;
        EXPECT_NEAR(v, c.value, 1e-9) << c.expr;
    }
}
