#include "common/output.h"

#include <cmath>
#include <cstdio>

namespace verstak {

std::string formatNumber(double value, int digits)
{
    if (!std::isfinite(value))
        return std::isnan(value) ? "n/a" : (value > 0 ? "inf" : "-inf");
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
    return buffer;
}

} // namespace verstak
