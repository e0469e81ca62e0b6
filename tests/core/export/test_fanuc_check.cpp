// The Fanuc alarm checker (fanuc_check.h): each rule fires on a program that breaks it, and no
// fanuc export of generated programs raises any, in each smoothing mode and increment system.
#include "core/export/fanuc_check.h"
#include "core/gcode/reader.h"
#include "core/pipeline/pipeline.h"
#include "core/pipeline/render_output.h"
#include "core/pipeline/verify.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

using sp::exporting::checkFanucProgram;
using sp::exporting::FanucCheckOptions;
using sp::exporting::FanucMode;

namespace {

// The alarms of a program, as "PS1002 PS1009 ...".
std::string alarmsOf(const std::string& text, FanucCheckOptions o = {})
{
    std::string out;
    for (const auto& f : checkFanucProgram(text, o).findings)
        out += (out.empty() ? "" : " ") + f.alarm;
    return out;
}

const char* kGood = "G90 G21\nG0 X0 Y0 Z0\nG05 P10000\nG06.2 P3 K0. X0. Y0. Z0. F600\nK0. X5. Y5. Z0.\n"
                    "K0. X10. Y0. Z0.\nK10.\nK10.\nK10.\nG05 P0\nG1 X12.\n";

} // namespace

TEST(FanucCheck, AWellFormedCurvePasses)
{
    FanucCheckOptions o;
    o.mode = FanucMode::Hpcc;
    o.mmDecimals = 3;
    const auto c = checkFanucProgram(kGood, o);
    EXPECT_TRUE(c.findings.empty()) << alarmsOf(kGood, o);
    EXPECT_EQ(c.curves, 1u);
    EXPECT_EQ(c.startsChecked, 1u);
}

TEST(FanucCheck, EachRuleFiresOnTheProgramThatBreaksIt)
{
    auto with = [](std::string from, std::string to) {
        std::string t = kGood;
        t.replace(t.find(from), from.size(), to);
        return t;
    };
    EXPECT_EQ(alarmsOf(with("K0. X5. Y5. Z0.", "X5. Y5. Z0.")), "PS1002 PS1007") << "and a knot short";
    EXPECT_EQ(alarmsOf(with("K10.\nK10.\nK10.\n", "K10.\nK10.\n")), "PS1004");
    EXPECT_EQ(alarmsOf(with("K10.\nK10.\nK10.\n", "")), "PS1005");
    EXPECT_EQ(alarmsOf(with("G0 X0 Y0 Z0\n", "G0 X0 Y0 Z0\nG41 D1\n")), "PS1006");
    EXPECT_EQ(alarmsOf(with("G0 X0 Y0 Z0\n", "G0 X0 Y0 Z0\nG93\n")), "PS1006");
    EXPECT_EQ(alarmsOf(with("K0. X10. Y0. Z0.", "K1. X10. Y0. Z0.")), "PS1007") << "the first three knots differ";
    EXPECT_EQ(alarmsOf(with("K0. X5. Y5. Z0.", "K1. X5. Y5. Z0.")), "PS1007 PS1007") << "and decrease";
    EXPECT_EQ(alarmsOf(with("K0. X10. Y0. Z0.", "K0. X10. Y0. Z0.\nK0. X12. Y0. Z0.")), "PS1008")
        << "a fourth equal knot";
    EXPECT_EQ(alarmsOf(with("G0 X0 Y0 Z0", "G0 X1 Y0 Z0")), "PS1009");
    FanucCheckOptions o;
    o.mode = FanucMode::Hpcc;
    EXPECT_EQ(alarmsOf(with("G05 P10000\n", ""), o), "mode");
    o.mmDecimals = 3;
    EXPECT_EQ(alarmsOf(with("K0. X5. Y5. Z0.", "K0. X5.0001 Y5. Z0."), o), "decimals");
    EXPECT_EQ(alarmsOf(with("G1 X12.", "X12.")), "PS1002") << "still in G06.2 mode after the curve";
    EXPECT_EQ(alarmsOf(with("G06.2 P3 K0. X0.", "G91\nG06.2 P3 K0. X1.")), "PS1009")
        << "in G91 the first control point must be a travel of 0";
}

// 10,000 generated programs (fixed seed): arcs, waves and helices of random size and sampling,
// in mm and inch, G90 and G91, some under cutter compensation, written with 2 to 5 decimals.
// Every fanuc export raises no alarm and has no word past the increment; every 25th reads
// back within the tolerance.
TEST(FanucCheck, GeneratedProgramsRaiseNoAlarm)
{
    std::mt19937 rng(30);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::size_t curves = 0;
    for (int i = 0; i < 10000; ++i) {
        const bool inch = u(rng) < 0.2, incremental = u(rng) < 0.15, comp = u(rng) < 0.05;
        const int decimals = 2 + static_cast<int>(u(rng) * 4.0) + (inch ? 1 : 0);
        const int n = 8 + static_cast<int>(u(rng) * 40.0);
        const double r = 2.0 + u(rng) * 48.0, step = 0.2 + u(rng) * 1.5, dz = u(rng) < 0.5 ? 0.0 : u(rng) * 0.2;
        const int shape = static_cast<int>(u(rng) * 3.0);
        const double unit = inch ? 25.4 : 1.0;
        std::string text = std::string(inch ? "G20" : "G21") + " G90 G17\nG0 X0 Y0 Z1\n";
        if (comp)
            text += "G41 D1\n";
        text += "G1 Z0 F" + std::to_string(inch ? 40 : 1000) + "\n";
        if (incremental)
            text += "G91\n";
        double px = 0.0, py = 0.0, pz = 0.0, wx = 0.0, wy = 0.0, wz = 0.0;
        for (int k = 1; k <= n; ++k) {
            const double s = k * step;
            const double x = shape == 0 ? r * std::sin(s / r) : s;
            const double y = shape == 0 ? r * (1.0 - std::cos(s / r)) : shape == 1 ? 0.3 * r * std::sin(s / (0.2 * r)) : 0.0;
            const double z = shape == 2 ? -dz * k - 0.5 * std::sin(s) : -dz * k;
            const double sc = std::pow(10.0, decimals);
            const double ex = std::round(x / unit * sc) / sc, ey = std::round(y / unit * sc) / sc,
                         ez = std::round(z / unit * sc) / sc;
            char line[160];
            if (incremental)
                std::snprintf(line, sizeof line, "G1 X%.*f Y%.*f Z%.*f\n", decimals, ex - wx, decimals, ey - wy, decimals,
                              ez - wz);
            else
                std::snprintf(line, sizeof line, "G1 X%.*f Y%.*f Z%.*f\n", decimals, ex, decimals, ey, decimals, ez);
            text += line;
            wx = ex, wy = ey, wz = ez;
            px = x, py = y, pz = z;
        }
        (void)px, (void)py, (void)pz;
        text += std::string(incremental ? "G90\n" : "") + (comp ? "G40\n" : "") + "G0 Z1\nM30\n";
        auto program = sp::gcode::readProgram(text, {});
        ASSERT_TRUE(program.ok()) << text;
        sp::pipeline::PipelineOptions base;
        base.machine.fanucMode = i % 3 == 0 ? "hpcc" : i % 3 == 1 ? "aicc" : "none";
        base.machine.increment = (i / 3) % 2 == 0 ? "IS-B" : "IS-C";
        const auto o = sp::pipeline::optionsForExport(base, sp::pipeline::OutputFormat::Fanuc, -1);
        const sp::gcode::Program original = *program;
        auto res = sp::pipeline::runPipelineOnProgram(std::move(program).value(), o, nullptr, nullptr);
        ASSERT_TRUE(res.ok()) << text;
        const auto out = sp::pipeline::renderOutput(*res, o, sp::pipeline::OutputFormat::Fanuc, -1);
        FanucCheckOptions co;
        co.mode = o.dialectOptions().fanucMode;
        co.mmDecimals = o.writtenDecimals(false);
        co.inchDecimals = o.writtenDecimals(true);
        const auto check = checkFanucProgram(out.text, co);
        curves += check.curves;
        ASSERT_TRUE(check.findings.empty()) << "program " << i << " line " << check.findings[0].line << ": "
                                            << check.findings[0].alarm << " " << check.findings[0].what << "\n"
                                            << out.text;
        if (comp) {
            EXPECT_EQ(check.curves, 0u) << "no curve under compensation\n" << out.text;
        }
        if (i % 25 == 0) {
            auto back = sp::gcode::readProgram(out.text, {});
            ASSERT_TRUE(back.ok()) << out.text;
            const auto v = sp::pipeline::comparePaths(original, *back, o.tolerance);
            ASSERT_TRUE(v.within(o.tolerance)) << "program " << i << ": " << v.maxDistance() << "\n" << text << "\n"
                                               << out.text;
        }
    }
    std::printf("10000 generated programs: %zu curves checked\n", curves);
    EXPECT_GT(curves, 1000u);
}
