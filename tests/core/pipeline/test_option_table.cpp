#include "core/pipeline/option_table.h"
#include "tests/core/temp_path.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <set>

using namespace sp;
using pipeline::OptionSpec;
using pipeline::OptionType;

namespace {

const OptionSpec& option(const char* name)
{
    const OptionSpec* o = pipeline::findOption(name);
    EXPECT_NE(o, nullptr) << name;
    static const OptionSpec none{};
    return o ? *o : none;
}

} // namespace

TEST(OptionTable, NamesAreUniqueAndEveryOptionHasHelp)
{
    std::set<std::string> names;
    std::set<char> shortNames;
    for (const OptionSpec& o : pipeline::optionTable()) {
        EXPECT_TRUE(names.insert(o.name).second) << o.name;
        if (o.shortName) {
            EXPECT_TRUE(shortNames.insert(o.shortName).second) << o.shortName;
        }
        EXPECT_GT(std::string(o.help).size(), 10u) << o.name;
        EXPECT_EQ(o.type == OptionType::Flag, std::string(o.valueName).empty()) << o.name;
    }
    EXPECT_GE(names.size(), 30u);
}

TEST(OptionTable, EveryNumberDefaultLiesInItsRange)
{
    // The defaults come from PipelineOptions{}: a range that refuses them would be a table error.
    pipeline::PipelineOptions defaults;
    for (const OptionSpec& o : pipeline::optionTable()) {
        if (!o.field || *o.defaultText)
            continue;
        const double* v = o.field(defaults);
        for (int i = 0; i < (o.type == OptionType::Triple ? 3 : 1); ++i) {
            EXPECT_GE(v[i] / o.scale, o.min) << o.name;
            EXPECT_LE(v[i] / o.scale, o.max) << o.name;
        }
    }
    EXPECT_EQ(pipeline::optionDefault(option("acc")), "3000,3000,1000");
    EXPECT_EQ(pipeline::optionDefault(option("feed")), "6000");
    EXPECT_EQ(pipeline::optionDefault(option("period")), "1");
    EXPECT_NE(pipeline::optionHelp(option("feed")).find("Default: 6000 mm/min."), std::string::npos);
}

TEST(OptionTable, NumbersAreReadInTheirUnitWithinTheirRange)
{
    pipeline::PipelineOptions o;
    EXPECT_EQ(pipeline::applyOption(option("feed"), "3000", o), "");
    EXPECT_DOUBLE_EQ(o.machine.maxFeed, 50.0) << "mm/min to mm/s";
    EXPECT_EQ(pipeline::applyOption(option("period"), "0.5", o), "");
    EXPECT_DOUBLE_EQ(o.machine.period, 0.0005) << "ms to s";
    for (const char* bad : {"0", "-3", "abc", "1e400", "nan", "12x", ""}) {
        const std::string why = pipeline::applyOption(option("feed"), bad, o);
        EXPECT_NE(why.find("--feed needs a number of mm/min from 1 to"), std::string::npos) << bad << ": " << why;
    }
    EXPECT_DOUBLE_EQ(o.machine.maxFeed, 50.0) << "a refused value changes nothing";
}

TEST(OptionTable, ATripleNeedsThreeNumbersEachInRange)
{
    pipeline::PipelineOptions o;
    EXPECT_EQ(pipeline::applyOption(option("acc"), "2000,1500,800", o), "");
    EXPECT_DOUBLE_EQ(o.machine.acceleration.y(), 1500.0);
    EXPECT_NE(pipeline::applyOption(option("acc"), "1,2", o).find("three numbers"), std::string::npos);
    EXPECT_NE(pipeline::applyOption(option("acc"), "1,2,3,4", o).find("three numbers"), std::string::npos);
    const std::string zero = pipeline::applyOption(option("acc"), "0,0,0", o);
    EXPECT_NE(zero.find("(not '0')"), std::string::npos) << zero;
    EXPECT_EQ(zero.find(';'), std::string::npos) << "one problem, named once: " << zero;
    EXPECT_DOUBLE_EQ(o.machine.acceleration.x(), 2000.0) << "unchanged unless all three are valid";
}

TEST(OptionTable, WordsAndFlagsSetTheirOptions)
{
    pipeline::PipelineOptions o;
    EXPECT_EQ(pipeline::applyOption(option("arcs"), "off", o), "");
    EXPECT_FALSE(o.arcs);
    EXPECT_NE(pipeline::applyOption(option("arcs"), "maybe", o).find("on or off"), std::string::npos);
    EXPECT_EQ(pipeline::applyOption(option("optimize"), "time", o), "");
    EXPECT_EQ(o.optimize, pipeline::Optimize::Time);
    EXPECT_EQ(pipeline::applyOption(option("direction"), "30", o), "");
    EXPECT_DOUBLE_EQ(o.raster.angleDeg, 30.0);
    EXPECT_NE(pipeline::applyOption(option("direction"), "z", o), "");
    EXPECT_EQ(pipeline::applyOption(option("check-setpoints"), "", o), "");
    EXPECT_TRUE(o.checkSetpoints);
}

TEST(OptionTable, TheManPageListsEveryOptionOnce)
{
    const std::string man = pipeline::manPageOptions();
    for (const OptionSpec& o : pipeline::optionTable()) {
        std::string name;
        for (const char* c = o.name; *c; ++c)
            name += *c == '-' ? std::string("\\-") : std::string(1, *c);
        const std::string head = "\\-\\-" + name + (*o.valueName ? " \"" : "\n");
        const std::size_t at = man.find(head);
        EXPECT_NE(at, std::string::npos) << o.name;
        EXPECT_EQ(man.find(head, at + 1), std::string::npos) << o.name;
    }
}

TEST(PipelineOptions, EachProblemIsNamedOnce)
{
    // The fitting options repeat the machine's bounds; their problems are not named twice.
    pipeline::PipelineOptions o;
    o.machine.acceleration = {0.0, 0.0, 0.0};
    const std::string why = o.validate();
    std::size_t n = 0;
    for (std::size_t at = why.find("axis X"); at != std::string::npos; at = why.find("axis X", at + 1))
        ++n;
    EXPECT_EQ(n, 1u) << why;
}

TEST(OptionTable, MachineProfileValuesAreCheckedAgainstTheOptionsRanges)
{
    sp::machine::MachineProfile m;
    EXPECT_EQ(pipeline::machineProfileProblems(m), "") << "the built-in profile is within every range";
    m.acceleration.y() = 0.5;
    m.maxFeed = 2e7 / 60.0;
    m.period = 2.0; // 2000 ms
    const std::string why = pipeline::machineProfileProblems(m);
    EXPECT_NE(why.find("acceleration_mm_s2 0.5 is outside 1 to 1000000 mm/s^2"), std::string::npos) << why;
    EXPECT_NE(why.find("max_feed_mm_min 20000000 is outside"), std::string::npos) << why;
    EXPECT_NE(why.find("sampling_period_ms 2000 is outside 0.01 to 1000 ms"), std::string::npos) << why;
    EXPECT_EQ(why.find("alpha"), std::string::npos) << why;
    // The file reader refuses such a profile, naming the file.
    const std::string path = sp::testing::processTempPath("range_profile.json").string();
    {
        std::FILE* f = std::fopen(path.c_str(), "w");
        ASSERT_NE(f, nullptr);
        std::fputs("{\"format\": \"splinepost-machine\", \"version\": 1, \"alpha\": 500}\n", f);
        std::fclose(f);
    }
    const auto r = pipeline::readCheckedMachineProfile(path);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, sp::util::ErrorCode::InvalidOptions);
    EXPECT_NE(r.error().message.find("alpha 500 is outside 0.1 to 100"), std::string::npos) << r.error().message;
    std::remove(path.c_str());
}

// An option of the machine profile and its JSON key are one field: the value given to the
// option and the same number under the key in a profile file set the same record, in the unit
// both take, and every key an option names is a field of the profile.
TEST(OptionTable, AMachineOptionAndItsProfileKeySetTheSameField)
{
    int checked = 0;
    for (const OptionSpec& s : pipeline::optionTable()) {
        if (s.profile == nullptr)
            continue;
        ASSERT_EQ(machine::findProfileField(s.profile->key), s.profile) << s.name;
        if (s.type == OptionType::Word)
            continue;
        const double x = s.min + 0.37 * (std::min(s.max, s.min + 100.0) - s.min);
        char number[64];
        std::snprintf(number, sizeof number, "%.17g", x);
        const std::string value = s.type == OptionType::Triple ? std::string(number) + "," + number + "," + number
                                                                : std::string(number);
        pipeline::PipelineOptions byOption;
        ASSERT_EQ(pipeline::applyOption(s, value, byOption), "") << s.name;
        const std::string json = std::string(R"({"format": "splinepost-machine", "version": 1, ")") + s.profile->key +
                                 "\": " + (s.type == OptionType::Triple ? "[" + value + "]" : value) + "}";
        auto byKey = machine::parseMachineProfile(json, "p.json");
        ASSERT_TRUE(byKey.ok()) << s.name << ": " << byKey.error().message;
        EXPECT_EQ(machine::machineProfileToJson(*byKey), machine::machineProfileToJson(byOption.machine)) << s.name;
        EXPECT_NE(machine::machineProfileToJson(*byKey), machine::machineProfileToJson(machine::MachineProfile{}))
            << s.name;
        ++checked;
    }
    EXPECT_GE(checked, 7); // acc, feed, alpha, break-length, period, chord-error, arc-segment-mm
}
