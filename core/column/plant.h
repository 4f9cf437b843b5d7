// The process model of one or several columns in series, as an ODE right-hand side.
//
// Per column (stages numbered from the top): unit 0 = reflux drum (total condenser),
// units 1..N = equilibrium stages, unit N+1 = reboiler (one more equilibrium stage).
// States per unit: the component holdups (kmol). Assumptions (stated): constant molar
// overflow (the boil-up V rises through every stage; saturated-liquid feed on the feed
// stage), no pressure drop (the whole column at its top pressure), ideal stages (Raoult or
// constant relative volatility), no heat losses, total condenser with subcooling neglected.
// Liquid leaves a stage by a Francis-weir law L = L_design·(M/M_design)^1.5 or the
// linearised L = L_design + (M − M_design)/τ_L + λ(V − V_design).
// Reboiler with steam: duty Q = U·A·(T_sat(P_jacket) − T_bottom) (IAPWS-IF97 T_sat),
// V = Q / ΔHvap of the boil-up; steam condensed Q / h_fg(T_sat) (Watson). Jacket pressure:
// first-order lag τ dP/dt = P_header·v − P (lumped jacket, linear valve). With boil-up
// heating V = capacity·v. Column pressure (Raoult): τ dP/dt = P_eq − P with
// P_eq = P_pump + (P_design − P_pump)·(V/V_design)·(0.5 / v_vacuum) (a vacuum line whose
// vapour/inert load grows with the boil-up). Valves: first-order actuator lag.
// The drum and the reboiler sump hold at most twice their design holdup (100 % level);
// beyond, the excess inflow leaves by an overflow line (to the slop tank). Column k + 1 is
// fed by column k's bottoms. Extra states integrate the feed, product, overflow, steam and
// boil-up flows, so the material balance closes to the integrator tolerance.
//
// State layout: the holdups of every unit of every column first (column after column), then
// two equipment states per column (jacket pressure MPa, column pressure kPa; constant where
// not modelled), then the integrals.
#pragma once

#include "column/mixture.h"
#include "column/study.h"

#include <Eigen/Dense>

#include <array>
#include <functional>
#include <vector>

namespace verstak::column {

enum Valve { SteamValve, RefluxValve, DistillateValve, BottomsValve, VacuumValve, kValves };

/// Design of one column (flows kmol/h) and its equipment.
struct ColumnDesign
{
    int stages = 0;
    int feedStage = 1;
    int lightKey = 0;                  ///< component index
    double F = 0.0, D = 0.0, L = 0.0, V = 0.0, W = 0.0;
    std::vector<double> feed;          ///< design feed composition
    double stageHoldup = 0.0, drumHoldup = 0.0, reboilerHoldup = 0.0;
    double pressure_Pa = 0.0;          ///< Raoult
    Heating heating = Heating::Steam;
    double ua_W_per_K = 0.0;
    double header_MPa = 0.0;
    LiquidModel liquid = LiquidModel::Francis;
    double tauL_s = 0.0, lambda = 0.0;
    LevelControl level = LevelControl::Proportional;
    double drumGain_per_h = 0.0, reboilerGain_per_h = 0.0;
    std::array<double, kValves> capacity{}; ///< kmol/h at 100 % (SteamValve: boil-up heating only; VacuumValve unused)
    double diameter_m = 0.0, capacityFactor = 0.0, vapourDensity = 0.0; ///< flooding check (diameter 0 = none)
};

/// How the flows are set.
enum class Actuation
{
    Design, ///< every flow at its design value, holdups constant (settling the design point)
    Valves, ///< closed loop: valve positions × capacities, steam jacket, vacuum system
    Flows,  ///< open loop: L, V at design + offsets; D, B by the level control (+ offsets)
};

/// Open loop: offsets added to a column's flows (kmol/h).
struct FlowOffsets
{
    double L = 0.0, V = 0.0, D = 0.0, B = 0.0;
};

/// Everything the plant reports about one column at a state.
struct ColumnReading
{
    double feed = 0.0;                 ///< kmol/h
    std::vector<double> feedX;
    double reflux = 0.0, distillate = 0.0, bottoms = 0.0, boilup = 0.0; ///< kmol/h
    double drumOverflow = 0.0, sumpOverflow = 0.0;                      ///< kmol/h
    std::vector<double> xD, xB;
    double drumHoldup = 0.0, reboilerHoldup = 0.0; ///< kmol
    double tTop = 0.0, tBottom = 0.0;  ///< K (0 without temperatures: constant α)
    double pColumn_kPa = 0.0, pJacket_MPa = 0.0;
    double duty_W = 0.0;
    double steam_kg_s = 0.0;
    double flooding = 0.0;             ///< vapour F-factor, % of the capacity factor (0 without the check)
    double holdup = 0.0;               ///< total liquid holdup, kmol
    std::vector<double> holdupX;       ///< component holdups, kmol
};

/// Feed of the first column at time t: flow (kmol/h) and composition.
using FeedFunction = std::function<void(double t, double& F, std::vector<double>& z)>;
/// Per-unit compositions (drum … reboiler) of every column.
using Profiles = std::vector<std::vector<std::vector<double>>>;

class Plant
{
public:
    Plant(const Mixture& mixture, std::vector<ColumnDesign> design, FeedFunction feed, Actuation actuation);

    int size() const { return size_; }
    int columns() const { return static_cast<int>(design_.size()); }
    int components() const { return nc_; }
    Actuation actuation() const { return actuation_; }
    const Mixture& mixture() const { return mixture_; }
    const ColumnDesign& design(int column) const { return design_[static_cast<std::size_t>(column)]; }

    /// Holdup states are [0, holdupStates()); unit 0 = drum, 1..N stages, N+1 reboiler.
    int holdupStates() const { return equipment_; }
    int unitOffset(int c, int unit) const { return offset_[static_cast<std::size_t>(c)] + nc_ * unit; }
    int jacketState(int c) const { return equipment_ + 2 * c; }
    int pressureState(int c) const { return equipment_ + 2 * c + 1; }

    /// Initial state: the unit compositions at design holdups; valves at rest at `valves`.
    Eigen::VectorXd initialState(const Profiles& profiles, const std::vector<std::array<double, kValves>>& valves,
                                 const std::vector<double>& jacket_MPa);
    void rhs(double t, const Eigen::VectorXd& y, Eigen::VectorXd& dydt) const;

    /// Valves: new command at time t (a sample instant). The positioner slews the command
    /// linearly from the previous one over `commandRamp_s` and the valve follows with its
    /// actuator lag. Positions are exact functions of time, not ODE states; with the slew
    /// the right-hand side stays C¹ across samples, so CVODE keeps its step size and order.
    void setValveCommand(int column, int valve, double fraction, double t);
    double valvePosition(int column, int valve, double t) const; ///< 0..1
    void setCommandRamp(double seconds) { ramp_ = seconds; }
    /// Flows: the offsets in force from now on (piecewise constant: restart the integrator).
    void setFlowOffsets(int column, const FlowOffsets& offsets) { offsets_[static_cast<std::size_t>(column)] = offsets; }

    ColumnReading read(int column, double t, const Eigen::VectorXd& y) const;
    std::vector<std::vector<double>> profile(int column, const Eigen::VectorXd& y) const; ///< drum … reboiler

    // Integrals (index into y): feed, products (0..N−1 distillate of column p, N bottoms of the
    // last) and overflows (drum + sump of column c) per component, kmol; steam kg; boil-up kmol.
    int feedIntegral(int i) const { return quadrature_ + i; }
    int productIntegral(int product, int i) const { return quadrature_ + nc_ * (1 + product) + i; }
    int overflowIntegral(int column, int i) const { return quadrature_ + nc_ * (2 + columns() + column) + i; }
    int steamIntegral(int column) const { return quadrature_ + nc_ * (2 + 2 * columns()) + column; }
    int boilupIntegral(int column) const { return quadrature_ + nc_ * (2 + 2 * columns()) + columns() + column; }

private:
    /// Flows of one column found by columnRhs (kmol/h); compositions are in the scratch.
    struct Flows
    {
        double L = 0, D = 0, B = 0, V = 0, overflowD = 0, overflowB = 0, duty = 0, steam = 0;
        double P = 0;  ///< Pa
    };
    struct Scratch
    {
        std::vector<double> x, vapour, holdup, temperature, liquid;
    };
    struct ValveMotion
    {
        double from = 0.0;      ///< position at `since`
        double start = 0.0;     ///< command at `since` (slewed towards `command` over ramp_)
        double command = 0.0;
        double since = 0.0;
        double commandAt(double t, double ramp) const;
    };

    void columnRhs(int c, double t, const Eigen::VectorXd& y, Eigen::VectorXd& dydt, double F, const double* z,
                   Flows& flows) const;
    const double* unitX(int c, int unit) const { return scratch_[static_cast<std::size_t>(c)].x.data() + nc_ * unit; }

    Mixture mixture_;
    std::vector<ColumnDesign> design_;
    FeedFunction feed_;
    Actuation actuation_;
    int nc_ = 0;
    std::vector<int> offset_;
    int equipment_ = 0;
    int quadrature_ = 0;
    int size_ = 0;
    double ramp_ = 1.0;
    std::vector<std::array<ValveMotion, kValves>> valves_;
    std::vector<FlowOffsets> offsets_;
    mutable std::vector<Scratch> scratch_;   ///< per column; temperatures double as bubble-point guesses
    mutable std::vector<double> feedX_;
};

/// 1 at normal holdups, → 0 as a vessel empties: a pump cannot draw from an empty vessel.
double drawFactor(double holdup, double design);

} // namespace verstak::column
