#pragma once
// What the export tests build on: programs (a sampled circle or helix, a sampled arc between a
// header and a footer), a program run through the pipeline and rendered in a format, a program
// fitted and written by the G-code writer alone, and the words of a written block.

#include "core/export/dialect.h"
#include "core/export/gcode_writer.h"
#include "core/fitting/fitter.h"
#include "core/gcode/reader.h"
#include "core/pipeline/pipeline.h"
#include "core/pipeline/render_output.h"
#include "core/pipeline/verify.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace sp::test {

using exporting::GcodeDialect;
using pipeline::OutputFormat;

// A program of G1 points along a circle of radius r about (cx, 0) from angle 0 to `sweep`
// [rad], with Z falling by `dz` per point (a helix), optionally in G91.
inline std::string circleProgram(double r, double sweep, int n, double dz = 0.0, bool incremental = false,
                          const char* preamble = "")
{
    std::string t = std::string("G21 G90 G17\nG0 X") + std::to_string(r) + " Y0 Z0\n" + preamble + "G1 F1200\n";
    if (incremental)
        t += "G91\n";
    double px = r, py = 0.0, pz = 0.0;
    for (int k = 1; k <= n; ++k) {
        const double a = sweep * k / n;
        const double x = std::round(r * std::cos(a) * 1e4) / 1e4, y = std::round(r * std::sin(a) * 1e4) / 1e4,
                     z = std::round(-dz * k * 1e4) / 1e4;
        char line[128];
        std::snprintf(line, sizeof line, "G1 X%.4f Y%.4f Z%.4f\n", incremental ? x - px : x, incremental ? y - py : y,
                      incremental ? z - pz : z);
        t += line;
        px = x, py = y, pz = z;
    }
    return t + (incremental ? "G90\n" : "") + "M2\n";
}

struct Export {
    pipeline::PipelineResult result;
    pipeline::RenderedOutput out;
    pipeline::PipelineOptions options;
};

inline Export exportAs(const std::string& text, OutputFormat f, void (*adjust)(pipeline::PipelineOptions&) = nullptr)
{
    pipeline::PipelineOptions base;
    if (adjust)
        adjust(base);
    Export e;
    e.options = pipeline::optionsForExport(base, f, -1);
    auto program = gcode::readProgram(text, {});
    EXPECT_TRUE(program.ok()) << text;
    auto r = pipeline::runPipelineOnProgram(std::move(program).value(), e.options, nullptr, nullptr);
    EXPECT_TRUE(r.ok());
    e.result = std::move(r).value();
    e.out = pipeline::renderOutput(e.result, e.options, f, -1);
    return e;
}

// Reads the export back and measures it against the program.
inline bool readsBackWithin(const Export& e)
{
    auto back = gcode::readProgram(e.out.text, {});
    if (!back.ok()) {
        ADD_FAILURE() << back.error().diagnostics.front().format() << "\n" << e.out.text;
        return false;
    }
    const auto v = pipeline::comparePaths(e.result.program, *back, e.options.tolerance);
    EXPECT_TRUE(v.within(e.options.tolerance)) << v.maxDistance() << " " << v.axisProblem << "\n" << e.out.text;
    return v.within(e.options.tolerance);
}

inline std::size_t count(const std::string& text, const std::string& what)
{
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
        ++n;
    return n;
}

inline std::string arcProgram(bool inch)
{
    // A finely sampled arc, written as G01, between a header and a footer of other blocks.
    std::string t = "%\nO0042 (TEST)\n";
    t += inch ? "G20 G90 G17\n" : "G21 G90 G17\n";
    t += "T1 M6\nS10000 M3\nG0 X0 Y0 Z1\nG1 Z0 F300\n";
    const double r = inch ? 0.4 : 10.0;
    for (int i = 1; i <= 120; ++i) {
        const double a = i * 3.14159265358979 / 120.0;
        char buf[96];
        std::snprintf(buf, sizeof buf, "%sX%.4f Y%.4f Z%.4f\n", i == 1 ? "G1 " : "", r - r * std::cos(a),
                      r * std::sin(a), -0.001 * i * (inch ? 0.04 : 1.0));
        t += buf;
    }
    t += "(finish)\nX0 Y0\nG0 Z1\nM5\nM30\n%\n";
    return t;
}

struct Exported {
    gcode::Program program;
    fitting::FittedPath path;
    exporting::GcodeWriteResult out;
    std::vector<std::string> lines;
};

inline Exported exportProgram(const std::string& text, GcodeDialect dialect)
{
    Exported e;
    auto p = gcode::readProgram(text, {});
    EXPECT_TRUE(p.ok());
    e.program = std::move(p).value();
    fitting::FitOptions fo;
    fo.tolerance = 0.0099; // room for the 4-decimal rounding of the output, as the pipeline leaves
    fo.arcs = false;       // the spline writers' tests; arcs have theirs in test_arc_chain.cpp
    e.path = std::move(fitting::fitProgram(e.program, machine::MachineProfile{}, fo).value());
    exporting::GcodeWriteOptions go;
    go.dialect = dialect;
    go.headerComment = "test header";
    e.out = exporting::writeGcode(e.program, e.path, go);
    std::istringstream in(e.out.text);
    for (std::string l; std::getline(in, l);)
        e.lines.push_back(l);
    return e;
}

inline std::map<char, double> wordsOf(const std::string& line)
{
    std::map<char, double> w;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (c >= 'A' && c <= 'Z') {
            std::size_t used = 0;
            const double v = std::stod(line.substr(i + 1), &used);
            w[c] = v;
            i += used;
        }
    }
    return w;
}

} // namespace sp::test
