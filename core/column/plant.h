// The process model of the two packed columns in series, as an ODE right-hand side.
//
// Per column (stages numbered from the top): unit 0 = reflux drum (total condenser),
// units 1..N = equivalent equilibrium stages (N = round(packing height / HETP)), unit N+1
// = reboiler (one more equilibrium stage). States per unit: the component holdups (kmol).
// Assumptions (stated): constant molar overflow (vapour flow V = boil-up G in every
// section; saturated-liquid feed on the feed stage), no pressure drop (the whole column at
// its top pressure), ideal stages with Raoult's law, no heat losses, total condenser with
// subcooling neglected. Liquid leaves a stage by a Francis-weir law L = L_design·(M/M_design)^1.5.
// Reboiler: duty Q = U·A·(T_sat(P_jacket) − T_bottom) (IAPWS-IF97 T_sat), G = Q / ΔHvap of
// the boil-up (ChemSep eq. 106 at T_bottom, vapour-composition weighted); steam condensed
// Q / h_fg(T_sat) (Watson). Jacket pressure: first-order lag τ dP/dt = P_header·v − P (lumped
// jacket, linear valve). Column pressure: τ dP/dt = P_eq − P with
// P_eq = P_pump + (P_design − P_pump)·(V/V_design)·(0.5 / v_vacuum) (a vacuum line whose
// vapour/inert load grows with the boil-up). Valves: first-order actuator lag.
// Stage 2 is fed by stage 1's bottoms. Extra states integrate the feed, product and steam
// flows, so the material balance closes to the integrator tolerance.
#pragma once

#include "column/study.h"
#include "column/thermo.h"

#include <Eigen/Dense>

#include <array>
#include <functional>
#include <vector>

namespace verstak::column {

enum Valve { SteamValve, RefluxValve, DistillateValve, BottomsValve, VacuumValve, kValves };

/// Design flows of one column (kmol/h) from (1)–(3) at the initial feed.
struct ColumnDesign
{
    int stages = 0;
    int feedStage = 1;
    double F = 0.0, D = 0.0, L = 0.0, V = 0.0, W = 0.0;
    Composition feed{};
    double stageHoldup = 0.0, drumHoldup = 0.0, reboilerHoldup = 0.0;
    double pressure_Pa = 0.0;
    double ua_W_per_K = 0.0;
    double header_MPa = 0.0;
    std::array<double, kValves> capacity{}; ///< kmol/h at 100 % (steam/vacuum: unused)
};

/// Everything the plant reports about one column at a state.
struct ColumnReading
{
    double feed = 0.0;                 ///< kmol/h
    Composition feedX{};
    double reflux = 0.0, distillate = 0.0, bottoms = 0.0, boilup = 0.0; ///< kmol/h
    Composition xD{}, xB{};
    double drumHoldup = 0.0, reboilerHoldup = 0.0; ///< kmol
    double tTop = 0.0, tBottom = 0.0;  ///< K
    double pColumn_kPa = 0.0, pJacket_MPa = 0.0;
    double duty_W = 0.0;
    double steam_kg_s = 0.0;
    double holdup = 0.0;               ///< total liquid holdup, kmol
    Composition holdupX{};             ///< component holdups, kmol
};

/// Feed of stage 1 at time t: flow (kmol/h) and composition.
using FeedFunction = std::function<void(double t, double& F, Composition& z)>;

class Plant
{
public:
    Plant(const std::array<ColumnDesign, 2>& design, FeedFunction feed);

    int size() const { return size_; }
    /// Initial state: given unit compositions (drum…reboiler) per column at design holdups;
    /// the valves start at rest at `valves`.
    Eigen::VectorXd initialState(const std::array<std::vector<Composition>, 2>& profiles,
                                 const std::array<std::array<double, kValves>, 2>& valves,
                                 const std::array<double, 2>& jacket_MPa);
    /// dy/dt; `fixedFlows` = design mode (flows at their design values, holdups constant).
    void rhs(double t, const Eigen::VectorXd& y, Eigen::VectorXd& dydt) const;
    void setFixedFlows(bool fixed) { fixedFlows_ = fixed; }
    /// New valve command at time t (a sample instant). The positioner slews the command
    /// linearly from the previous one over `commandRamp_s` and the valve follows with its
    /// actuator lag. Positions are exact functions of time, not ODE states; with the slew
    /// the right-hand side stays C¹ across samples, so CVODE keeps its step size and order.
    void setValveCommand(int column, int valve, double fraction, double t);
    /// Position (0..1) at time t.
    double valvePosition(int column, int valve, double t) const;
    void setCommandRamp(double seconds) { ramp_ = seconds; }

    ColumnReading read(int column, double t, const Eigen::VectorXd& y) const;
    std::vector<Composition> profile(int column, const Eigen::VectorXd& y) const; ///< drum … reboiler
    const ColumnDesign& design(int column) const { return design_[column]; }

    // Integrated quantities (index into y): ∫F zᵢ, ∫D1 xᵢ, ∫D2 xᵢ, ∫W2 xᵢ (kmol), steam per column (kg).
    int feedIntegral(int i) const { return quadrature_ + i; }
    int productIntegral(int product, int i) const { return quadrature_ + 3 * (product + 1) + i; }
    int steamIntegral(int column) const { return quadrature_ + 12 + column; }

private:
    void columnRhs(int c, double t, const Eigen::VectorXd& y, Eigen::VectorXd& dydt, double F,
                   const Composition& z, ColumnReading* reading) const;
    int unitOffset(int c, int unit) const { return offset_[c] + kComponents * unit; }
    int pressureOffset(int c) const { return offset_[c] + kComponents * (design_[c].stages + 2); }
    struct ValveMotion
    {
        double from = 0.0;      ///< position at `since`
        double start = 0.0;     ///< command at `since` (slewed towards `command` over ramp_)
        double command = 0.0;
        double since = 0.0;
        double commandAt(double t, double ramp) const;
    };

    std::array<ColumnDesign, 2> design_;
    FeedFunction feed_;
    std::array<int, 2> offset_{};
    int quadrature_ = 0;
    int size_ = 0;
    bool fixedFlows_ = false;
    double ramp_ = 1.0;
    std::array<std::array<ValveMotion, kValves>, 2> valves_{};
    mutable std::array<std::vector<double>, 2> temperatureGuess_; ///< warm starts of the bubble points
};

} // namespace verstak::column
