// Range-checked study fields for the INS studies: the error names the field and the range.
#pragma once

#include "common/output.h"
#include "io/json.h"

#include <string>

namespace verstak::ins {

/// A number in [lo, hi].
inline double numberIn(const JsonField& f, double lo, double hi)
{
    const double v = f.number();
    if (v < lo || v > hi)
        f.fail("expected " + formatNumber(lo, 6) + "…" + formatNumber(hi, 6) + ", found " + formatNumber(v, 6));
    return v;
}

/// parent[key] in [lo, hi], or `fallback` if absent.
inline double optionalIn(const JsonField& parent, const std::string& key, double fallback, double lo, double hi)
{
    auto f = parent.optional(key);
    return f ? numberIn(*f, lo, hi) : fallback;
}

/// An integer in [lo, hi].
inline int integerIn(const JsonField& f, int lo, int hi)
{
    const int v = f.integer();
    if (v < lo || v > hi)
        f.fail("expected " + std::to_string(lo) + "…" + std::to_string(hi) + ", found " + std::to_string(v));
    return v;
}

} // namespace verstak::ins
