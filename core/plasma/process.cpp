#include "plasma/process.h"

#include <algorithm>
#include <cmath>

namespace verstak::plasma {
namespace {
constexpr double kTwoPi = 6.283185307179586;
}

ProcessModel::ProcessModel(const Study& study, unsigned seed)
    : process_(study.process), states_(study.states), rng_(0x9e3779b97f4a7c15ull ^ (std::uint64_t(seed) * 7919ull + 3))
{
    holder_ = sensor_ = process_.ambient_c;
}

void ProcessModel::integrate(double dt, double target)
{
    // Exact for a target held over dt: holder T → target with τ, sensor S → T with τs.
    const double tau = process_.thermal_tau_s, lag = process_.sensor_lag_s;
    const double eT = std::exp(-dt / tau);
    const double T0 = holder_ - target;
    holder_ = target + T0 * eT;
    if (lag <= 0) {
        sensor_ = holder_;
        return;
    }
    const double eS = std::exp(-dt / lag);
    const double S0 = sensor_ - target;
    // S(t) − target = S0 e^{−t/τs} + T0 τ/(τ − τs) (e^{−t/τ} − e^{−t/τs}); the limit τs → τ is T0 (t/τ) e^{−t/τ}.
    const double coupling = std::abs(tau - lag) > 1e-9 * tau ? T0 * tau / (tau - lag) * (eT - eS) : T0 * dt / tau * eT;
    sensor_ = target + S0 * eS + coupling;
}

void ProcessModel::takeReading()
{
    double v = sensor_ + process_.temperature_noise_c * normal_(rng_);
    if (process_.temperature_resolution_c > 0)
        v = std::round(v / process_.temperature_resolution_c) * process_.temperature_resolution_c;
    readings_.t_s.push_back(t_);
    readings_.temperature_c.push_back(v);
}

void ProcessModel::takeFrame(const std::vector<double>& w, double power)
{
    double mode = 0, ratio = 0, sd = 0, corner = 0, wsum = 0;
    for (std::size_t s = 0; s < w.size() && s < states_.size(); ++s) {
        mode += w[s] * states_[s].cloud_mm;
        ratio += w[s] * states_[s].cloud_ratio;
        sd += w[s] * states_[s].pulsation_mm;
        corner += w[s] * states_[s].pulsation_hz;
        wsum += w[s];
    }
    if (wsum > 0) {
        ratio /= wsum;
        corner /= wsum;
    }
    const double a = std::exp(-kTwoPi * std::max(corner, 1e-3) / process_.frames_per_s);
    pulsation_ = a * pulsation_ + std::sqrt(1.0 - a * a) * normal_(rng_);
    const double noise = process_.diameter_noise_mm;
    const double dmax = std::max(0.0, mode * std::sqrt(std::max(power, 0.0)) + sd * pulsation_ + noise * normal_(rng_));
    const double dmin = std::clamp(ratio * dmax + noise * normal_(rng_), 0.0, dmax);
    frames_.t_s.push_back(t_);
    frames_.max_mm.push_back(dmax);
    frames_.min_mm.push_back(dmin);
}

void ProcessModel::advanceTo(double t_end, const std::vector<double>& w, double power)
{
    double gain = 0, hardening = 0;
    for (std::size_t s = 0; s < w.size() && s < states_.size(); ++s) {
        gain += w[s] * states_[s].heat_gain_c;
        hardening += w[s] * states_[s].hardening;
    }
    const double target = process_.ambient_c + heatFactor_ * gain * power;
    const double readingStep = 1.0 / process_.temperature_rate_hz, frameStep = 1.0 / process_.frames_per_s;
    while (t_ < t_end) {
        // Events on absolute grids (no drift): the next reading and the next frame.
        const double reading = double(nextReading_) * readingStep, frame = double(nextFrame_) * frameStep;
        const double next = std::min({reading, frame, t_end});
        if (next > t_) {
            integrate(next - t_, target);
            dose_ += (next - t_) * power * hardening;
            t_ = next;
        }
        if (t_ >= reading) {
            takeReading();
            ++nextReading_;
        }
        if (t_ >= frame) {
            takeFrame(w, power);
            ++nextFrame_;
        }
    }
}

double densityIncrement(const Hardness& m, double dose_s, double rate_c_s, double tmax_c, double ambient_c)
{
    const double exposure = 1.0 - std::exp(-std::max(dose_s, 0.0) / m.dose_s);
    return m.k * exposure / (1.0 + std::max(rate_c_s, 0.0) / m.rate_scale_c_s + std::max(tmax_c - ambient_c, 0.0) / m.temperature_scale_c);
}

} // namespace verstak::plasma
