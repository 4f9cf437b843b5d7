// Fuzz target: a plain IMU CSV (t_s, gyro rad/s, accel m/s²), as the INS log studies read it.
#include "fuzz_ins_logs.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    return fuzz::refusingBadInput([&] { fuzz::checkImu(verstak::ins::parsePlainImuCsv(fuzz::text(data, size), "fuzz.log")); });
}
