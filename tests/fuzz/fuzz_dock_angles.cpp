// Fuzz target: a measured-angles CSV (the Dock tab's Import CSV, measured_angles.csv_file).
#include "fuzz_common.h"

#include "dock/study.h"

#include <cmath>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    return fuzz::refusingBadInput([&] {
        for (const auto& row : verstak::dock::parseMeasuredAnglesCsv(fuzz::text(data, size), "fuzz.csv"))
        {
            if (!std::isfinite(row.angles.azimuth) || !std::isfinite(row.angles.elevation))
                std::abort();
            fuzz::mustSerialise(verstak::Json{row.point, row.station});
        }
    });
}
