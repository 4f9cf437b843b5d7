// Fuzz target: any bytes through the study JSON parser (numbers out of range, nesting,
// UTF-8, syntax errors with line/column) and, if accepted, back through the writer.
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    return fuzz::refusingBadInput([&] { fuzz::mustSerialise(verstak::parseJson(fuzz::text(data, size), "fuzz.json")); });
}
