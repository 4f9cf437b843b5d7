// The plant around the discharge, simulated alongside the current (the temperature and
// optical channels of a simulated run):
//  * the holder's temperature: a first-order lag (thermal_tau_s) towards
//    ambient + heat_factor · Σ w_state · heat_gain_c · p, read by a thermocouple that lags
//    it (sensor_lag_s) at temperature_rate_hz with the ADC's resolution and noise;
//  * the plasma cloud per video frame: maximum diameter Σ w · cloud_mm · √p plus a random
//    pulsation (AR(1) with the state's pulsation_mm and bandwidth), the minimum diameter
//    cloud_ratio times it, each with measurement noise;
//  * the hardening dose E = ∫ p · Σ w · hardening dt and the density increment Δρ_Σ the
//    run gains (Hardness in study.h).
// Both state equations are integrated exactly for the input held over each step, so the
// open-loop response equals its closed form at every reading.
#pragma once

#include "plasma/series.h"
#include "plasma/study.h"

#include <cstdint>
#include <random>
#include <vector>

namespace verstak::plasma {

class ProcessModel
{
public:
    ProcessModel(const Study& study, unsigned seed);

    /// Advance from time() to `t_s` with the states' blend weights and the power scale held.
    void advanceTo(double t_s, const std::vector<double>& weights, double power);
    double time() const { return t_; }

    /// Disturbances: the plasma/surface heats `factor` times more from now on.
    void setHeatFactor(double factor) { heatFactor_ = factor; }
    double heatFactor() const { return heatFactor_; }

    double holderTemperature() const { return holder_; }
    double sensorTemperature() const { return sensor_; }
    /// The thermocouple readings and the cloud diameters so far.
    const TemperatureSeries& temperature() const { return readings_; }
    const DiameterSeries& diameters() const { return frames_; }
    /// E: seconds at power scale 1 in fully hardening states.
    double dose() const { return dose_; }
    double ambient() const { return process_.ambient_c; }
    const Process& parameters() const { return process_; }

private:
    void integrate(double dt, double target);
    void takeReading();
    void takeFrame(const std::vector<double>& weights, double power);

    Process process_;
    std::vector<StateSignature> states_;
    double t_ = 0.0;
    double holder_ = 0.0, sensor_ = 0.0;
    double heatFactor_ = 1.0;
    double dose_ = 0.0;
    std::uint64_t nextReading_ = 0, nextFrame_ = 0;
    double pulsation_ = 0.0;   ///< AR(1) state, unit variance
    TemperatureSeries readings_;
    DiameterSeries frames_;
    std::mt19937_64 rng_;
    std::normal_distribution<double> normal_{0.0, 1.0};
};

/// Δρ_Σ of the Hardness model for a run's dose, heating rate and maximum temperature.
double densityIncrement(const Hardness& model, double dose_s, double rate_c_s, double tmax_c, double ambient_c);

} // namespace verstak::plasma
