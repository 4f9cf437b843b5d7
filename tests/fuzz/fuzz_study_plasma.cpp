// Fuzz target: a plasma study through the JSON parser, the header check and the domain's
// validator (states, schedule, process, trials, supervisor).
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    return fuzz::study("plasma", data, size);
}
