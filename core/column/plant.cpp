#include "column/plant.h"

#include "common/error.h"

#include <algorithm>
#include <cmath>

namespace verstak::column {
namespace {

// Lumped time constants of the equipment (engineering values, stated in plant.h).
constexpr double kValveLag_s = 2.0;
constexpr double kJacketLag_s = 20.0;
constexpr double kColumnPressureLag_s = 30.0;
constexpr double kPumpFraction = 0.3;   // vacuum pump suction pressure / design column pressure
constexpr double kWeirExponent = 1.5;   // Francis weir: flow ∝ crest height^1.5

/// 1 at normal holdups, → 0 as a vessel empties: a pump cannot draw from an empty vessel.
double drawFactor(double holdup, double design)
{
    return holdup <= 0.0 ? 0.0 : 1.0 - std::exp(-holdup / (0.02 * design));
}

Composition fractions(const Eigen::VectorXd& y, int offset, double& total)
{
    Composition x{};
    total = 0.0;
    for (int i = 0; i < kComponents; ++i)
        total += y[offset + i];
    const double denominator = total > 1e-12 ? total : 1e-12;
    for (int i = 0; i < kComponents; ++i)
        x[i] = std::max(y[offset + i], 0.0) / denominator;
    return x;
}

} // namespace

Plant::Plant(const std::array<ColumnDesign, 2>& design, FeedFunction feed) : design_(design), feed_(std::move(feed))
{
    int offset = 0;
    for (int c = 0; c < 2; ++c) {
        offset_[c] = offset;
        offset += kComponents * (design_[c].stages + 2) + 2;
        temperatureGuess_[c].assign(static_cast<std::size_t>(design_[c].stages + 2), 0.0);
    }
    quadrature_ = offset;
    size_ = offset + 14;
}

Eigen::VectorXd Plant::initialState(const std::array<std::vector<Composition>, 2>& profiles,
                                    const std::array<std::array<double, kValves>, 2>& valves,
                                    const std::array<double, 2>& jacket_MPa)
{
    Eigen::VectorXd y = Eigen::VectorXd::Zero(size_);
    for (int c = 0; c < 2; ++c) {
        const ColumnDesign& d = design_[c];
        for (int u = 0; u < d.stages + 2; ++u) {
            const double holdup = u == 0 ? d.drumHoldup : u == d.stages + 1 ? d.reboilerHoldup : d.stageHoldup;
            for (int i = 0; i < kComponents; ++i)
                y[unitOffset(c, u) + i] = holdup * profiles[c][static_cast<std::size_t>(u)][i];
        }
        for (int v = 0; v < kValves; ++v)
            valves_[c][v] = {valves[c][v], valves[c][v], valves[c][v], 0.0};
        y[pressureOffset(c)] = jacket_MPa[c];
        y[pressureOffset(c) + 1] = d.pressure_Pa / 1000.0;
    }
    return y;
}

double Plant::ValveMotion::commandAt(double t, double ramp) const
{
    const double s = t - since;
    return s >= ramp ? command : start + (command - start) * s / ramp;
}

double Plant::valvePosition(int column, int valve, double t) const
{
    // First-order lag (τ) driven by a command ramp c0 + r·s over [0, T], then held at c1:
    // v(s) = c0 + r(s − τ) + (v0 − c0 + rτ) e^(−s/τ) for s ≤ T; then c1 + (v(T) − c1) e^(−(s−T)/τ).
    const ValveMotion& m = valves_[column][valve];
    const double tau = kValveLag_s;
    const double r = (m.command - m.start) / ramp_;
    auto ramped = [&](double s) { return m.start + r * (s - tau) + (m.from - m.start + r * tau) * std::exp(-s / tau); };
    const double s = std::max(t - m.since, 0.0);
    const double position = s <= ramp_ ? ramped(s)
                                       : m.command + (ramped(ramp_) - m.command) * std::exp(-(s - ramp_) / tau);
    return std::clamp(position, 0.0, 1.0);
}

void Plant::setValveCommand(int column, int valve, double fraction, double t)
{
    ValveMotion& m = valves_[column][valve];
    const double from = valvePosition(column, valve, t);
    const double start = m.commandAt(t, ramp_);
    m = {from, start, std::clamp(fraction, 0.0, 1.0), t};
}

void Plant::columnRhs(int c, double t, const Eigen::VectorXd& y, Eigen::VectorXd& dydt, double F,
                      const Composition& z, ColumnReading* reading) const
{
    const ColumnDesign& d = design_[c];
    const int n = d.stages;
    const int po = pressureOffset(c);
    const double pJacket = std::clamp(y[po], 1e-3, 22.0);
    const double pColumn_kPa = std::max(y[po + 1], 0.01);
    const double P = pColumn_kPa * 1000.0;
    auto valve = [&](int v) { return valvePosition(c, v, t); };
    std::vector<double>& temperature = temperatureGuess_[c];

    // Reboiler: bubble point, boil-up from the jacket duty.
    double holdupB = 0.0;
    const Composition xB = fractions(y, unitOffset(c, n + 1), holdupB);
    const double tB = bubbleTemperature(xB, P, temperature[static_cast<std::size_t>(n + 1)]);
    if (std::isfinite(tB))
        temperature[static_cast<std::size_t>(n + 1)] = tB;
    const Composition yB = equilibriumVapour(xB, tB, P);
    const double hvap = mixtureHeatOfVaporisation(yB, tB);
    const double tSteam = steamSaturationTemperature(pJacket);
    const double duty = d.ua_W_per_K * std::max(tSteam - tB, 0.0) * drawFactor(holdupB, d.reboilerHoldup);
    const double V = fixedFlows_ ? d.V : duty / hvap * 3600.0;   // kmol/h

    double holdupD = 0.0;
    const Composition xD = fractions(y, unitOffset(c, 0), holdupD);
    const double drumDraw = drawFactor(holdupD, d.drumHoldup);
    const double reflux = fixedFlows_ ? d.L : d.capacity[RefluxValve] * valve(RefluxValve) * drumDraw;
    const double distillate = fixedFlows_ ? d.D : d.capacity[DistillateValve] * valve(DistillateValve) * drumDraw;
    const double bottoms = fixedFlows_ ? d.W
                                       : d.capacity[BottomsValve] * valve(BottomsValve) *
                                             drawFactor(holdupB, d.reboilerHoldup);

    // Stages from the bottom up, so that each knows the vapour rising into it.
    Composition yBelow = yB;
    double liquidIntoReboiler = 0.0;
    Composition xIntoReboiler{};
    Composition yTop{};
    double tTop = tB;
    double totalHoldup = holdupB + holdupD;
    Composition componentHoldup{};
    for (int i = 0; i < kComponents; ++i)
        componentHoldup[i] = std::max(y[unitOffset(c, n + 1) + i], 0.0) + std::max(y[unitOffset(c, 0) + i], 0.0);
    // Liquid outflows need the stage above's outflow, so first pass: compositions, T, y, L.
    // The stage count is small (≤ 100): recompute instead of storing arrays.
    for (int j = n; j >= 1; --j) {
        double holdup = 0.0;
        const int o = unitOffset(c, j);
        const Composition x = fractions(y, o, holdup);
        totalHoldup += holdup;
        for (int i = 0; i < kComponents; ++i)
            componentHoldup[i] += std::max(y[o + i], 0.0);
        const double T = bubbleTemperature(x, P, temperature[static_cast<std::size_t>(j)]);
        if (std::isfinite(T))
            temperature[static_cast<std::size_t>(j)] = T;
        const Composition yj = equilibriumVapour(x, T, P);
        const double lDesign = d.L + (j >= d.feedStage ? d.F : 0.0);
        const double lOut = fixedFlows_ ? lDesign
                                        : lDesign * std::pow(std::max(holdup, 0.0) / d.stageHoldup, kWeirExponent);
        // Liquid into stage j from above: reflux (j = 1) or the outflow of j − 1, which is
        // computed from that stage's own holdup; evaluate it here.
        double lIn = reflux;
        Composition xIn = xD;
        if (j > 1) {
            double holdupAbove = 0.0;
            xIn = fractions(y, unitOffset(c, j - 1), holdupAbove);
            const double lDesignAbove = d.L + (j - 1 >= d.feedStage ? d.F : 0.0);
            lIn = fixedFlows_ ? lDesignAbove
                              : lDesignAbove * std::pow(std::max(holdupAbove, 0.0) / d.stageHoldup, kWeirExponent);
        }
        for (int i = 0; i < kComponents; ++i) {
            double rate = lIn * xIn[i] + V * yBelow[i] - lOut * x[i] - V * yj[i];
            if (j == d.feedStage)
                rate += F * z[i];
            dydt[o + i] = rate / 3600.0;
        }
        if (j == n) {
            liquidIntoReboiler = lOut;
            xIntoReboiler = x;
        }
        if (j == 1) {
            yTop = yj;
            tTop = T;
        }
        yBelow = yj;
    }
    for (int i = 0; i < kComponents; ++i) {
        dydt[unitOffset(c, n + 1) + i] = (liquidIntoReboiler * xIntoReboiler[i] - V * yB[i] - bottoms * xB[i]) / 3600.0;
        dydt[unitOffset(c, 0) + i] = (V * yTop[i] - (reflux + distillate) * xD[i]) / 3600.0;
    }

    // Equipment lags.
    if (fixedFlows_) {
        dydt[po] = dydt[po + 1] = 0.0;
    } else {
        dydt[po] = (d.header_MPa * valve(SteamValve) - y[po]) / kJacketLag_s;
        const double pDesign = d.pressure_Pa / 1000.0;
        const double pPump = kPumpFraction * pDesign;
        const double pEquilibrium = pPump + (pDesign - pPump) * (V / d.V) * (0.5 / std::max(valve(VacuumValve), 0.02));
        dydt[po + 1] = (pEquilibrium - y[po + 1]) / kColumnPressureLag_s;
    }

    const double steam = duty / steamLatentHeat(tSteam);   // kg/s
    dydt[steamIntegral(c)] = fixedFlows_ ? 0.0 : steam;
    if (reading) {
        reading->feed = F;
        reading->feedX = z;
        reading->reflux = reflux;
        reading->distillate = distillate;
        reading->bottoms = bottoms;
        reading->boilup = V;
        reading->xD = xD;
        reading->xB = xB;
        reading->drumHoldup = holdupD;
        reading->reboilerHoldup = holdupB;
        reading->tTop = tTop;
        reading->tBottom = tB;
        reading->pColumn_kPa = pColumn_kPa;
        reading->pJacket_MPa = y[po];
        reading->duty_W = duty;
        reading->steam_kg_s = steam;
        reading->holdup = totalHoldup;
        reading->holdupX = componentHoldup;
    }
}

void Plant::rhs(double t, const Eigen::VectorXd& y, Eigen::VectorXd& dydt) const
{
    double F = design_[0].F;
    Composition z = design_[0].feed;
    if (!fixedFlows_)  // the design point is at the initial feed
        feed_(t, F, z);
    ColumnReading first;
    ColumnReading second;
    columnRhs(0, t, y, dydt, F, z, &first);
    columnRhs(1, t, y, dydt, first.bottoms, first.xB, &second);
    // Integrals: stage 1 feed, products D1, D2, W2 (component kmol), steam (kg).
    for (int i = 0; i < kComponents; ++i) {
        dydt[feedIntegral(i)] = fixedFlows_ ? 0.0 : F * z[i] / 3600.0;
        dydt[productIntegral(0, i)] = fixedFlows_ ? 0.0 : first.distillate * first.xD[i] / 3600.0;
        dydt[productIntegral(1, i)] = fixedFlows_ ? 0.0 : second.distillate * second.xD[i] / 3600.0;
        dydt[productIntegral(2, i)] = fixedFlows_ ? 0.0 : second.bottoms * second.xB[i] / 3600.0;
    }
}

ColumnReading Plant::read(int column, double t, const Eigen::VectorXd& y) const
{
    double F = design_[0].F;
    Composition z = design_[0].feed;
    if (!fixedFlows_)
        feed_(t, F, z);
    Eigen::VectorXd scratch(y.size());
    ColumnReading first;
    columnRhs(0, t, y, scratch, F, z, &first);
    if (column == 0)
        return first;
    ColumnReading second;
    columnRhs(1, t, y, scratch, first.bottoms, first.xB, &second);
    return second;
}

std::vector<Composition> Plant::profile(int column, const Eigen::VectorXd& y) const
{
    std::vector<Composition> units;
    for (int u = 0; u < design_[column].stages + 2; ++u) {
        double holdup = 0.0;
        units.push_back(fractions(y, unitOffset(column, u), holdup));
    }
    return units;
}

} // namespace verstak::column
