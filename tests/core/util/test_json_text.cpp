// JSON text to a document (json_text.cpp): what parses, and where each error is.
#include "core/util/json_text.h"

#include <gtest/gtest.h>

using sp::util::parseJsonText;

namespace {

sp::util::Diagnostic errorOf(const std::string& text)
{
    auto j = parseJsonText(text, "m.json");
    EXPECT_FALSE(j.ok()) << text;
    if (j.ok() || j.error().diagnostics.empty())
        return {};
    EXPECT_EQ(j.error().code, sp::util::ErrorCode::BadInput);
    return j.error().diagnostics.front();
}

} // namespace

TEST(JsonText, ParsesADocumentWithNestedObjects)
{
    auto j = parseJsonText("{\"a\": {\"b\": [1, 2.5]}, \"c\": \"x\"}", "m.json");
    ASSERT_TRUE(j.ok()) << j.error().message;
    EXPECT_EQ((*j)["a"]["b"][1].get<double>(), 2.5);
    EXPECT_EQ((*j)["c"], "x");
}

// A syntax error names the file, the line and the column of the byte the parser stopped at.
TEST(JsonText, ASyntaxErrorHasItsLineAndColumn)
{
    const auto d = errorOf("{\n  \"a\": 1,\n  \"b\": ]\n}");
    EXPECT_EQ(d.file, "m.json");
    EXPECT_EQ(d.line, 3u);
    EXPECT_EQ(d.column, 8u);
    EXPECT_NE(d.message.find("invalid JSON"), std::string::npos) << d.message;
}

// A key given twice in one object is refused at its second place; the same key in two
// different objects is not a repetition.
TEST(JsonText, AKeyGivenTwiceIsRefusedWhereItIsRepeated)
{
    const auto d = errorOf("{\"a\": 1,\n \"b\": {\"a\": 2},\n \"a\": 3}");
    EXPECT_EQ(d.line, 3u);
    EXPECT_EQ(d.column, 2u);
    EXPECT_NE(d.message.find("\"a\" is given twice"), std::string::npos) << d.message;
    EXPECT_TRUE(parseJsonText("{\"a\": {\"a\": 1}, \"b\": {\"a\": 2}}", "m.json").ok());
}

// Well-formed text the document cannot hold (a number beyond a double) is an error, not a throw.
TEST(JsonText, ANumberBeyondADoubleIsAnError)
{
    const auto d = errorOf("{\"a\": 1e999}");
    EXPECT_NE(d.message.find("invalid JSON"), std::string::npos) << d.message;
}
