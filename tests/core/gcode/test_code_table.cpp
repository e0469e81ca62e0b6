// The G and M codes the reader knows (code_table.cpp): each code's entry, its name, its group.
#include "core/gcode/code_table.h"

#include <gtest/gtest.h>

using namespace sp::gcode;

// Every code of the table is found as itself; a code the table has not is not found.
TEST(CodeTable, EachCodeIsFoundAsItself)
{
    int found = 0;
    for (int code = 0; code < 10000; ++code)
        if (const GCodeInfo* info = findGCode(code)) {
            EXPECT_EQ(info->code, code);
            EXPECT_NE(info->what, nullptr);
            ++found;
        }
    EXPECT_GT(found, 80);
    EXPECT_EQ(findGCode(123), nullptr); // G12.3
    EXPECT_EQ(findGCode(-10), nullptr);
    EXPECT_EQ(findGCode(100000), nullptr);
}

// LinuxCNC's modal groups, as its conflicts are checked: the motions in group 1, the planes in
// 2, the canned cycles among the motions, G80 a setting that ends them.
TEST(CodeTable, GroupsAndRolesAreLinuxCncs)
{
    for (int g : {0, 10, 20, 30, 810})
        EXPECT_EQ(findGCode(g)->group, 1) << g;
    for (int g : {170, 180, 190})
        EXPECT_EQ(findGCode(g)->group, 2) << g;
    EXPECT_EQ(findGCode(10)->role, GRole::Motion);
    EXPECT_EQ(findGCode(920)->role, GRole::NonModal);
    EXPECT_EQ(findGCode(210)->role, GRole::Setting);
    EXPECT_EQ(findGCode(382)->role, GRole::Refused);
    EXPECT_TRUE(isCannedCycle(810));
    EXPECT_TRUE(isCannedCycle(730));
    EXPECT_FALSE(isCannedCycle(800));
    EXPECT_FALSE(isCannedCycle(10));
}

TEST(CodeTable, NamesAndMCodeGroups)
{
    EXPECT_EQ(gCodeName(382), "G38.2");
    EXPECT_EQ(gCodeName(10), "G1");
    EXPECT_EQ(gCodeName(6420), "G642");
    EXPECT_EQ(mCodeGroup(3), mCodeGroup(5));
    EXPECT_EQ(mCodeGroup(3), 7);
    EXPECT_EQ(mCodeGroup(30), 4);
    EXPECT_EQ(mCodeGroup(150), 10); // a user M code
    EXPECT_EQ(mCodeGroup(201), -1); // printer firmware's: no LinuxCNC group
}
