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

TEST(Expected, HoldsValueOrError)
{
    Expected<int> v(3);
    ASSERT_TRUE(v.ok());
    EXPECT_EQ(*v, 3);
    Expected<int> e(makeError(ErrorCode::BadInput, "nope"));
    ASSERT_FALSE(e.ok());
    EXPECT_EQ(e.error().code, ErrorCode::BadInput);
}
