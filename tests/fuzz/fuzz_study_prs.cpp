// Fuzz target: a PRS study through the JSON parser, the header check and the domain's
// validator (every field's range, the fit of the rollers, the starts and the lead condition).
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    return fuzz::study("prs", data, size);
}
