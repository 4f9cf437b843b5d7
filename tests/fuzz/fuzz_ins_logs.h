// What the INS log fuzz targets share: an accepted log has finite, increasing times and
// finite values, or the parser refused it with an InputError.
#pragma once

#include "fuzz_common.h"

#include "ins/logs.h"

#include <cmath>
#include <cstdlib>

namespace fuzz {

inline void checkImu(const verstak::ins::ImuLog& log)
{
    for (std::size_t i = 0; i < log.samples.size(); ++i)
    {
        const auto& s = log.samples[i];
        if (!std::isfinite(s.t) || !s.gyro.allFinite() || !s.accel.allFinite() || (i > 0 && !(s.t > log.samples[i - 1].t)))
            std::abort();
    }
}

inline void checkGnss(const verstak::ins::GnssLog& log)
{
    for (std::size_t i = 0; i < log.fixes.size(); ++i)
    {
        const auto& f = log.fixes[i];
        if (!std::isfinite(f.t) || !std::isfinite(f.lat) || !std::isfinite(f.lon) || !std::isfinite(f.h) ||
            !f.v.allFinite() || (i > 0 && !(f.t > log.fixes[i - 1].t)))
            std::abort();
    }
}

} // namespace fuzz
