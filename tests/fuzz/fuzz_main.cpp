// libFuzzer entry point; the target is chosen at compile time (SPLINEPOST_FUZZ_TARGET).
#include "tests/fuzz/fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    return sp::fuzz::SPLINEPOST_FUZZ_TARGET(data, size);
}
