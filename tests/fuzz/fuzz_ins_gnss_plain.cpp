// Fuzz target: a plain GNSS CSV (t_s, lat, lon, h, NED velocity), as the INS log studies read it.
#include "fuzz_ins_logs.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    return fuzz::refusingBadInput([&] { fuzz::checkGnss(verstak::ins::parsePlainGnssCsv(fuzz::text(data, size), "fuzz.log")); });
}
