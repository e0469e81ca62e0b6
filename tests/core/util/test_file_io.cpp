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
#include <iterator>
#include <optional>
#include <random>
#include <thread>

#include <sys/stat.h>

namespace fs = std::filesystem;
using namespace sp::util;

namespace {
// All a FIFO's writer writes, read until it closes.
std::optional<std::string> readFifo(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}
} // namespace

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

// A regular file is replaced whole and keeps its mode; a read-only one is refused; a symlink is
// written through to its target; a FIFO is written straight (file_io.h).
TEST_F(FileIo, ReplacedFilesKeepTheirModeAndReadOnlyOnesAreRefused)
{
    const std::string path = (dir / "out.nc").string();
    std::ofstream(path) << "old";
    fs::permissions(path, fs::perms::owner_read | fs::perms::owner_write);
    ASSERT_TRUE(writeFileAtomically(path, "new").ok());
    EXPECT_EQ(*readFile(path), "new");
    EXPECT_EQ(fs::status(path).permissions() & fs::perms::all, fs::perms::owner_read | fs::perms::owner_write);
    fs::permissions(path, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
    auto r = writeFileAtomically(path, "newer");
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("read-only"), std::string::npos) << r.error().message;
    EXPECT_EQ(*readFile(path), "new");
}

TEST_F(FileIo, ASymlinkIsWrittenThroughAndAFifoStraight)
{
    const fs::path target = dir / "target.nc", link = dir / "link.nc";
    std::ofstream(target) << "old";
    fs::create_symlink("target.nc", link);
    ASSERT_TRUE(writeFileAtomically(link.string(), "through").ok());
    EXPECT_TRUE(fs::is_symlink(link));
    EXPECT_EQ(*readFile(target.string()), "through");
    EXPECT_TRUE(sameFile(link.string(), target.string()));
    EXPECT_FALSE(sameFile(link.string(), (dir / "other.nc").string()));
    EXPECT_TRUE(sameFile((dir / "new.nc").string(), (dir / "." / "new.nc").string())) << "not there yet";

    const std::string fifo = (dir / "fifo").string();
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    EXPECT_TRUE(isStreamPath(fifo));
    EXPECT_TRUE(isStreamPath("-"));
    EXPECT_FALSE(isStreamPath(target.string()));
    std::string got;
    std::thread reader([&] { got = *readFifo(fifo); });
    EXPECT_TRUE(writeFileAtomically(fifo, "straight").ok());
    reader.join();
    EXPECT_EQ(got, "straight");
    EXPECT_EQ(fs::status(fifo).type(), fs::file_type::fifo);
    std::size_t files = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir))
        ++files;
    EXPECT_EQ(files, 3u) << "a temporary file was left behind";
}
