#include "core/machine/machine_profile.h"

#include <gtest/gtest.h>

using namespace sp::machine;

TEST(MachineProfile, DefaultsAreValidAndRoundTrip)
{
    const MachineProfile d;
    EXPECT_EQ(d.validate(), "");
    auto back = parseMachineProfile(machineProfileToJson(d), "p.json");
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_NEAR(back->maxFeed, d.maxFeed, 1e-12);
    EXPECT_NEAR(back->acceleration.z(), d.acceleration.z(), 1e-12);
    EXPECT_NEAR(back->period, d.period, 1e-15);
}

TEST(MachineProfile, ReadsUnitsAsDocumented)
{
    auto p = parseMachineProfile(R"({"format": "splinepost-machine", "version": 1,
        "acceleration_mm_s2": [2000, 2000, 1000], "max_feed_mm_min": 10000,
        "sampling_period_ms": 2})",
                                 "m.json");
    ASSERT_TRUE(p.ok()) << p.error().message;
    EXPECT_NEAR(p->maxFeed, 10000.0 / 60.0, 1e-12);
    EXPECT_NEAR(p->period, 0.002, 1e-15);
    EXPECT_NEAR(p->acceleration.x(), 2000.0, 1e-12);
}

TEST(MachineProfile, SyntaxErrorHasLineAndColumn)
{
    auto p = parseMachineProfile("{\n  \"alpha\": 4,\n  \"max_feed_mm_min\": ,\n}", "m.json");
    ASSERT_FALSE(p.ok());
    ASSERT_EQ(p.error().diagnostics.size(), 1u);
    EXPECT_EQ(p.error().diagnostics[0].line, 3u);
    EXPECT_GT(p.error().diagnostics[0].column, 1u);
}

TEST(MachineProfile, UnknownFieldsAndBadValuesAreErrors)
{
    auto typo = parseMachineProfile(R"({"acceleraton_mm_s2": [1, 2, 3]})", "m.json");
    ASSERT_FALSE(typo.ok());
    EXPECT_NE(typo.error().message.find("unknown field 'acceleraton_mm_s2'"), std::string::npos);

    auto neg = parseMachineProfile(R"({"acceleration_mm_s2": [1000, -2, 3]})", "m.json");
    ASSERT_FALSE(neg.ok());
    EXPECT_EQ(neg.error().code, sp::util::ErrorCode::InvalidOptions);
    EXPECT_NE(neg.error().message.find("acceleration of axis Y"), std::string::npos);

    auto shape = parseMachineProfile(R"({"acceleration_mm_s2": [1000, 2]})", "m.json");
    ASSERT_FALSE(shape.ok());
    EXPECT_NE(shape.error().message.find("three numbers"), std::string::npos);
}

TEST(MachineProfile, ANumberTooLargeForJsonIsABadInputNotACrash)
{
    // Found by fuzzing: nlohmann throws out_of_range, not parse_error, for this.
    auto p = sp::machine::parseMachineProfile("{\"alpha\": 1E1111111111}", "big.json");
    ASSERT_FALSE(p.ok());
    EXPECT_EQ(p.error().code, sp::util::ErrorCode::BadInput);
    EXPECT_NE(p.error().message.find("big.json"), std::string::npos);
}

// A key given twice is refused at its second place; a value of the wrong type names its key;
// feeds and axis velocities are taken as the command line takes them (1 to 10,000,000 mm/min).
TEST(MachineProfile, DuplicateKeysWrongTypesAndTinyFeedsAreNamed)
{
    auto twice = parseMachineProfile("{\"max_feed_mm_min\": 6000,\n \"max_feed_mm_min\": 3000}", "p.json");
    ASSERT_FALSE(twice.ok());
    ASSERT_FALSE(twice.error().diagnostics.empty());
    EXPECT_EQ(twice.error().diagnostics.front().line, 2u);
    EXPECT_NE(twice.error().message.find("\"max_feed_mm_min\" is given twice"), std::string::npos)
        << twice.error().message;
    for (const char* text : {R"({"name": 3})", R"({"velocity_mm_min": [1000, "fast", 1000]})"}) {
        auto typed = parseMachineProfile(text, "p.json");
        ASSERT_FALSE(typed.ok());
        EXPECT_EQ(typed.error().message.find("type_error"), std::string::npos) << typed.error().message;
        EXPECT_NE(typed.error().message.find("' must be"), std::string::npos) << typed.error().message;
    }
    for (const char* text : {R"({"rapid_feed_mm_min": 1e-7})", R"({"velocity_mm_min": [1e-7, 6000, 6000]})",
                             R"({"max_feed_mm_min": 2e7})"}) {
        auto slow = parseMachineProfile(text, "p.json");
        ASSERT_FALSE(slow.ok()) << text;
        EXPECT_NE(slow.error().message.find("from 1 to 10000000 mm/min"), std::string::npos) << slow.error().message;
    }
}
