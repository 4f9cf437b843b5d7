// Simulated INS errors and their measurements: the true error state integrated along a
// trajectory by the nonlinear model (or, for filter-consistency tests, by the exact
// discrete linear model) with the true sensor errors, and INS-minus-GNSS velocity
// measurements at the GNSS rate outside the outages. Reproducible from the seed.
#pragma once

#include "ins/discretise.h"
#include "ins/trajectory.h"

#include <cstdint>
#include <utility>
#include <vector>

namespace verstak::ins {

enum class TruthModel
{
    Nonlinear, ///< RK4 of the nonlinear model + sensor noise (the default)
    Linear     ///< x_(k+1) = Φ x_k + w_k, w ~ N(0, Qd): exactly what a KF assumes
};

struct GnssSpec
{
    double period = 1.0;          ///< s between fixes; 0 = no aiding
    double velocityNoise = 0.1;   ///< m/s, 1σ per axis
    std::vector<std::pair<double, double>> outages; ///< [start, end) in s
    bool available(double t) const;
};

template <class Model>
struct Measurement
{
    std::size_t step = 0;                         ///< index into the time grid
    Eigen::Matrix<double, Model::M, 1> z;
};

template <class Model>
struct Simulation
{
    double step = 0.01;                           ///< s
    std::vector<TrajectoryPoint> trajectory;      ///< per step
    std::vector<ModelContext> context;            ///< per step
    std::vector<typename Model::State> truth;     ///< true error state per step
    std::vector<Measurement<Model>> measurements; ///< in time order
};

struct SimulationSpec
{
    double duration = 350.0;  ///< s
    double step = 0.01;       ///< s (100 Hz)
    TrajectorySpec trajectory;
    SensorGrade truth;
    TruthModel truthModel = TruthModel::Nonlinear;
    GnssSpec gnss;
    std::uint64_t seed = 1;
};

/// Steps of the time grid: round(duration / step).
std::size_t stepCount(const SimulationSpec& spec);

template <class Model>
Simulation<Model> simulate(const Model& truthModel, const SimulationSpec& spec, const typename Model::State& x0,
                           std::uint64_t seed);

/// The model context (g, R, accelerations, tan φ) at a trajectory point.
ModelContext contextAt(const TrajectoryPoint& p);

} // namespace verstak::ins
