#include "core/util/error.h"
#include "core/util/expected.h"
#include "core/util/file_io.h"
#include "core/util/number_text.h"
#include "tests/core/temp_path.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

namespace fs = std::filesystem;
using namespace sp::util;

class FileIo : public ::testing::Test {
protected:
    void SetUp() override
    {
        dir = sp::testing::processTempPath("fileio");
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
