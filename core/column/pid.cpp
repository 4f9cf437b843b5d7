#include "column/pid.h"

#include <algorithm>
#include <cmath>

namespace verstak::column {

Pid::Pid(Tuning tuning, bool directAction, double opLow, double opHigh)
    : tuning_(tuning), direct_(directAction), low_(opLow), high_(opHigh)
{
}

double Pid::update(double sp, double pv, double dt_s)
{
    if (!primed_)
        lastPv_ = pv;
    const double p = proportional(sp, pv);
    if (tuning_.td_s > 0.0) {
        // D on the measurement through a first-order filter with time constant Td/N, N = 10.
        const double tf = tuning_.td_s / 10.0;
        const double raw = -(direct_ ? -1.0 : 1.0) * tuning_.kp * tuning_.td_s * (pv - lastPv_) / dt_s;
        const double a = dt_s / (tf + dt_s);
        derivative_ += a * (raw - derivative_);
    } else {
        derivative_ = 0.0;
    }
    lastPv_ = pv;
    primed_ = true;
    if (tuning_.ti_s > 0.0)
        integral_ += tuning_.kp * error(sp, pv) * dt_s / tuning_.ti_s;
    const double unclamped = p + integral_ + derivative_;
    output_ = std::clamp(unclamped, low_, high_);
    // Anti-windup: the integral never carries the output beyond its limit.
    if (unclamped != output_)
        integral_ = output_ - p - derivative_;
    return output_;
}

void Pid::track(double op, double sp, double pv)
{
    output_ = std::clamp(op, low_, high_);
    derivative_ = 0.0;
    lastPv_ = pv;
    primed_ = true;
    integral_ = output_ - proportional(sp, pv);
}

void Pid::setTuning(Tuning tuning, double sp, double pv)
{
    tuning_ = tuning;
    integral_ = output_ - proportional(sp, pv) - derivative_;
}

void Pid::setLimits(double opLow, double opHigh)
{
    low_ = opLow;
    high_ = opHigh;
    output_ = std::clamp(output_, low_, high_);
}

} // namespace verstak::column
