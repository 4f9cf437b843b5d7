// Fuzz target: the raw IMU CSV with its RTKLIB time-tag file. The input is the tag file's
// length (first byte × 8 + 76, so that most inputs hold a header and whole records), the
// tag bytes, then the CSV.
#include "fuzz_ins_logs.h"

#include <algorithm>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    if (size == 0)
        return 0;
    const std::size_t tagSize = std::min<std::size_t>(size - 1, 76 + 8 * static_cast<std::size_t>(data[0]));
    const std::string tag = fuzz::text(data + 1, tagSize);
    const std::string csv = fuzz::text(data + 1 + tagSize, size - 1 - tagSize);
    return fuzz::refusingBadInput([&] { fuzz::checkImu(verstak::ins::parseRawImuCsv(csv, tag, "fuzz.csv", "fuzz.tag")); });
}
