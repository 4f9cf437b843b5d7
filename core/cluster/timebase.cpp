#include "cluster/timebase.h"

#include "common/error.h"
#include "common/output.h"

#include <cfloat>
#include <cmath>
#include <limits>
#include <numeric>

namespace verstak::cluster {

std::optional<Rational> rationalOf(double value, std::int64_t maxDenominator)
{
    if (!std::isfinite(value) || value < 0.0 || value >= 4.5e15)
        return std::nullopt;
    if (value == 0.0)
        return Rational{0, 1};
    // A few ulps: ω/π computed as (0.35·π)/π is within 2 of 0.35.
    const double tolerance = 8.0 * DBL_EPSILON * value;
    // Continued-fraction convergents h/k of value.
    std::int64_t h0 = 0, h1 = 1, k0 = 1, k1 = 0;
    double x = value;
    for (int term = 0; term < 64; ++term)
    {
        const double a = std::floor(x);
        if (a > 9.0e15)
            break;
        const auto ai = static_cast<std::int64_t>(a);
        if (ai != 0 && h1 > (std::numeric_limits<std::int64_t>::max() - h0) / ai)
            break;
        const std::int64_t h = ai * h1 + h0, k = ai * k1 + k0;
        if (k > maxDenominator)
            break;
        if (std::abs(static_cast<double>(h) / static_cast<double>(k) - value) <= tolerance)
            return Rational{h, k};
        h0 = h1, h1 = h, k0 = k1, k1 = k;
        const double fraction = x - a;
        if (fraction <= 0.0)
            break;
        x = 1.0 / fraction;
    }
    return std::nullopt;
}

namespace {

/// lcm(a, b), or 0 when it exceeds `limit`.
std::int64_t boundedLcm(std::int64_t a, std::int64_t b, std::int64_t limit)
{
    const std::int64_t g = std::gcd(a, b);
    const std::int64_t factor = b / g;
    if (a > limit / factor)
        return 0;
    return a * factor;
}

std::string rationalText(const Rational& r)
{
    return r.den == 1 ? std::to_string(r.num) : std::to_string(r.num) + "/" + std::to_string(r.den);
}

} // namespace

TimeBase::TimeBase(const std::vector<TimeQuantity>& quantities)
{
    std::int64_t lcm = 1;
    std::vector<const TimeQuantity*> rounded;
    for (const auto& q : quantities)
    {
        std::int64_t next = q.exact ? boundedLcm(lcm, q.exact->den, kMaxExactTicksPerSecond) : 0;
        if (next == 0)
            rounded.push_back(&q);
        else
            lcm = next;
    }
    perSecond_ = lcm;
    if (rounded.empty())
        return;
    // No exact tick: refine the exact quantities' tick to at least kRoundingTicksPerSecond
    // per second, so they stay exact, and round the others to it.
    exact_ = false;
    perSecond_ = lcm * ((kRoundingTicksPerSecond + lcm - 1) / lcm);
    const double halfTick = 0.5 / static_cast<double>(perSecond_);
    for (const TimeQuantity* q : rounded)
    {
        const double error = std::abs(seconds(ticks(*q)) - q->seconds);
        notes_.push_back(q->what + " = " + formatNumber(q->seconds, 12) + " s " +
                         (q->exact ? "is " + rationalText(*q->exact) + " s, whose denominator does not fit a tick of at most 1/" +
                                         std::to_string(kMaxExactTicksPerSecond) + " s together with the others"
                                   : std::string("is not a rational number of seconds with a denominator ≤ ") +
                                         std::to_string(kMaxDurationDenominator)) +
                         "; rounded to " + formatNumber(seconds(ticks(*q)), 12) + " s (error " +
                         formatNumber(error, 3) + " s ≤ half a tick, " + formatNumber(halfTick, 3) + " s)");
    }
}

std::string TimeBase::tickText() const
{
    return "1/" + std::to_string(perSecond_) + " s" + (exact_ ? " (exact)" : " (rounded: no exact tick)");
}

Ticks TimeBase::ticks(const Rational& seconds) const
{
    if (perSecond_ % seconds.den == 0)
    {
        const std::int64_t factor = perSecond_ / seconds.den;
        if (seconds.num > std::numeric_limits<std::int64_t>::max() / factor)
            throw InputError("time base", "a time of " + rationalText(seconds) + " s does not fit in ticks of 1/" +
                                              std::to_string(perSecond_) + " s");
        return seconds.num * factor;
    }
    const long double t = static_cast<long double>(seconds.num) * static_cast<long double>(perSecond_) /
                          static_cast<long double>(seconds.den);
    return static_cast<Ticks>(std::llround(t));
}

Ticks TimeBase::ticks(const TimeQuantity& quantity) const
{
    if (quantity.exact)
        return ticks(*quantity.exact);
    return static_cast<Ticks>(std::llround(static_cast<long double>(quantity.seconds) * perSecond_));
}

} // namespace verstak::cluster
