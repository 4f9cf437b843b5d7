// Exact event time for the cluster simulation.
//
// Every duration the simulation adds is a rational number of seconds: operation and
// dwell times and pick/place times are decimals in the study, and a turn over k of n
// ports at ω = (p/q)·π rad/s takes (2πk/n)/ω = 2kq/(np) s. With the tick 1/L s, L the
// least common multiple of all their denominators, every event time is an integer
// number of ticks, sums are exact and "two events at the same instant" means equality —
// not two doubles 1–2 ulps apart (the rotation pitch of the article, (2π/7)/(0.35π) =
// 40/49 s, has no double).
//
// Where a quantity is not such a rational (ω/π irrational, a duration with a denominator
// beyond kMaxDenominator) or L would exceed kMaxExactTicksPerSecond, there is no exact
// tick: the time base then rounds to a tick of at most 1 µs, keeps the exact quantities
// exact, and says which quantities were rounded and by how much (TimeBase::notes). The
// simulation is then exact for the rounded model, which the result says.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace verstak::cluster {

using Ticks = std::int64_t;

struct Rational
{
    std::int64_t num = 0;
    std::int64_t den = 1;  ///< > 0, gcd(num, den) = 1
};

/// The rational p/q with q ≤ maxDenominator closest to `value` when it reproduces it to
/// within a few ulps (a decimal such as 0.35 = 7/20, or ω/π computed as 0.35π/π), else
/// nothing. Only for finite, non-negative values below 2^52.
std::optional<Rational> rationalOf(double value, std::int64_t maxDenominator);

/// Denominators accepted as exact: 10^6 for durations (microsecond decimals), 10^4 for ω/π.
constexpr std::int64_t kMaxDurationDenominator = 1000000;
constexpr std::int64_t kMaxOmegaDenominator = 10000;
/// Beyond this L the exact tick is refused and times are rounded (see above).
constexpr std::int64_t kMaxExactTicksPerSecond = 1000000000;
/// The finest rounding tick when there is no exact one: at least 10^6 ticks per second.
constexpr std::int64_t kRoundingTicksPerSecond = 1000000;

/// A quantity of the study in seconds, exact (rational) or not.
struct TimeQuantity
{
    std::string what;              ///< "tool.clusters[0].robot.pick_s", for the notes
    double seconds = 0.0;          ///< as read
    std::optional<Rational> exact; ///< its exact value, if it is a rational
};

class TimeBase
{
public:
    TimeBase() = default;
    /// Choose the tick for these quantities (see the file comment).
    explicit TimeBase(const std::vector<TimeQuantity>& quantities);

    std::int64_t ticksPerSecond() const { return perSecond_; }
    bool exact() const { return exact_; }
    /// What was rounded and by how much; empty when exact.
    const std::vector<std::string>& notes() const { return notes_; }
    /// "1/49 s" or "1/1000000 s (rounded: ...)".
    std::string tickText() const;

    /// A quantity in ticks: exact when it is a multiple of the tick, else rounded to nearest.
    Ticks ticks(const TimeQuantity& quantity) const;
    Ticks ticks(const Rational& seconds) const;
    double seconds(Ticks t) const { return static_cast<double>(t) / static_cast<double>(perSecond_); }

private:
    std::int64_t perSecond_ = 1;
    bool exact_ = true;
    std::vector<std::string> notes_;
};

} // namespace verstak::cluster
