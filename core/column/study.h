// Column study: a plant of one or several columns in series separating a mixture of any
// number of components (spec/column.md; the article's two-stage vacuum rectification of
// MEA/DEA/TEA is the default), its control scheme and the scenario: closed loop (the
// article's two schemes on the disturbances) or open loop (step/pulse/PRBS experiments
// with the composition loops in manual, gain-matrix identification).
// Plain data plus parseStudy() (field-named InputError) and toJson() (same format back).
//
// Units in the file and here: flows kmol/h, fractions mol/mol, column pressure kPa,
// steam pressure MPa (absolute), holdups kmol, times s, reboiler U·A kW/K.
#pragma once

#include "column/mixture.h"
#include "io/json.h"

#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace verstak::column {

inline constexpr double kNoLimit = std::numeric_limits<double>::quiet_NaN();
inline constexpr int kMaxColumns = 9;   ///< tags number the columns by one digit (FT-101 … FT-901)

enum class LiquidModel
{
    Francis,    ///< L = L_design·(M/M_design)^1.5
    Linear,     ///< L = L_design + (M − M_design)/τ_L + λ(V − V_design)
};
enum class Heating
{
    Steam,      ///< jacket: duty U·A·(T_sat(P_steam) − T_bottom); Raoult VLE only
    Boilup,     ///< the boil-up itself is manipulated (valve × boilup capacity)
};
enum class LevelControl
{
    Proportional, ///< open loop: D = D₀ + K_D (M_D − M_D₀), B = B₀ + K_B (M_B − M_B₀)
    Ideal,        ///< open loop: D = V − L, B = L_N − V (holdups constant)
};

/// One column of the series. Column k (0-based) takes component k overhead as its light
/// key; its bottoms feed column k + 1 (a direct sequence).
struct ColumnSpec
{
    std::string name;                   ///< "Stage 1 — MEA overhead"
    int stages = 8;                     ///< equilibrium stages between condenser and reboiler
    double packingHeight_m = 4.0;       ///< packed: stages = round(height / HETP); 0 = `stages` given directly
    double hetp_m = 0.5;
    int feedStage = 4;                  ///< 1-based from the top, 1..stages
    double pressure_kPa = 2.7;          ///< top pressure set-point (Raoult; uniform: no pressure drop)
    double stageHoldup_kmol = 0.3;      ///< liquid holdup of one equivalent stage at its design flow
    double drumHoldup_kmol = 2.0;       ///< reflux drum holdup at 50 % level (100 % = twice this)
    double reboilerHoldup_kmol = 4.0;   ///< reboiler holdup at 50 % level
    Heating heating = Heating::Steam;
    double reboilerUA_kW_per_K = 15.0;  ///< steam: jacket heat-transfer coefficient × area
    double steamHeader_MPa = 2.5;       ///< steam: valve fully open → jacket at this pressure
    double boilupMax_kmol_h = 0.0;      ///< boil-up heating: boil-up at 100 % heat input
    double xdTarget = 0.997;            ///< light-key set-point in the distillate
    double xwTarget = 0.002;            ///< light-key set-point in the bottoms
    double refluxRatio = 1.0;           ///< α at start (P5 moves it within [alphaMin, alphaMax])
    double alphaMin = 0.3;
    double alphaMax = 5.0;
    /// Design flows given directly (> 0; D = V − L, saturated-liquid feed, constant molar
    /// overflow) instead of D from (1) at the targets and L = α·D.
    double designReflux_kmol_h = 0.0;
    double designBoilup_kmol_h = 0.0;
    double distillateMax_kmol_h = 40.0; ///< valve capacities (100 % open)
    double refluxMax_kmol_h = 80.0;
    double bottomsMax_kmol_h = 40.0;
    LiquidModel liquid = LiquidModel::Francis;
    double tauL_s = 0.0;                ///< linear liquid dynamics: hydraulic time constant
    double lambda = 0.0;                ///< linear liquid dynamics: vapour effect on the liquid flow ("K2")
    LevelControl levelControl = LevelControl::Proportional;
    double drumGain_per_h = 60.0;       ///< P level control: (kmol/h of D) per kmol above the design holdup
    double reboilerGain_per_h = 60.0;   ///< the same for B
    double diameter_m = 0.0;            ///< flooding check: column inner diameter (0 = no check)
    double capacityFactor_Pa05 = 2.5;   ///< flooding check: the packing's F-factor at flooding, Pa^0.5
    double vapourDensity_kg_m3 = 0.0;   ///< flooding check: 0 = ideal gas at the stage T, P (Raoult)

    /// round(height / HETP) for a packed column, else `stages`.
    int stageCount() const;
};

/// A time-varying disturbance added to one feed signal of the first column.
struct Disturbance
{
    enum class Kind { Step, Ramp, Sine, Noise, Table };
    std::string signal;                 ///< "F" (kmol/h) or "x_<component>" (mol/mol; the last component is the rest)
    Kind kind = Kind::Step;
    double start_s = 0.0;               ///< step/ramp/sine/noise begin here
    double end_s = kNoLimit;            ///< ramp end (required), sine/noise end (NaN = never)
    double amplitude = 0.0;             ///< step height, ramp total change, sine amplitude, noise σ
    double period_s = 3600.0;           ///< sine period; noise correlation time (knot spacing)
    unsigned seed = 1;                  ///< noise
    std::vector<std::pair<double, double>> table; ///< scripted (t_s, added value), linear, held at the ends
};

/// The value a disturbance adds at time t.
double disturbanceValue(const Disturbance& d, double t);

enum class ScenarioKind
{
    ClosedLoop, ///< both control schemes over the disturbances
    OpenLoop,   ///< experiments on the plant with the composition loops in manual
};

struct Scenario
{
    ScenarioKind kind = ScenarioKind::ClosedLoop;
    double duration_s = 8.0 * 3600.0;
    double feed_kmol_h = 20.0;          ///< first column's feed flow before disturbances
    std::vector<double> feed;           ///< its composition, one fraction per component (sums to 1)
    std::vector<Disturbance> disturbances;
};

/// An open-loop experiment: one input moved by a step, a pulse or a PRBS while everything
/// else stays at its design value (levels under `level_control`).
struct Experiment
{
    enum class Signal { Step, Pulse, Prbs };
    std::string input;                  ///< "L", "V", "D", "B" (of `column`), "F", "z_F" (feed light key) or "x_<component>"
    int column = 0;                     ///< 0-based (the file counts from 1)
    Signal signal = Signal::Step;
    double amplitude = 0.0;             ///< kmol/h for flows, mol/mol for fractions
    double start_s = 0.0;
    double width_s = 0.0;               ///< pulse width
    double bit_s = 0.0;                 ///< PRBS bit length
    int order = 7;                      ///< PRBS shift-register length: period 2^order − 1 bits
    unsigned seed = 1;                  ///< PRBS register start (non-zero)
};

/// The value an experiment adds to its input at time t (PRBS ±amplitude from start_s on).
double experimentValue(const Experiment& e, double t);

/// Open loop: steady-state gains of (Xd, Xw) of every column to (L, V) of every column by
/// ± steps, the linearised model (numerical Jacobian) and its slowest time constant.
struct Identification
{
    bool enabled = true;
    double relativeStep = 1e-4;         ///< ± step of each input, a fraction of its design flow (column A is
                                        ///< strongly nonlinear: 1e-2 steps give gains 5–12 % off)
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

/// A membership function of a fuzzy variable: "triangle" (a ≤ b ≤ c), "trapezoid"
/// (a ≤ b ≤ c ≤ d) or "ramp" (start, end: 0 at start rising to 1 at end, either direction).
struct FuzzyTerm
{
    std::string name;
    std::string shape;
    std::vector<double> points;
};

/// Inputs "Xd", "Xw" (normalised deviations, clipped to [low, high]) and output "dD".
struct FuzzyVariable
{
    std::string name;
    double low = -1.0;
    double high = 1.0;
    std::vector<FuzzyTerm> terms;
};

/// P4: the fuzzy deviation regulator (fuzzylite). Inputs "Xd" and "Xw" are the light-key
/// deviations from their set-points divided by xdScale / xwScale, clipped to their range,
/// with editable terms (default low / ok / high). Output "dD" (default range [−1, 1], terms
/// decrease_much, decrease, hold, increase, increase_much); the regulator integrates it:
/// ΔD += gain · dD · Ts / 60, so `gain` is kmol/h per minute at dD = 1, ΔD bounded to
/// ±deltaMax; while dD = 0 the correction decays towards M4's own D with time constant bleed_s.
struct FuzzySpec
{
    std::vector<std::string> rules;     ///< fuzzylite rule text, e.g. "if Xd is low and Xw is ok then dD is decrease"
    std::vector<FuzzyVariable> variables; ///< Xd, Xw, dD in this order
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
    VleModel vle = VleModel::Raoult;
    std::vector<ComponentSpec> components; ///< lightest first (default MEA, DEA, TEA)
    std::vector<ColumnSpec> columns;    ///< in series, 1 … kMaxColumns, at most components − 1
    Scenario scenario;
    std::vector<Experiment> experiments; ///< open loop
    Identification identification;       ///< open loop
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

/// The first column's feed over time: the scenario's base values plus its disturbances
/// (not clipped: parseStudy() rejects scenarios that leave the physical range within the
/// duration). Signals are resolved to components once.
class FeedSchedule
{
public:
    explicit FeedSchedule(const Study& study);
    /// F (kmol/h) and the composition at t; the last component is 1 − Σ the others.
    void at(double t, double& F, std::vector<double>& x) const;

private:
    const Scenario* scenario_ = nullptr;
    std::vector<int> targets_;          ///< per disturbance: −1 = F, else the component
};

/// The default P4 rule base and variables (also what the example studies carry).
std::vector<std::string> defaultFuzzyRules();
std::vector<FuzzyVariable> defaultFuzzyVariables();

/// Validate and read a study; InputError names the field ("columns[1].hetp_m: …",
/// "fuzzy.rules[2]: …", "columns[0]: xd_target must exceed xw_target"), prefixed by source.
Study parseStudy(const verstak::Json& json, const std::string& source);
/// The study in the format parseStudy() reads.
verstak::Json toJson(const Study& study);

} // namespace verstak::column
