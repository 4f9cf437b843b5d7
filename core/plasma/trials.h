// The temperature and optical channels of hardening experiments (trials), and the article's
// comparison across them: each trial's heating rate V_heat and T_max, its cloud-diameter
// statistics (pulsations, R_pl, M_d, distribution laws with goodness of fit) and the
// optical spectrum; across trials Δρ_Σ against V_heat and T_max (least-squares lines and
// the regression on both), M_d and R_pl against them.
#pragma once

#include "common/progress.h"
#include "plasma/channels.h"
#include "plasma/process.h"
#include "plasma/series.h"
#include "plasma/study.h"

#include <optional>
#include <string>
#include <vector>

namespace verstak::plasma {

struct TrialResult
{
    std::string name;
    std::string origin;              ///< "imported", "frames", "simulated run", "closed loop"
    std::optional<TemperatureSeries> temperature;
    std::optional<Heating> heating;
    std::optional<DiameterSeries> diameters;
    int framesPerSecond = 25;
    std::optional<Pulsations> maxStats; ///< of the maximum diameter (the article's M_d, R_pl)
    std::optional<Pulsations> minStats; ///< of the minimum diameter, when measured
    std::vector<double> opticalFrequency_hz, opticalAmplitude_mm; ///< spectrum of the maximum diameter
    double densityIncrement = std::numeric_limits<double>::quiet_NaN();
    bool modelledDensity = false;    ///< Δρ_Σ from the simulator's hardness model, not measured
    std::string frameNote;           ///< frames: how many, threshold, scale
};

/// The statistics of series already in memory (the simulated run, the closed loop).
TrialResult analyseSeries(const std::string& name, const std::string& origin, std::optional<TemperatureSeries> temperature,
                          std::optional<DiameterSeries> diameters, double densityIncrement, bool modelled);

/// The channels a simulated run produced (its thermocouple readings and cloud frames),
/// with Δρ_Σ from the hardness model. Throws InputError naming `name` when the run is too
/// short for a heating rate or for one second of frames.
TrialResult analyseSimulated(const std::string& name, const std::string& origin, const ProcessModel& model, const Hardness& hardness);

/// A trial of the study: its series read (files relative to `studyPath`) or its frames
/// measured, then analysed. Errors name the trial's field or the file and line.
TrialResult analyseTrial(const Trial& trial, std::size_t index, const Study& study, const std::string& studyPath, Progress& progress);

/// Least-squares line y = a + b x (with R²) over the points where both are finite.
struct LineFit
{
    double intercept = 0, slope = 0, r2 = 0;
    std::size_t points = 0;
    bool valid = false;
};
LineFit fitLine(const std::vector<double>& x, const std::vector<double>& y);

struct Comparison
{
    std::vector<double> rate, tmax, density, mode, range; ///< per trial (NaN where missing)
    std::vector<std::string> names;
    LineFit densityOnRate, densityOnTmax, modeOnRate, modeOnTmax, rangeOnRate, rangeOnTmax;
    std::optional<Regression> densityRegression; ///< Δρ_Σ = b0 + b1 V_heat + b2 T_max (needs ≥ 4 trials)
    std::string regressionNote;                   ///< why there is none
};
Comparison compareTrials(const std::vector<TrialResult>& trials);

} // namespace verstak::plasma
