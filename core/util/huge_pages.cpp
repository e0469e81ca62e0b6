#include "core/util/huge_pages.h"

#include <cstdint>
#include <cstring>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace sp::util {

void adviseHugePages(void* data, std::size_t bytes)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
    if (data == nullptr || bytes < 2 * kHuge)
        return;
    const auto begin = reinterpret_cast<std::uintptr_t>(data);
    const std::uintptr_t first = (begin + kHuge - 1) & ~(kHuge - 1);
    const std::uintptr_t last = (begin + bytes) & ~(kHuge - 1);
    if (last > first)
        (void)madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#else
    (void)data;
    (void)bytes;
#endif
}

bool heapHugePagesAsked(const char* tunables)
{
    if (tunables == nullptr)
        return false;
    constexpr const char* kSet = "glibc.malloc.hugetlb=";
    const char* at = std::strstr(tunables, kSet);
    return at != nullptr && at[std::strlen(kSet)] != '\0' && at[std::strlen(kSet)] != '0';
}

} // namespace sp::util
