// The setpoint stream as CSV (setpoints_csv.cpp): one row per sampling period, each the
// stream's setpoint as printed, in pieces the sink may refuse.
#include "core/export/setpoints_csv.h"
#include "core/planning/planner.h"
#include "tests/core/planning/pieces.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

using namespace sp;

namespace {

planning::Plan lineFromRest(double length, double feed)
{
    auto plan = planning::planPieces({sp::testing::quadratic({0, 0, 0}, {length / 2, 0, 0}, {length, 0, 0}, feed)},
                                     sp::testing::bounds({2000, 2000, 1000}));
    EXPECT_TRUE(plan.ok());
    return std::move(plan).value();
}

std::vector<std::vector<double>> rowsOf(const std::string& csv)
{
    std::istringstream in(csv);
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "t,x,y,z,speed,ax,ay,az");
    std::vector<std::vector<double>> rows;
    while (std::getline(in, line)) {
        std::vector<double> row;
        std::istringstream cells(line);
        for (std::string c; std::getline(cells, c, ',');)
            row.push_back(std::strtod(c.c_str(), nullptr));
        EXPECT_EQ(row.size(), 8u) << line;
        rows.push_back(row);
    }
    return rows;
}

} // namespace

// Every period one row, from rest at the start to rest at the end, the columns in their units
// and the stream's decimals: time and positions to the micrometre, no "-0" for a zero.
TEST(SetpointsCsv, OneRowPerPeriodFromStartToEnd)
{
    const double period = 0.001;
    const planning::Plan plan = lineFromRest(20.0, 100.0);
    const std::string csv = exporting::setpointsToCsv(plan, period);
    const auto rows = rowsOf(csv);
    ASSERT_EQ(rows.size(), interpolation::setpointCount(plan, period));
    for (std::size_t k = 0; k < rows.size(); ++k)
        ASSERT_NEAR(rows[k][0], std::min(k * period, plan.time), 5e-7) << k;
    EXPECT_EQ(rows.front()[1], 0.0);
    EXPECT_NEAR(rows.back()[1], 20.0, 5e-7);
    EXPECT_EQ(rows.front()[4], 0.0);
    EXPECT_EQ(rows.back()[4], 0.0);
    double top = 0.0;
    for (const auto& r : rows) {
        top = std::max(top, r[4]);
        EXPECT_LE(std::abs(r[5]), 2000.0 * (1 + 1e-6) + 0.005);
        EXPECT_EQ(r[2], 0.0);
        EXPECT_EQ(r[3], 0.0);
    }
    EXPECT_NEAR(top, 100.0, 1e-4);
    EXPECT_EQ(csv.find("-0.0000,"), std::string::npos);
    EXPECT_EQ(csv.find(",-0.00\n"), std::string::npos);
    EXPECT_EQ(csv.find(",-0.00,"), std::string::npos);
}

// The CSV goes to the sink in pieces as it is made; a sink that refuses a piece stops the
// stream, which says it is incomplete.
TEST(SetpointsCsv, ARefusingSinkStopsTheStream)
{
    const planning::Plan plan = lineFromRest(200.0, 50.0); // ~4 s: about 4000 rows, 200 KB
    std::string whole;
    std::size_t pieces = 0;
    const auto all = exporting::writeSetpointsCsv(plan, 0.001, [&](std::string_view piece) {
        whole.append(piece);
        ++pieces;
        return true;
    });
    EXPECT_TRUE(all.complete);
    EXPECT_GT(pieces, 1u);
    EXPECT_EQ(whole, exporting::setpointsToCsv(plan, 0.001));
    EXPECT_EQ(all.stats.points, rowsOf(whole).size());
    std::size_t offered = 0;
    const auto refused = exporting::writeSetpointsCsv(plan, 0.001, [&](std::string_view) {
        ++offered;
        return false;
    });
    EXPECT_FALSE(refused.complete);
    EXPECT_EQ(offered, 1u);
}
