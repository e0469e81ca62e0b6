#pragma once
/// @file Large buffers on huge pages where the system allows it.
///
/// A buffer of tens of megabytes filled once (the planner's pieces of a long program) costs
/// one page fault per 4 KiB on first touch, and in a virtual machine each fault is several
/// microseconds: on this project's machine the faults of a 60,000-line relief took as long as
/// planning it. Where transparent huge pages are enabled "on request" (Linux's
/// /sys/kernel/mm/transparent_hugepage/enabled = madvise, Debian's default), asking for them
/// makes the 2 MiB-aligned interior of the buffer one fault per 2 MiB. Elsewhere this does
/// nothing.

#include <cstddef>
#include <string>

namespace sp::util {

/// Advises the kernel that [data, data + bytes) will be used whole; only buffers of at least
/// 4 MiB are advised (smaller ones hold no aligned huge page worth the request). Best effort: no
/// error is reported, and the memory is the same either way.
void adviseHugePages(void* data, std::size_t bytes);

/// The same for the storage a std::vector has reserved.
template <typename Vector>
void adviseHugePagesFor(Vector& v)
{
    adviseHugePages(static_cast<void*>(v.data()), v.capacity() * sizeof(typename Vector::value_type));
}

/// The whole heap on huge pages: glibc's malloc does it when started with
/// GLIBC_TUNABLES=glibc.malloc.hugetlb=1 (glibc 2.35 and later; it then advises every part of
/// the heap it maps). On this project's machine that halves the page faults of a run and makes
/// the bear's planning a quarter faster. A tunable is read only when a program starts, so the
/// program starts itself again with it (main()). This says with what GLIBC_TUNABLES value, from
/// its present value `current` (nullptr: unset), the first line of
/// /sys/kernel/mm/transparent_hugepage/enabled `thpEnabled`, glibc's version ("2.36") and the
/// opt-out SPLINEPOST_HEAP_HUGE_PAGES (nullptr: unset); empty where the heap is left as it is:
/// huge pages not given on request (under "always" the heap has them already, under "never"
/// it cannot), a glibc without the tunable, the tunable set already (the user's choice stands,
/// and a program started again does not start again), or the opt-out "0".
/// Whether GLIBC_TUNABLES (nullptr: unset) asks for the heap on huge pages (glibc.malloc.hugetlb
/// set to anything but 0).
bool heapHugePagesAsked(const char* tunables);

std::string heapHugePageTunables(const char* current, const std::string& thpEnabled, const std::string& glibcVersion,
                                 const char* optOut);

} // namespace sp::util
