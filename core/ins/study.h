// An INS study: a simulated scenario (model, trajectory, true sensor grade, GNSS) and
// the filters run on it (assumed sensor grade, discretisation, estimators and their
// settings). Parsed from JSON with errors that name the field.
#pragma once

#include "ins/estimators.h"
#include "ins/logstudy.h"
#include "ins/simulator.h"
#include "io/json.h"

#include <optional>
#include <string>
#include <vector>

namespace verstak::ins {

enum class ModelKind
{
    Channel,
    Platform
};

struct InitialErrors
{
    double velocity = 0.0; ///< m/s
    double tilt = 0.0;     ///< rad
    double azimuth = 0.0;  ///< rad (platform model)
};

struct Study
{
    std::string name;
    std::string description;
    ModelKind model = ModelKind::Platform;
    SimulationSpec simulation;
    InitialErrors initialErrors;        ///< the true ones
    bool drawInitialErrors = false;     ///< draw them from the filter's initial covariance
    // What the filters assume.
    SensorGrade filterGrade;
    InitialErrors filterSigma;          ///< 1σ of the initial covariance
    double filterVelocityNoise = 0.1;   ///< m/s, the filters' R
    Discretisation discretisation = Discretisation::Euler;
    std::vector<EstimatorSpec> estimators;
    int monteCarloRuns = 1;
    double outputRate = 10.0;           ///< Hz of the stored time series
    /// A study on recorded logs instead of a simulation (the root has "log").
    std::optional<LogStudy> log;
};

Study parseStudy(const Json& json, const std::string& source);
/// Total filter steps of a study (steps × estimators × runs): its work estimate.
double studyWork(const Study& study);

} // namespace verstak::ins
