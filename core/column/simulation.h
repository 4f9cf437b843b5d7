// Live simulation of a column plant with its control system: the API the Column tab
// steps (column-contract.md §1) and the batch "column run" command uses.
//
// Plant (core/column/plant.h): per column N equilibrium stages + a partial reboiler + a
// total condenser with reflux drum; constant molar overflow, Raoult VLE at the column
// pressure (ChemSep vapour pressures) or constant relative volatility, liquid holdup
// dynamics by a Francis-weir law or linearised, reboiler duty U·A·(T_sat(P_steam) − T_bottom)
// with IAPWS-IF97 steam saturation (or the boil-up manipulated directly), column pressure
// and jacket pressure as first-order lags, valves with actuator lag, drum and sump
// overflow at 100 %. Integrated by CVODE (BDF) between controller samples. Controllers run
// every study.sample_s on transmitted values (lag + seeded noise).
//
// ---- Tags (k = 1 … number of columns; the article: 1 MEA overhead, 2 DEA overhead / TEA bottoms) ----
// "Light key" (LK) of column k: component k (MEA in 1, DEA in 2). Transmitted (lag + noise):
//   FT-k01  feed flow, kmol/h (column k + 1's feed = column k's bottoms)
//   AT-k01  feed LK fraction, mol/mol
//   PT-k01  reboiler jacket steam pressure, MPa            (PV of PC-k01, P1)         [steam heating]
//   PT-k02  column top pressure, kPa                       (PV of PC-k02, local)      [Raoult]
//   FT-k03  reflux flow L, kmol/h                          (PV of FC-k03, P3)
//   FT-k04  distillate flow D, kmol/h                      (PV of FC-k04, P6)
//   AT-k05  distillate LK fraction Xd, mol/mol             (PV of XC-k05, P5; input of XY-k04)
//   AT-k06  bottoms LK fraction Xw, mol/mol                (PV of XY-k04, P4; of AC-k06 in Feedback)
//   FT-k07  bottoms flow W, kmol/h
//   FT-k08  heating steam flow, t/h                                                    [steam heating]
//   FT-k09  boil-up flow, kmol/h                           (PV of FC-k09, P1)         [boil-up heating]
//   LT-k01  reboiler (bottoms) level, % = 50·holdup/design holdup, transmitter range 0 … 100
//   LT-k03  reflux drum level, %                           (PV of LC-k03, local)
//   TT-k01  reboiler (bottom) temperature, K                                           [Raoult]
//   TT-k02  top stage temperature, K                                                   [Raoult]
// True plant values (no transmitter):
//   FI-k09  boil-up G, kmol/h
//   XI-k05  Xd, XI-k06 Xw (true LK fractions); XI-k07 heavy product fraction in the last column's bottoms
//   JI-k01  reboiler duty, kW                                                          [steam heating]
//   LI-k01  reboiler level, LI-k03 drum level, % (at most 100: full vessels overflow)
//   FI-k11  reboiler sump overflow, FI-k13 reflux drum overflow, kmol/h (alarm: any flow)
//   LSLL-k01 1 while the reboiler is empty and its heating is tripped (below 5 %, reset at 15 %)
//   FF-k10  vapour load, % of the packing's flooding F-factor (alarm above 100 %)     [flooding check]
// Feed-forward models (Combined scheme; 0 in Feedback):
//   FY-k04  M4: D by (1) from FT-k01, AT-k01 and the Xd, Xw set-points, kmol/h
//   FY-k03  M1: reflux L = α·D_sp, kmol/h
//   FY-k09  M2: boil-up G = (α+1)·D_sp + LC-k03 trim, kmol/h
//   PY-k01  M3: jacket pressure giving G at TT-k01, MPa                                [steam heating]
// Loops (faceplates in loops(); each has tags "<loop>.SP" and "<loop>.OP"):
//   PC-k01  P1 steam pressure → steam valve %; SP from PY-k01 (Combined) or AC-k06 (Feedback) in Cascade
//   FC-k09  P1 boil-up → heat input %; SP from FY-k09 (Combined) or AC-k06 (Feedback)  [boil-up heating]
//   PC-k02  column pressure → vacuum valve %; Auto                                     [Raoult]
//   FC-k03  P3 reflux → reflux valve %; SP from FY-k03 (Combined) or XC-k05 (Feedback)
//   FC-k04  P6 distillate → distillate valve %; SP from FY-k04 + XY-k04 (Combined) or LC-k03 (Feedback)
//   XC-k05  P5 Xd: Combined → α (coarse, OP in units of α); Feedback → reflux SP, kmol/h
//   XY-k04  P4 fuzzy on (AT-k05, AT-k06) → ΔD, kmol/h; Combined only (tags read 0 in Feedback)
//   AC-k06  Xw → steam pressure SP, MPa (or boil-up SP, kmol/h); Feedback only (tags read 0 in Combined)
//   LC-k01  reboiler level → bottoms valve %; Auto
//   LC-k03  drum level: Combined → G trim kmol/h (added in M2); Feedback → distillate SP kmol/h
// The tag list is the same for both schemes; loops() lists only the loops of the scheme.
// values() are refreshed at every controller sample (study.sample_s); advance() by a
// fraction of a sample integrates the plant without a new sample. Violations are judged on
// the tag values (transmitted, with noise; debounced by study.violationHold_s); the
// accounting's time out of specification uses the true compositions against the AT bands.
#pragma once

#include "column/study.h"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace verstak::column {

enum class LoopMode { Manual, Auto, Cascade };
enum class Scheme
{
    Combined, ///< M1–M4 feed-forward + P4 fuzzy + P5 + feedback (the article's scheme)
    Feedback, ///< plain PID loops only (LV dual composition control)
};

std::string schemeId(Scheme scheme);     ///< "combined", "feedback"
std::string schemeLabel(Scheme scheme);  ///< "Combined (feed-forward + fuzzy)", "Feedback only"
std::string loopModeId(LoopMode mode);   ///< "manual", "auto", "cascade"
LoopMode parseLoopMode(const std::string& text, const std::string& where); ///< InputError naming where

struct TagInfo
{
    std::string tag;
    std::string description;
    std::string unit;
    double low_limit = kNoLimit;   ///< regulation band from the study (NaN = none)
    double high_limit = kNoLimit;
};

struct LoopState
{
    std::string tag;
    std::string description;
    std::string pv_tag;
    double pv = 0.0, sp = 0.0, op = 0.0;
    LoopMode mode = LoopMode::Auto;
    double kp = 0.0, ti_s = 0.0, td_s = 0.0;  ///< fuzzy P4: kp = output gain, ti/td = 0
    double op_low = 0.0, op_high = 100.0;
    std::string op_unit;                       ///< "%", "kmol/h", "MPa", "" (α)
    bool cascade_available = false;            ///< the loop has a master/model that can drive its SP
};

struct Violation
{
    std::string tag;
    std::string side;              ///< "low" / "high"
    double start_s = 0.0;
    double end_s = kNoLimit;       ///< NaN while still active
    double peak = 0.0;             ///< furthest value beyond the limit
    double limit = 0.0;
};

struct ProductAccount
{
    std::string product;           ///< the product component: each column's light key, then the last bottoms'
    std::string purityTag;         ///< the true-purity tag ("XI-105", "XI-205", "XI-207")
    double produced_t = 0.0;       ///< tonnes of product stream so far (kmol without molar masses)
    double produced_kmol = 0.0;
    double purityMean = 0.0;       ///< flow-averaged mole fraction of the product component
    double purityNow = 0.0;
    double steam_t = 0.0;          ///< steam charged to it (column k → its distillate; the last column's split
                                   ///< between its distillate and bottoms by mass)
    double steamPerTonne = 0.0;    ///< t steam / t product (NaN before any product or without steam)
    double boilupPerKmol = 0.0;    ///< kmol boil-up charged to it per kmol product, the same split (NaN before any)
    double timeOutOfSpec_s = 0.0;  ///< true purity outside the band of its AT tag
};

struct Accounting
{
    double time_s = 0.0;
    std::vector<ProductAccount> products;      ///< one per column's distillate, then the last bottoms
    std::vector<double> steam_t;               ///< per column
    std::vector<double> boilup_kmol;           ///< per column, ∫ V dt
    std::vector<double> timeOutOfSpec_s;       ///< per column: true Xd below or Xw above its band
    double feed_kmol = 0.0;                    ///< ∫ F dt (first column's feed)
    double products_kmol = 0.0;                ///< ∫ (distillates + last bottoms) dt
    double overflow_kmol = 0.0;                ///< ∫ (drum + sump overflows) dt, every column
    double holdupChange_kmol = 0.0;            ///< plant holdup now − at start
    double balanceClosure = 0.0;               ///< |in − out − overflow − Δholdup| / in (0 before any feed)
    std::vector<double> componentClosure;      ///< the same per component
};

class Simulation
{
public:
    /// Builds the plant at its design steady state (flows from (1)–(3) at the scenario's
    /// initial feed or as given, compositions settled; core/column/design.h) with every
    /// loop in its scheme's default mode.
    /// Throws InputError for an infeasible design, NumericError if it cannot settle.
    Simulation(const Study& study, Scheme scheme);
    ~Simulation();
    Simulation(const Simulation&) = delete;
    Simulation& operator=(const Simulation&) = delete;

    const Study& study() const;
    Scheme scheme() const;
    double time() const;                                  ///< simulated seconds since start
    /// Plant (CVODE) + controllers at every sample instant crossed; throws NumericError.
    void advance(double dt_s);
    const std::vector<TagInfo>& tags() const;             ///< fixed after construction
    const std::vector<double>& values() const;            ///< same order as tags()
    std::size_t tagIndex(const std::string& tag) const;   ///< InputError if unknown
    double value(const std::string& tag) const;
    std::vector<LoopState> loops() const;
    void setMode(const std::string& loop, LoopMode mode); ///< bumpless; InputError if unknown/unavailable
    void setSetpoint(const std::string& loop, double sp);
    void setOutput(const std::string& loop, double op);   ///< manual only (InputError otherwise)
    void setTuning(const std::string& loop, double kp, double ti_s, double td_s);
    const std::vector<Violation>& violations() const;     ///< all so far, in start order
    Accounting accounting() const;
    /// Integrator work so far: CVODE internal steps and right-hand-side evaluations.
    std::pair<long, long> solverWork() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace verstak::column
