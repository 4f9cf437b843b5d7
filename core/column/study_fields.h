// Field readers shared by the column study parser's files (core/column/study*.cpp).
#pragma once

#include "common/output.h"
#include "io/json.h"

#include <string>

namespace verstak::column::fields {

/// No flow, holdup, time constant, gain or area of this plant comes near 10⁶ in its unit;
/// values beyond (1e308) only overflow the model into NaN (issue 13).
constexpr double kMaxValue = 1e6;
/// The longest scenario (30 days) and the finest controller sample.
constexpr double kMaxDuration_s = 30 * 86400.0;
constexpr double kMinSample_s = 0.01;

inline double positive(const JsonField& f, double max = kMaxValue)
{
    const double v = f.number();
    if (!(v > 0.0))
        f.fail("must be positive, got " + formatNumber(v));
    if (v > max)
        f.fail("expected at most " + formatNumber(max) + ", got " + formatNumber(v));
    return v;
}

inline double nonNegative(const JsonField& f, double max = kMaxValue)
{
    const double v = f.number();
    if (v < 0.0)
        f.fail("must not be negative, got " + formatNumber(v));
    if (v > max)
        f.fail("expected at most " + formatNumber(max) + ", got " + formatNumber(v));
    return v;
}

inline double fraction(const JsonField& f)
{
    const double v = f.number();
    if (!(v > 0.0 && v < 1.0))
        f.fail("must be a mole fraction strictly between 0 and 1, got " + formatNumber(v));
    return v;
}

inline double optionalPositive(const JsonField& object, const std::string& key, double fallback)
{
    return object.has(key) ? positive(object[key]) : fallback;
}

inline double optionalNonNegative(const JsonField& object, const std::string& key, double fallback)
{
    return object.has(key) ? nonNegative(object[key]) : fallback;
}

/// A name usable in signal names ("x_<name>") and tags: letters, digits, '_' and '-'.
inline std::string identifier(const JsonField& f)
{
    const std::string s = f.string();
    if (s.empty() || s.size() > 32)
        f.fail("expected a name of 1 to 32 characters");
    for (char c : s)
        if (!((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-'))
            f.fail("'" + s + "': use letters, digits, '_' or '-' only");
    return s;
}

} // namespace verstak::column::fields
