// Field readers shared by the column study parser's files (core/column/study*.cpp).
#pragma once

#include "common/output.h"
#include "io/json.h"

#include <string>

namespace verstak::column::fields {

inline double positive(const JsonField& f)
{
    const double v = f.number();
    if (!(v > 0.0))
        f.fail("must be positive, got " + formatNumber(v));
    return v;
}

inline double nonNegative(const JsonField& f)
{
    const double v = f.number();
    if (v < 0.0)
        f.fail("must not be negative, got " + formatNumber(v));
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
