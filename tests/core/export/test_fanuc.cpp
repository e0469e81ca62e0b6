// Fanuc's export (fanuc.cpp): the mode words around the curves, the least input increment,
// G06.2's rules for the NURBS blocks.
#include "tests/core/export/export_test.h"
#include "tests/core/extrusion_check.h"

#include <gtest/gtest.h>

using namespace sp;
using namespace sp::test;

TEST(Fanuc, WritesItsModeWordsAroundTheCurves)
{
    const std::string program = circleProgram(20.0, 2.5, 120, 0.01);
    for (const char* mode : {"hpcc", "aicc", "none"}) {
        static std::string current;
        current = mode;
        const Export e = exportAs(program, OutputFormat::Fanuc, [](pipeline::PipelineOptions& o) { o.machine.fanucMode = current; });
        const std::string& t = e.out.text;
        ASSERT_GT(count(t, "G06.2"), 0u) << t;
        const std::size_t firstCurve = t.find("G06.2"), lastKnots = t.rfind("\nK");
        const char* on = current == "hpcc" ? "G05 P10000\n" : "G05.1 Q1\n";
        const char* off = current == "hpcc" ? "G05 P0\n" : "G05.1 Q0\n";
        if (current == "none") {
            EXPECT_EQ(count(t, "G05"), 0u) << t;
            continue;
        }
        EXPECT_EQ(count(t, on), 1u) << t;
        EXPECT_EQ(count(t, off), 1u) << t;
        EXPECT_LT(t.find(on), firstCurve) << t;
        EXPECT_GT(t.find(off), lastKnots) << t;
        readsBackWithin(e);
    }
}

TEST(Fanuc, WritesAtItsIncrement)
{
    const std::string program = circleProgram(20.0, 2.5, 120, 0.01);
    for (const char* inc : {"IS-B", "IS-C"}) {
        static std::string current;
        current = inc;
        const Export e = exportAs(program, OutputFormat::Fanuc, [](pipeline::PipelineOptions& o) { o.machine.increment = current; });
        // The longest run of decimals after a point in any word.
        int most = 0;
        const std::string& t = e.out.text;
        for (std::size_t i = t.find("\nG06.2"); i < t.size(); ++i)
            if (t[i] == '.') {
                int d = 0;
                while (i + 1 < t.size() && std::isdigit(static_cast<unsigned char>(t[i + 1])))
                    ++d, ++i;
                most = std::max(most, d);
            }
        EXPECT_EQ(most, current == "IS-B" ? 3 : 4) << t;
        readsBackWithin(e);
    }
}

TEST(Fanuc, CurvesFollowTheG062Rules)
{
    const Exported e = exportProgram(arcProgram(false), GcodeDialect::Fanuc);
    ASSERT_GT(e.path.stats.splines, 0u);
    std::size_t curves = 0;
    for (std::size_t i = 0; i < e.lines.size(); ++i) {
        if (e.lines[i].rfind("G06.2", 0) != 0)
            continue;
        ++curves;
        EXPECT_NE(e.lines[i].find(" P3 "), std::string::npos) << "order 3 in the first block";
        const auto first = wordsOf(e.lines[i].substr(5));
        ASSERT_TRUE(first.count('X') && first.count('Y') && first.count('Z')) << "every axis first";
        // The first control point is the current position: the previous line's end point.
        std::size_t prev = i;
        while (prev > 0 && wordsOf(e.lines[prev - 1]).count('X') == 0)
            --prev;
        ASSERT_GT(prev, 0u);
        const auto before = wordsOf(e.lines[prev - 1]);
        if (before.count('Y')) {
            EXPECT_NEAR(first.at('X'), before.at('X'), 1e-9);
            EXPECT_NEAR(first.at('Y'), before.at('Y'), 1e-9);
        }
        std::vector<double> knots{first.at('K')};
        std::size_t controlPoints = 1;
        std::size_t j = i + 1;
        for (; j < e.lines.size() && e.lines[j][0] == 'K'; ++j) {
            const auto w = wordsOf(e.lines[j]);
            knots.push_back(w.at('K'));
            if (w.count('X'))
                ++controlPoints;
        }
        EXPECT_EQ(knots.size(), controlPoints + 3);
        EXPECT_EQ(knots[0], knots[1]);
        EXPECT_EQ(knots[1], knots[2]);
        const std::size_t n = knots.size();
        EXPECT_EQ(knots[n - 1], knots[n - 2]);
        EXPECT_EQ(knots[n - 2], knots[n - 3]);
        for (std::size_t k = 1; k < n; ++k)
            EXPECT_GE(knots[k], knots[k - 1]);
        std::map<double, int> count;
        for (double k : knots)
            EXPECT_LE(++count[k], 3) << "no knot value more than P times";
        // The three closing blocks carry a knot only.
        for (std::size_t k = j - 3; k < j; ++k)
            EXPECT_EQ(wordsOf(e.lines[k]).size(), 1u) << e.lines[k];
    }
    EXPECT_GE(curves, 1u);
    EXPECT_LE(curves, e.path.stats.splines) << "a run becomes one curve when that is shorter";
}
