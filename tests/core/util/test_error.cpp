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
