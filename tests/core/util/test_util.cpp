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

TEST(Diagnostic, FormatsGnuStyle)
{
    Diagnostic d{Diagnostic::Severity::Error, "a.ngc", 12, 7, "bad"};
    EXPECT_EQ(d.format(), "a.ngc:12:7: error: bad");
    d.severity = Diagnostic::Severity::Warning;
    d.column = 0;
    EXPECT_EQ(d.format(), "a.ngc:12: warning: bad");
}

TEST(Expected, HoldsValueOrError)
{
    Expected<int> v(3);
    ASSERT_TRUE(v.ok());
    EXPECT_EQ(*v, 3);
    Expected<int> e(makeError(ErrorCode::BadInput, "nope"));
    ASSERT_FALSE(e.ok());
    EXPECT_EQ(e.error().code, ErrorCode::BadInput);
}

class FileIo : public ::testing::Test {
protected:
    void SetUp() override
    {
        dir = fs::temp_directory_path() / ("splinepost_fileio_" + std::to_string(::getpid()));
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }
    fs::path dir;
};

TEST_F(FileIo, AtomicWriteReplacesAndLeavesNoTemporary)
{
    const std::string path = (dir / "out.json").string();
    ASSERT_TRUE(writeFileAtomically(path, "one").ok());
    ASSERT_TRUE(writeFileAtomically(path, "two").ok());
    EXPECT_EQ(*readFile(path), "two");
    std::size_t files = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir))
        ++files;
    EXPECT_EQ(files, 1u) << "a temporary file was left behind";
}

TEST_F(FileIo, RefusesToOverwriteTheInput)
{
    const std::string input = (dir / "in.ngc").string();
    std::ofstream(input) << "G1 X1\n";
    auto r = writeFileAtomically(input, "clobbered", input);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ErrorCode::OutputNotWritable);
    EXPECT_EQ(*readFile(input), "G1 X1\n");
}

TEST_F(FileIo, UnwritableFolderIsAnError)
{
    auto r = writeFileAtomically((dir / "missing" / "out.json").string(), "x");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ErrorCode::OutputNotWritable);
}

TEST_F(FileIo, MissingInputIsInputMissing)
{
    auto r = readFile((dir / "nothing.ngc").string());
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ErrorCode::InputMissing);
}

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
