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

/// Whether GLIBC_TUNABLES (nullptr: unset) asks for glibc's heap on huge pages
/// (glibc.malloc.hugetlb set to anything but 0; glibc 2.35 and later then advise every part of
/// the heap they map). A tunable is read only when a program starts, so it is the user's to set
/// (the man page says how); the report says whether it was.
bool heapHugePagesAsked(const char* tunables);

} // namespace sp::util
