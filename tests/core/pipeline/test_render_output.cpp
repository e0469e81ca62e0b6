// Formats and what is rendered in them (render_output.cpp): names, suffixes, the options an
// export runs with, the compression figures.
#include "core/export/dialect.h"
#include "core/gcode/reader.h"
#include "core/pipeline/render_output.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

using namespace sp;
using pipeline::OutputFormat;

namespace {

std::vector<OutputFormat> everyFormat()
{
    std::vector<OutputFormat> all{OutputFormat::Json, OutputFormat::Setpoints};
    for (const exporting::Dialect& d : exporting::dialects())
        all.push_back(pipeline::formatOf(d.id));
    return all;
}

} // namespace

// Every format has one name that parses back to it and one suffix; the lists name them all.
TEST(RenderOutput, EachFormatHasANameThatParsesBackAndASuffix)
{
    std::set<std::string> names, suffixes;
    for (OutputFormat f : everyFormat()) {
        const std::string name = pipeline::outputFormatName(f);
        OutputFormat back{};
        ASSERT_TRUE(pipeline::parseOutputFormat(name, back)) << name;
        EXPECT_EQ(back, f) << name;
        EXPECT_TRUE(names.insert(name).second) << name;
        EXPECT_TRUE(suffixes.insert(pipeline::outputSuffix(f)).second) << name;
        EXPECT_NE(pipeline::outputFormatNames().find(name), std::string::npos) << name;
        EXPECT_NE(pipeline::outputFormatList().find(name), std::string::npos) << name;
    }
    OutputFormat unused{};
    EXPECT_FALSE(pipeline::parseOutputFormat("heidenhain", unused));
}

// A G-code export is fitted for its dialect at the decimals asked; JSON and setpoints keep
// full precision and no dialect.
TEST(RenderOutput, AnExportRunsForItsDialectAndDecimals)
{
    const pipeline::PipelineOptions base;
    const auto fanuc = pipeline::optionsForExport(base, OutputFormat::Fanuc, 3);
    ASSERT_TRUE(fanuc.representFor.has_value());
    EXPECT_EQ(*fanuc.representFor, exporting::GcodeDialect::Fanuc);
    EXPECT_EQ(fanuc.exportDecimals, 3);
    EXPECT_FALSE(fanuc.exportDefaultDecimals);
    EXPECT_TRUE(pipeline::optionsForExport(base, OutputFormat::Fanuc, -1).exportDefaultDecimals);
    for (OutputFormat f : {OutputFormat::Json, OutputFormat::Setpoints}) {
        const auto o = pipeline::optionsForExport(fanuc, f, 3);
        EXPECT_FALSE(o.representFor.has_value());
        EXPECT_EQ(o.exportDecimals, -1);
    }
}

// The compression of an export: the program's motion blocks and bytes against the output's,
// and Douglas–Peucker's blocks; its ratios are 0 where there is no output.
TEST(RenderOutput, CompressionCountsTheProgramAndTheOutput)
{
    std::string text = "G21 G90\nG0 X0 Y0 Z5\nG1 Z0 F600\n";
    for (int k = 1; k <= 200; ++k)
        text += "X" + std::to_string(k * 0.1) + " Y0\n";
    const pipeline::PipelineOptions o = pipeline::optionsForExport({}, OutputFormat::LinuxCnc, -1);
    auto program = gcode::readProgram(text, {});
    ASSERT_TRUE(program.ok());
    auto r = pipeline::runPipelineOnProgram(std::move(program).value(), o, nullptr, nullptr);
    ASSERT_TRUE(r.ok()) << r.error().message;
    const pipeline::RenderedOutput out = pipeline::renderOutput(*r, o, OutputFormat::LinuxCnc, -1);
    const pipeline::Compression c = pipeline::compression(*r, out.blocks, out.text.size());
    EXPECT_EQ(c.inputBlocks, 201u); // the plunge and the 200 lines (G1/G2/G3 blocks that move)
    EXPECT_EQ(c.outputBlocks, out.blocks);
    EXPECT_LE(c.outputBlocks, 4u) << out.text;
    EXPECT_LE(c.douglasPeuckerBlocks, 4u);
    EXPECT_GT(c.blockRatio(), 60.0);
    EXPECT_EQ(c.blockRatio(), double(c.inputBlocks) / double(c.outputBlocks));
    EXPECT_EQ(pipeline::Compression{}.blockRatio(), 0.0);
    EXPECT_EQ(pipeline::Compression{}.byteRatio(), 0.0);
}
