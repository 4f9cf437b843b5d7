#include "common/limits.h"

#include "common/error.h"
#include "common/output.h"
#include "io/files.h"

#include <cmath>

namespace verstak {

namespace {

std::string amount(double value, const std::string& what)
{
    if (what == "bytes of memory")
        return formatBytes(value) + " of memory";
    return formatNumber(value, 3) + " " + what;
}

} // namespace

std::string howToAllowLarge()
{
    return "if that is intended, allow large runs (verstak-cli --allow-large; Run › Allow large runs in the workbench)";
}

void checkWork(double estimate, double limit, const std::string& field, const std::string& what, bool allowLarge)
{
    if (!std::isfinite(estimate))
        throw InputError(field, "the run would need an unbounded amount of " + what);
    if (estimate <= limit || allowLarge)
        return;
    const std::string limitText = what == "bytes of memory" ? formatBytes(limit) : formatNumber(limit, 3);
    throw InputError(field, "the run would need about " + amount(estimate, what) + ", more than the limit of " +
                                limitText + "; " + howToAllowLarge());
}

} // namespace verstak
