#include "core/util/huge_pages.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

// The VmFlags line of the mapping of /proc/self/smaps that holds address `at` ("" if none).
std::string vmFlagsAt(std::uintptr_t at)
{
    std::ifstream smaps("/proc/self/smaps");
    std::string line;
    bool inside = false;
    while (std::getline(smaps, line)) {
        std::uintptr_t lo = 0, hi = 0;
        char dash = 0;
        std::istringstream head(line);
        if (head >> std::hex >> lo >> dash >> hi && dash == '-') {
            inside = lo <= at && at < hi;
            continue;
        }
        if (inside && line.rfind("VmFlags:", 0) == 0)
            return line;
    }
    return {};
}

bool transparentHugePagesOnRequest()
{
    std::ifstream f("/sys/kernel/mm/transparent_hugepage/enabled");
    std::string modes;
    std::getline(f, modes);
    return modes.find("[madvise]") != std::string::npos || modes.find("[always]") != std::string::npos;
}

} // namespace

// A large buffer is advised whole (its 2 MiB-aligned interior gets the kernel's "hg" flag), a
// small one is left alone, and the contents are what was written either way.
TEST(HugePages, AdvisesLargeBuffersAndKeepsTheirContents)
{
    if (!transparentHugePagesOnRequest())
        GTEST_SKIP() << "transparent huge pages are not available on request here";
    std::vector<std::uint32_t> big;
    big.reserve(std::size_t{16} << 20 >> 2); // 16 MiB
    sp::util::adviseHugePagesFor(big);
    for (std::uint32_t i = 0; i < big.capacity(); ++i)
        big.push_back(i * 2654435761u);
    const std::uintptr_t interior =
        (reinterpret_cast<std::uintptr_t>(big.data()) + (std::uintptr_t{4} << 20)) & ~((std::uintptr_t{2} << 20) - 1);
    EXPECT_NE(vmFlagsAt(interior).find(" hg"), std::string::npos) << vmFlagsAt(interior);
    for (std::uint32_t i = 0; i < big.size(); i += 4099)
        ASSERT_EQ(big[i], i * 2654435761u);

    std::vector<std::uint32_t> small(1000, 7u);
    sp::util::adviseHugePagesFor(small);
    EXPECT_EQ(vmFlagsAt(reinterpret_cast<std::uintptr_t>(small.data())).find(" hg"), std::string::npos);
    EXPECT_EQ(small[999], 7u);
}

// Whether the tunable the user started the program with asks for the heap on huge pages.
TEST(HugePages, HeapAskedOnlyByATunableOtherThanZero)
{
    using sp::util::heapHugePagesAsked;
    EXPECT_TRUE(heapHugePagesAsked("glibc.malloc.hugetlb=1"));
    EXPECT_TRUE(heapHugePagesAsked("x=2:glibc.malloc.hugetlb=2"));
    EXPECT_FALSE(heapHugePagesAsked("glibc.malloc.hugetlb=0"));
    EXPECT_FALSE(heapHugePagesAsked("glibc.malloc.hugetlb="));
    EXPECT_FALSE(heapHugePagesAsked("glibc.malloc.trim_threshold=1"));
    EXPECT_FALSE(heapHugePagesAsked(nullptr));
}
