#include "core/util/error.h"
#include "core/util/expected.h"
#include "core/util/file_io.h"
#include "core/util/number_text.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

namespace fs = std::filesystem;
using namespace sp::util;

TEST(NumberText, FixedDecimalsWritesWhatPrintfWrites)
{
    // The whole-number fast path against printf of the rounded value, trailing zeros dropped.
    auto reference = [](double v, int decimals, bool keepPoint) {
        const double scale = std::pow(10.0, decimals);
        double r = std::round(v * scale) / scale;
        if (r == 0.0)
            r = 0.0;
        char buf[400];
        std::snprintf(buf, sizeof buf, "%.*f", decimals, r);
        std::string s(buf);
        if (s.find('.') != std::string::npos) {
            while (s.back() == '0')
                s.pop_back();
            if (!keepPoint && s.back() == '.')
                s.pop_back();
        }
        return s;
    };
    EXPECT_EQ(sp::util::fixedDecimals(12.5, 4, false), "12.5");
    EXPECT_EQ(sp::util::fixedDecimals(3.0, 4, true), "3.");
    EXPECT_EQ(sp::util::fixedDecimals(-0.00001, 4, true), "0.");
    EXPECT_EQ(sp::util::fixedDecimals(-2.00004, 4, false), "-2");
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int k = 0; k < 200000; ++k) {
        const double v = unit(rng) * std::pow(10.0, static_cast<int>(rng() % 16) - 6);
        const int decimals = static_cast<int>(rng() % 10);
        const bool keepPoint = rng() % 2 == 0;
        ASSERT_EQ(sp::util::fixedDecimals(v, decimals, keepPoint), reference(v, decimals, keepPoint))
            << v << " to " << decimals << " decimals";
    }
}
