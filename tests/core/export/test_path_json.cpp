#include "core/export/path_json.h"
#include "core/util/error.h"
#include "core/gcode/reader.h"
#include "core/pipeline/inspection.h"
#include "core/pipeline/pipeline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

using nlohmann::json;
using namespace sp::pipeline;

namespace {
std::string samplePath() { return std::string(SPLINEPOST_SOURCE_DIR) + "/resources/samples/vase.ngc"; }
} // namespace

TEST(PathJson, ReadsBackWhatItWrites)
{
    PipelineOptions o;
    auto r = runPipeline(samplePath(), o);
    ASSERT_TRUE(r.ok());
    const std::string text = sp::exporting::pathToJson(r->program, r->path, o.tolerance, &r->plan);
    auto doc = sp::exporting::readPathJson(text, "vase.path.json");
    ASSERT_TRUE(doc.ok()) << doc.error().message;
    ASSERT_EQ(doc->segments.size(), r->path.segments.size());
    EXPECT_EQ(doc->toleranceMm, o.tolerance);
    for (std::size_t i = 0; i < doc->segments.size(); ++i) {
        const auto& a = doc->segments[i];
        const auto& b = r->path.segments[i];
        ASSERT_EQ(a.type, b.type) << i;
        EXPECT_LT((a.end - b.end).norm(), 1e-12) << i;
        EXPECT_EQ(a.firstLine, b.firstLine);
        if (a.type == sp::fitting::SegmentType::BSpline) {
            EXPECT_EQ(a.spline.knots, r->path.splines[static_cast<std::size_t>(b.spline)].knots);
        }
    }
}

TEST(PathJson, BadDocumentsAreLocated)
{
    auto syntax = sp::exporting::readPathJson("{\"format\": \"splinepost-path\",\n \"version\": 1,\n \"segments\": [}", "p.json");
    ASSERT_FALSE(syntax.ok());
    EXPECT_EQ(syntax.error().code, sp::util::ErrorCode::BadInput);
    ASSERT_EQ(syntax.error().diagnostics.size(), 1u);
    EXPECT_EQ(syntax.error().diagnostics[0].line, 3u);
    const std::string head = "{\"format\": \"splinepost-path\", \"version\": 1, \"segments\": [";
    const char* bad[] = {
        "{\"type\": \"bspline\", \"degree\": 2, \"knots\": [0, 0, 0, 1], \"control_points\": [[0,0,0],[1,0,0],[2,0,0]]}",
        "{\"type\": \"line\", \"start\": [0, 0], \"end\": [1, 0, 0]}",
        "{\"type\": \"circle\"}",
        "{\"type\": \"line\", \"start\": [0, 0, 0], \"end\": [1, 0, 0]}, {\"type\": \"line\", \"start\": [5, 0, 0], \"end\": [6, 0, 0]}",
        "{\"type\": \"arc\", \"start\": [0,0,0], \"end\": [0,0,0], \"center\": [1,0,0], \"plane\": \"XZ\", \"direction\": \"cw\"}",
    };
    for (const char* seg : bad) {
        auto r = sp::exporting::readPathJson(head + seg + "]}", "p.json");
        ASSERT_FALSE(r.ok()) << seg;
        EXPECT_NE(r.error().message.find("segment "), std::string::npos) << r.error().message;
    }
}
