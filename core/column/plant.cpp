#include "column/plant.h"

#include "column/thermo.h"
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
constexpr double kGasConstant = 8314.462618; // J/(kmol·K)
constexpr double kFullFraction = 2.0;   // a vessel is full (100 %) at twice its design (50 %) holdup

/// Overflow (kmol/h) of a vessel with holdup M, capacity Mmax and net inflow `net`: none
/// below 99.5 %, all of the excess inflow at 100 % (blended smoothly in between, so the
/// right-hand side stays continuous), and a pull-back if the integrator stepped past full.
double overflow(double M, double Mmax, double net)
{
    const double r = std::clamp((M / Mmax - 0.995) / 0.005, 0.0, 1.0);
    const double blend = r * r * (3.0 - 2.0 * r);
    return std::max(net, 0.0) * blend + std::max(M - Mmax, 0.0) * 3600.0 / 10.0;
}

} // namespace

double drawFactor(double holdup, double design)
{
    return holdup <= 0.0 ? 0.0 : 1.0 - std::exp(-holdup / (0.02 * design));
}

Plant::Plant(const Mixture& mixture, std::vector<ColumnDesign> design, FeedFunction feed, Actuation actuation)
    : mixture_(mixture), design_(std::move(design)), feed_(std::move(feed)), actuation_(actuation), nc_(mixture.size())
{
    int offset = 0;
    for (const ColumnDesign& d : design_) {
        offset_.push_back(offset);
        offset += nc_ * (d.stages + 2);
        Scratch s;
        const auto units = static_cast<std::size_t>(d.stages + 2);
        s.x.assign(units * static_cast<std::size_t>(nc_), 0.0);
        s.vapour.assign(units * static_cast<std::size_t>(nc_), 0.0);
        s.holdup.assign(units, 0.0);
        s.temperature.assign(units, 0.0);
        s.liquid.assign(units, 0.0);
        scratch_.push_back(std::move(s));
    }
    equipment_ = offset;
    quadrature_ = equipment_ + 2 * columns();
    size_ = quadrature_ + nc_ * (2 + 2 * columns()) + 2 * columns();
    valves_.assign(design_.size(), {});
    offsets_.assign(design_.size(), {});
    feedX_.assign(static_cast<std::size_t>(nc_), 0.0);
}

Eigen::VectorXd Plant::initialState(const Profiles& profiles, const std::vector<std::array<double, kValves>>& valves,
                                    const std::vector<double>& jacket_MPa)
{
    Eigen::VectorXd y = Eigen::VectorXd::Zero(size_);
    for (int c = 0; c < columns(); ++c) {
        const ColumnDesign& d = design_[static_cast<std::size_t>(c)];
        for (int u = 0; u < d.stages + 2; ++u) {
            const double holdup = u == 0 ? d.drumHoldup : u == d.stages + 1 ? d.reboilerHoldup : d.stageHoldup;
            const auto& x = profiles[static_cast<std::size_t>(c)][static_cast<std::size_t>(u)];
            for (int i = 0; i < nc_; ++i)
                y[unitOffset(c, u) + i] = holdup * x[static_cast<std::size_t>(i)];
        }
        if (static_cast<std::size_t>(c) < valves.size())
            for (int v = 0; v < kValves; ++v) {
                const double p = valves[static_cast<std::size_t>(c)][static_cast<std::size_t>(v)];
                valves_[static_cast<std::size_t>(c)][static_cast<std::size_t>(v)] = {p, p, p, 0.0};
            }
        y[jacketState(c)] = static_cast<std::size_t>(c) < jacket_MPa.size() ? jacket_MPa[static_cast<std::size_t>(c)]
                                                                            : 0.0;
        y[pressureState(c)] = d.pressure_Pa / 1000.0;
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
    const ValveMotion& m = valves_[static_cast<std::size_t>(column)][static_cast<std::size_t>(valve)];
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
    ValveMotion& m = valves_[static_cast<std::size_t>(column)][static_cast<std::size_t>(valve)];
    const double from = valvePosition(column, valve, t);
    const double start = m.commandAt(t, ramp_);
    m = {from, start, std::clamp(fraction, 0.0, 1.0), t};
}

void Plant::columnRhs(int c, double t, const Eigen::VectorXd& y, Eigen::VectorXd& dydt, double F, const double* z,
                      Flows& out) const
{
    const ColumnDesign& d = design_[static_cast<std::size_t>(c)];
    Scratch& s = scratch_[static_cast<std::size_t>(c)];
    const int n = d.stages;
    const int nc = nc_;
    const bool design = actuation_ == Actuation::Design;
    const bool valves = actuation_ == Actuation::Valves;
    const FlowOffsets& offset = offsets_[static_cast<std::size_t>(c)];
    auto valve = [&](int v) { return valvePosition(c, v, t); };

    // Compositions of every unit, then bubble points and equilibrium vapours of the stages
    // and the reboiler (the drum is a total condenser: no vapour).
    for (int u = 0; u < n + 2; ++u) {
        const int o = unitOffset(c, u);
        double total = 0.0;
        for (int i = 0; i < nc; ++i)
            total += y[o + i];
        s.holdup[static_cast<std::size_t>(u)] = total;
        const double denominator = total > 1e-12 ? total : 1e-12;
        double* x = s.x.data() + nc * u;
        for (int i = 0; i < nc; ++i)
            x[i] = std::max(y[o + i], 0.0) / denominator;
    }
    const bool raoult = mixture_.hasTemperatures();
    const double P = raoult ? (valves ? std::max(y[pressureState(c)], 0.01) * 1000.0 : d.pressure_Pa) : 0.0;
    for (int u = 1; u < n + 2; ++u) {
        const double* x = s.x.data() + nc * u;
        double T = 0.0;
        if (raoult) {
            double& guess = s.temperature[static_cast<std::size_t>(u)];
            T = mixture_.bubbleTemperature(x, P, guess);
            if (std::isfinite(T))
                guess = T;
        }
        mixture_.vapour(x, T, P, s.vapour.data() + nc * u);
    }
    const double MB = s.holdup[static_cast<std::size_t>(n + 1)];
    const double MD = s.holdup[0];
    const double tB = s.temperature[static_cast<std::size_t>(n + 1)];
    const double* xB = s.x.data() + nc * (n + 1);
    const double* yB = s.vapour.data() + nc * (n + 1);
    const double* xD = s.x.data();

    // Boil-up.
    double V = d.V;
    out.duty = out.steam = 0.0;
    const double reboilerDraw = drawFactor(MB, d.reboilerHoldup);
    if (valves && d.heating == Heating::Steam) {
        const double pJacket = std::clamp(y[jacketState(c)], 1e-3, 22.0);
        const double tSteam = steamSaturationTemperature(pJacket);
        out.duty = d.ua_W_per_K * std::max(tSteam - tB, 0.0) * reboilerDraw;
        V = out.duty / mixture_.heatOfVaporisation(yB, tB) * 3600.0;
        out.steam = out.duty / steamLatentHeat(tSteam);
    } else if (valves) {
        V = d.capacity[SteamValve] * valve(SteamValve) * reboilerDraw;
    } else if (!design) {
        V = std::max(d.V + offset.V, 0.0) * reboilerDraw;
    }

    // Liquid leaving each stage.
    for (int j = 1; j <= n; ++j) {
        const double lDesign = d.L + (j >= d.feedStage ? d.F : 0.0);
        const double M = s.holdup[static_cast<std::size_t>(j)];
        double l = lDesign;
        if (!design) {
            if (d.liquid == LiquidModel::Francis)
                l = lDesign * std::pow(std::max(M, 0.0) / d.stageHoldup, kWeirExponent);
            else
                l = std::max(lDesign + (M - d.stageHoldup) / d.tauL_s * 3600.0 + d.lambda * (V - d.V), 0.0);
        }
        s.liquid[static_cast<std::size_t>(j)] = l;
    }
    const double liquidIntoReboiler = s.liquid[static_cast<std::size_t>(n)];

    // Reflux, distillate, bottoms.
    const double drumDraw = drawFactor(MD, d.drumHoldup);
    double L = d.L, D = d.D, B = d.W;
    if (valves) {
        L = d.capacity[RefluxValve] * valve(RefluxValve) * drumDraw;
        D = d.capacity[DistillateValve] * valve(DistillateValve) * drumDraw;
        B = d.capacity[BottomsValve] * valve(BottomsValve) * reboilerDraw;
    } else if (!design) {
        L = std::max(d.L + offset.L, 0.0) * drumDraw;
        if (d.level == LevelControl::Ideal) {
            D = std::max(V - L, 0.0);
            B = std::max(liquidIntoReboiler - V, 0.0);
        } else {
            D = std::max(d.D + d.drumGain_per_h * (MD - d.drumHoldup) + offset.D, 0.0) * drumDraw;
            B = std::max(d.W + d.reboilerGain_per_h * (MB - d.reboilerHoldup) + offset.B, 0.0) * reboilerDraw;
        }
    }
    out.overflowD = design ? 0.0 : overflow(MD, kFullFraction * d.drumHoldup, V - L - D);
    out.overflowB = design ? 0.0 : overflow(MB, kFullFraction * d.reboilerHoldup, liquidIntoReboiler - V - B);

    // Component balances, kmol/s.
    for (int j = 1; j <= n; ++j) {
        const int o = unitOffset(c, j);
        const double* x = s.x.data() + nc * j;
        const double* yj = s.vapour.data() + nc * j;
        const double* xIn = s.x.data() + nc * (j - 1);          // reflux (drum) or the stage above
        const double lIn = j == 1 ? L : s.liquid[static_cast<std::size_t>(j - 1)];
        const double* yIn = s.vapour.data() + nc * (j + 1);     // the stage below or the reboiler
        const double lOut = s.liquid[static_cast<std::size_t>(j)];
        for (int i = 0; i < nc; ++i) {
            double rate = lIn * xIn[i] + V * yIn[i] - lOut * x[i] - V * yj[i];
            if (j == d.feedStage)
                rate += F * z[i];
            dydt[o + i] = rate / 3600.0;
        }
    }
    const double* xN = s.x.data() + nc * n;
    const double* yTop = s.vapour.data() + nc;
    for (int i = 0; i < nc; ++i) {
        dydt[unitOffset(c, n + 1) + i] = (liquidIntoReboiler * xN[i] - V * yB[i] - (B + out.overflowB) * xB[i]) / 3600.0;
        dydt[unitOffset(c, 0) + i] = (V * yTop[i] - (L + D + out.overflowD) * xD[i]) / 3600.0;
    }

    // Equipment lags.
    const int jacket = jacketState(c);
    const int pressure = pressureState(c);
    dydt[jacket] = valves && d.heating == Heating::Steam ? (d.header_MPa * valve(SteamValve) - y[jacket]) / kJacketLag_s
                                                         : 0.0;
    if (valves && raoult) {
        const double pDesign = d.pressure_Pa / 1000.0;
        const double pPump = kPumpFraction * pDesign;
        const double pEquilibrium = pPump + (pDesign - pPump) * (V / d.V) * (0.5 / std::max(valve(VacuumValve), 0.02));
        dydt[pressure] = (pEquilibrium - y[pressure]) / kColumnPressureLag_s;
    } else {
        dydt[pressure] = 0.0;
    }
    out.L = L;
    out.D = D;
    out.B = B;
    out.V = V;
    out.P = P;
}

void Plant::rhs(double t, const Eigen::VectorXd& y, Eigen::VectorXd& dydt) const
{
    double F = design_[0].F;
    std::vector<double>& z = feedX_;
    if (actuation_ == Actuation::Design)  // the design point is at the initial feed
        z = design_[0].feed;
    else
        feed_(t, F, z);
    const bool integrate = actuation_ != Actuation::Design;
    for (int i = 0; i < nc_; ++i)
        dydt[feedIntegral(i)] = integrate ? F * z[static_cast<std::size_t>(i)] / 3600.0 : 0.0;
    double feedFlow = F;
    const double* feedX = z.data();
    for (int c = 0; c < columns(); ++c) {
        const ColumnDesign& d = design_[static_cast<std::size_t>(c)];
        Flows flows;
        columnRhs(c, t, y, dydt, feedFlow, feedX, flows);
        const double* xD = unitX(c, 0);
        const double* xB = unitX(c, d.stages + 1);
        const bool last = c + 1 == columns();
        for (int i = 0; i < nc_; ++i) {
            dydt[productIntegral(c, i)] = integrate ? flows.D * xD[i] / 3600.0 : 0.0;
            dydt[overflowIntegral(c, i)] =
                integrate ? (flows.overflowD * xD[i] + flows.overflowB * xB[i]) / 3600.0 : 0.0;
            if (last)
                dydt[productIntegral(c + 1, i)] = integrate ? flows.B * xB[i] / 3600.0 : 0.0;
        }
        dydt[steamIntegral(c)] = integrate ? flows.steam : 0.0;
        dydt[boilupIntegral(c)] = integrate ? flows.V / 3600.0 : 0.0;
        feedFlow = flows.B;
        feedX = xB;
    }
}

ColumnReading Plant::read(int column, double t, const Eigen::VectorXd& y) const
{
    double F = design_[0].F;
    std::vector<double> z = design_[0].feed;
    if (actuation_ != Actuation::Design)
        feed_(t, F, z);
    Eigen::VectorXd scratch(y.size());
    double feedFlow = F;
    std::vector<double> feedX = z;
    for (int c = 0;; ++c) {
        const ColumnDesign& d = design_[static_cast<std::size_t>(c)];
        Flows flows;
        columnRhs(c, t, y, scratch, feedFlow, feedX.data(), flows);
        const Scratch& s = scratch_[static_cast<std::size_t>(c)];
        const int n = d.stages;
        if (c < column) {
            feedFlow = flows.B;
            feedX.assign(s.x.begin() + nc_ * (n + 1), s.x.begin() + nc_ * (n + 2));
            continue;
        }
        ColumnReading r;
        r.feed = feedFlow;
        r.feedX = feedX;
        r.reflux = flows.L;
        r.distillate = flows.D;
        r.bottoms = flows.B;
        r.boilup = flows.V;
        r.drumOverflow = flows.overflowD;
        r.sumpOverflow = flows.overflowB;
        r.xD.assign(s.x.begin(), s.x.begin() + nc_);
        r.xB.assign(s.x.begin() + nc_ * (n + 1), s.x.begin() + nc_ * (n + 2));
        r.drumHoldup = s.holdup[0];
        r.reboilerHoldup = s.holdup[static_cast<std::size_t>(n + 1)];
        r.tTop = s.temperature[1];
        r.tBottom = s.temperature[static_cast<std::size_t>(n + 1)];
        r.pColumn_kPa = flows.P / 1000.0;
        r.pJacket_MPa = d.heating == Heating::Steam ? y[jacketState(column)] : 0.0;
        r.duty_W = flows.duty;
        r.steam_kg_s = flows.steam;
        r.holdupX.assign(static_cast<std::size_t>(nc_), 0.0);
        for (int u = 0; u < n + 2; ++u) {
            r.holdup += s.holdup[static_cast<std::size_t>(u)];
            for (int i = 0; i < nc_; ++i)
                r.holdupX[static_cast<std::size_t>(i)] += std::max(y[unitOffset(column, u) + i], 0.0);
        }
        if (d.diameter_m > 0.0 && flows.V > 0.0) {
            // F-factor u·√ρ = ṁ / (A √ρ) at the top (lightest vapour) and the bottom; the larger counts.
            const double area = 0.25 * 3.14159265358979 * d.diameter_m * d.diameter_m;
            double worst = 0.0;
            for (int u : {1, n + 1}) {
                const double* yv = s.vapour.data() + nc_ * u;
                const double molar = mixture_.molarMass(yv);
                const double rho = d.vapourDensity > 0.0
                                       ? d.vapourDensity
                                       : flows.P * molar / (kGasConstant * s.temperature[static_cast<std::size_t>(u)]);
                worst = std::max(worst, flows.V / 3600.0 * molar / (area * std::sqrt(rho)));
            }
            r.flooding = 100.0 * worst / d.capacityFactor;
        }
        return r;
    }
}

std::vector<std::vector<double>> Plant::profile(int column, const Eigen::VectorXd& y) const
{
    std::vector<std::vector<double>> units;
    for (int u = 0; u < design_[static_cast<std::size_t>(column)].stages + 2; ++u) {
        const int o = unitOffset(column, u);
        double total = 0.0;
        for (int i = 0; i < nc_; ++i)
            total += y[o + i];
        std::vector<double> x(static_cast<std::size_t>(nc_));
        for (int i = 0; i < nc_; ++i)
            x[static_cast<std::size_t>(i)] = std::max(y[o + i], 0.0) / std::max(total, 1e-12);
        units.push_back(std::move(x));
    }
    return units;
}

} // namespace verstak::column
