// Fuzz target: an INS study (simulated or on recorded logs), validated as the GUI and the CLI do.
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    return fuzz::study("ins", data, size);
}
