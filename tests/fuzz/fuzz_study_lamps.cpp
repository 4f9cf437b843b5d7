// Fuzz target: a lamps study through the JSON parser, the header check and the domain's validator.
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    return fuzz::study("lamps", data, size);
}
