// Fuzz target: an RTKLIB-style converted IMU file (_sf.csv), as the INS log studies read it.
#include "fuzz_ins_logs.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    return fuzz::refusingBadInput([&] { fuzz::checkImu(verstak::ins::parseSfCsv(fuzz::text(data, size), "fuzz.log")); });
}
