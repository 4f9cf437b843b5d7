// Stand-ins for the hardening issue's shared checks (#13: JsonField::numberIn/integerIn,
// checkWork, runOnThreads, clipForMessage) until they land on main; then every call here
// becomes the shared one and this file goes.
#pragma once

#include "common/error.h"
#include "common/output.h"
#include "io/json.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <thread>
#include <vector>

namespace verstak::prs::pending {

inline constexpr int kMaxThreads = 256;
inline constexpr double kStepLimit = 1e9;

inline double numberIn(const JsonField& f, double lo, double hi)
{
    const double v = f.number();
    if (!(v >= lo && v <= hi))
        f.fail("expected " + formatNumber(lo) + "…" + formatNumber(hi) + ", found " + formatNumber(v, 17));
    return v;
}
inline double numberInOr(const JsonField& o, const std::string& key, double lo, double hi, double fallback)
{
    auto f = o.optional(key);
    return f ? numberIn(*f, lo, hi) : fallback;
}
inline long long integerIn(const JsonField& f, long long lo, long long hi)
{
    const double v = f.number();
    if (v != std::floor(v) || !(v >= static_cast<double>(lo) && v <= static_cast<double>(hi)))
        f.fail("expected an integer " + std::to_string(lo) + "…" + std::to_string(hi) + ", found " + formatNumber(v, 17));
    return static_cast<long long>(v);
}
inline long long integerInOr(const JsonField& o, const std::string& key, long long lo, long long hi, long long fallback)
{
    auto f = o.optional(key);
    return f ? integerIn(*f, lo, hi) : fallback;
}
inline std::string clipForMessage(const std::string& text, std::size_t max = 80)
{
    return text.size() <= max ? text : text.substr(0, max) + "…";
}
inline int resolveThreadCount(int requested)
{
    const int threads = requested > 0 ? requested : static_cast<int>(std::thread::hardware_concurrency());
    return std::clamp(threads, 1, kMaxThreads);
}
inline void runOnThreads(int count, const std::function<void(int)>& work, const std::function<void()>& = {})
{
    std::vector<std::thread> pool;
    for (int t = 1; t < count; ++t)
        pool.emplace_back(work, t);
    work(0);
    for (auto& thread : pool)
        thread.join();
}
inline void checkWork(double estimate, double limit, const std::string& field, const std::string& what, bool allowLarge)
{
    if (!std::isfinite(estimate) || (estimate > limit && !allowLarge))
        throw InputError(field, "the run would need about " + formatNumber(estimate, 3) + " " + what +
                                    ", more than the limit of " + formatNumber(limit, 3));
}

} // namespace verstak::prs::pending
