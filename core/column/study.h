// Column study: the two-stage vacuum rectification of a MEA/DEA/TEA mixture
// (spec/column.md), its control scheme and the disturbance scenario.
// Plain data plus parseStudy() (field-named InputError) and toJson() (same format back).
//
// Units in the file and here: flows kmol/h, fractions mol/mol, column pressure kPa,
// steam pressure MPa (absolute), holdups kmol, times s, reboiler U·A kW/K.
#pragma once

#include "io/json.h"

#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace verstak::column {

inline constexpr double kNoLimit = std::numeric_limits<double>::quiet_NaN();

/// One packed column (a "stage" of the plant in the article's sense).
struct ColumnSpec
{
    std::string name;                   ///< "Stage 1 — MEA overhead"
    double packingHeight_m = 4.0;
    double hetp_m = 0.5;                ///< equivalent stages N = round(height / HETP)
    int feedStage = 4;                  ///< 1-based from the top, 1..N
    double pressure_kPa = 2.7;          ///< top pressure set-point (uniform in the column: no pressure drop)
    double stageHoldup_kmol = 0.3;      ///< liquid holdup of one equivalent stage at its design flow
    double drumHoldup_kmol = 2.0;       ///< reflux drum holdup at 50 % level
    double reboilerHoldup_kmol = 4.0;   ///< reboiler holdup at 50 % level
    double reboilerUA_kW_per_K = 15.0;  ///< jacket heat-transfer coefficient × area
    double steamHeader_MPa = 2.5;       ///< steam valve fully open → jacket at this pressure
    double xdTarget = 0.997;            ///< light-key set-point in the distillate
    double xwTarget = 0.002;            ///< light-key set-point in the bottoms
    double refluxRatio = 1.0;           ///< α at start (P5 moves it within [alphaMin, alphaMax])
    double alphaMin = 0.3;
    double alphaMax = 5.0;
    double distillateMax_kmol_h = 40.0; ///< valve capacities (100 % open)
    double refluxMax_kmol_h = 80.0;
    double bottomsMax_kmol_h = 40.0;
};

/// A time-varying disturbance added to one feed signal of stage 1.
struct Disturbance
{
    enum class Kind { Step, Ramp, Sine, Noise, Table };
    std::string signal;                 ///< "F" (kmol/h), "x_MEA" or "x_DEA" (mol/mol; TEA = 1 − MEA − DEA)
    Kind kind = Kind::Step;
    double start_s = 0.0;               ///< step/ramp/sine/noise begin here
    double end_s = kNoLimit;            ///< ramp end (required), sine/noise end (NaN = never)
    double amplitude = 0.0;             ///< step height, ramp total change, sine amplitude, noise σ
    double period_s = 3600.0;           ///< sine period; noise correlation time (knot spacing)
    unsigned seed = 1;                  ///< noise
    std::vector<std::pair<double, double>> table; ///< scripted (t_s, added value), linear, held at the ends
};

struct Scenario
{
    double duration_s = 8.0 * 3600.0;
    double feed_kmol_h = 20.0;          ///< stage 1 feed flow before disturbances
    double feedMEA = 0.60;              ///< mole fractions before disturbances
    double feedDEA = 0.30;
    std::vector<Disturbance> disturbances;
};

/// Transmitters: first-order lag plus seeded Gaussian noise (σ relative for flows and
/// pressures, absolute for analysers and levels).
struct Instruments
{
    unsigned seed = 7;
    double flowLag_s = 2.0;
    double flowNoise = 0.005;           ///< relative σ
    double pressureLag_s = 3.0;
    double pressureNoise = 0.002;       ///< relative σ
    double levelLag_s = 5.0;
    double levelNoise = 0.2;            ///< %, absolute σ
    double analyzerLag_s = 60.0;        ///< composition analysers (AT)
    double analyzerNoise = 1e-4;        ///< mol/mol, absolute σ
    double temperatureLag_s = 10.0;
};

/// PID tuning as written in the study ("loops": {"PC-101": {...}}); every loop has a default.
struct LoopTuning
{
    double kp = 1.0;                    ///< ≥ 0; the loop's direction (direct/reverse) is fixed by its role
    double ti_s = 0.0;                  ///< 0 = no integral action
    double td_s = 0.0;
    std::string mode;                   ///< "manual", "auto", "cascade"; empty = the scheme's default
};

/// P4: the fuzzy deviation regulator (fuzzylite). Inputs "Xd" and "Xw" are the light-key
/// deviations from their set-points divided by xdScale / xwScale, clipped to [−1, 1], with
/// terms low / ok / high. Output "dD" in [−1, 1] with terms decrease_much, decrease, hold,
/// increase, increase_much; the regulator integrates it: ΔD += gain · dD · Ts / 60, so
/// `gain` is kmol/h per minute at full output, ΔD bounded to ±deltaMax; while dD = 0 the
/// correction decays towards M4's own D with time constant bleed_s.
struct FuzzySpec
{
    std::vector<std::string> rules;     ///< fuzzylite rule text, e.g. "if Xd is low and Xw is ok then dD is decrease"
    double xdScale = 0.003;
    double xwScale = 0.003;
    double gain = 0.1;
    double deltaMax_kmol_h = 4.0;
    double bleed_s = 1800.0;            ///< while dD = 0, ΔD decays to 0 with this time constant (0 = never)
};

struct Study
{
    std::string name;
    std::string description;
    std::vector<ColumnSpec> columns;    ///< exactly 2: [0] MEA overhead, [1] DEA overhead / TEA bottoms
    Scenario scenario;
    Instruments instruments;
    FuzzySpec fuzzy;
    std::map<std::string, LoopTuning> loops;                     ///< overrides by loop tag
    std::map<std::string, std::pair<double, double>> limits;     ///< regulation band by tag (NaN = open side)
    double sample_s = 1.0;              ///< controller sampling period
    double record_s = 30.0;             ///< batch run: series decimation
    double violationHold_s = 0.0;       ///< a violation ends once the value has stayed back inside this long
    double relativeTolerance = 1e-6;    ///< CVODE
    double absoluteTolerance = 1e-9;
};

/// Stage 1 feed at time t: flow F (kmol/h) and the MEA, DEA fractions, disturbances
/// added to the base values (not clipped: parseStudy() rejects scenarios that leave the
/// physical range within the duration).
void feedAt(const Scenario& scenario, double t, double& F, double& xMEA, double& xDEA);

/// The default rule base (also what the example studies carry).
std::vector<std::string> defaultFuzzyRules();

/// Validate and read a study; InputError names the field ("columns[1].hetp_m: …",
/// "fuzzy.rules[2]: …", "columns[0]: xd_target must exceed xw_target"), prefixed by source.
Study parseStudy(const verstak::Json& json, const std::string& source);
/// The study in the format parseStudy() reads.
verstak::Json toJson(const Study& study);

} // namespace verstak::column
