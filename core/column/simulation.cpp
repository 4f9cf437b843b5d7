#include "column/simulation.h"

#include "column/fuzzy.h"
#include "column/pid.h"
#include "column/plant.h"
#include "column/tags.h"
#include "common/error.h"
#include "common/output.h"
#include "numerics/ode.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <unordered_map>

namespace verstak::column {

std::string schemeId(Scheme scheme) { return scheme == Scheme::Combined ? "combined" : "feedback"; }

std::string schemeLabel(Scheme scheme)
{
    return scheme == Scheme::Combined ? "Combined (feed-forward + fuzzy)" : "Feedback only";
}

std::string loopModeId(LoopMode mode)
{
    switch (mode) {
    case LoopMode::Manual: return "manual";
    case LoopMode::Auto: return "auto";
    case LoopMode::Cascade: return "cascade";
    }
    return "auto";
}

LoopMode parseLoopMode(const std::string& text, const std::string& where)
{
    if (text == "manual")
        return LoopMode::Manual;
    if (text == "auto")
        return LoopMode::Auto;
    if (text == "cascade")
        return LoopMode::Cascade;
    throw InputError(where, "unknown mode '" + text + "' (use manual, auto or cascade)");
}

namespace {

constexpr double kLevelAtDesign = 50.0;  // % level at the design holdup

/// First-order lag + Gaussian noise, sampled.
struct Transmitter
{
    double lag_s = 0.0;
    double noise = 0.0;       ///< σ
    bool relative = false;    ///< σ relative to |value|
    double state = 0.0;

    double sample(double truth, double dt, std::mt19937_64& rng, std::normal_distribution<double>& normal)
    {
        const double a = lag_s > 0.0 ? 1.0 - std::exp(-dt / lag_s) : 1.0;
        state += a * (truth - state);
        const double sigma = relative ? noise * std::abs(state) : noise;
        return sigma > 0.0 ? state + sigma * normal(rng) : state;
    }
};

enum Measurement { FeedFlow, FeedX, JacketP, ColumnP, RefluxF, DistF, XdM, XwM, BottomsF, SteamF, ReboilerL, DrumL,
                   BottomT, TopT, kMeasurements };

struct Loop
{
    LoopDefinition def;
    bool present = false;
    LoopMode mode = LoopMode::Auto;
    Pid pid{{}, false, 0.0, 100.0};
    double sp = 0.0;
    double op = 0.0;
    double pv = 0.0;
    std::string opUnit;
    bool cascadeAvailable = false;
};

struct ColumnControl
{
    std::array<Loop, 9> loops;                 ///< by LoopRole
    std::array<Transmitter, kMeasurements> transmitters;
    std::array<double, kMeasurements> measured{};
    double m4 = 0.0, m1 = 0.0, m2 = 0.0, m3 = 0.0; ///< model outputs (FY-k04, FY-k03, FY-k09, PY-k01)
    Composition vapourForM3{};                 ///< boil-up composition M3 assumes (design bottoms)
    std::unique_ptr<FuzzyRegulator> fuzzy;

    Loop& loop(LoopRole role) { return loops[static_cast<std::size_t>(role)]; }
    const Loop& loop(LoopRole role) const { return loops[static_cast<std::size_t>(role)]; }
};

struct Tracker
{
    int side = 0;              ///< 0 none, −1 low, +1 high active
    std::size_t index = 0;     ///< into violations
    double insideSince = std::numeric_limits<double>::quiet_NaN(); ///< back inside the band since (debounce)
};

Measurement pvMeasurement(LoopRole role)
{
    switch (role) {
    case LoopRole::SteamPressure: return JacketP;
    case LoopRole::ColumnPressure: return ColumnP;
    case LoopRole::Reflux: return RefluxF;
    case LoopRole::Distillate: return DistF;
    case LoopRole::Xd: return XdM;
    case LoopRole::Fuzzy:
    case LoopRole::Xw: return XwM;
    case LoopRole::BottomsLevel: return ReboilerL;
    case LoopRole::DrumLevel: return DrumL;
    }
    return XwM;
}

Composition normalised(Composition x)
{
    double sum = 0.0;
    for (double& v : x) {
        v = std::max(v, 0.0);
        sum += v;
    }
    for (double& v : x)
        v /= sum;
    return x;
}

} // namespace

struct Simulation::Impl
{
    Study study;
    Scheme scheme;
    std::array<ColumnDesign, 2> design{};
    std::unique_ptr<Plant> plant;
    std::unique_ptr<OdeStepper> stepper;
    double time = 0.0;
    long sampleCount = 0;
    std::array<ColumnControl, 2> control;
    std::vector<TagInfo> tags;
    std::vector<double> values;
    std::unordered_map<std::string, std::size_t> index;
    std::vector<Tracker> trackers;
    std::vector<Violation> violations;
    std::mt19937_64 rng;
    std::normal_distribution<double> normal{0.0, 1.0};
    std::array<double, 3> initialHoldup{};
    std::array<double, 2> outOfSpecColumn{};
    std::array<double, 3> outOfSpecProduct{};
    std::array<ColumnReading, 2> reading;

    Impl(const Study& s, Scheme sc) : study(s), scheme(sc), rng(s.instruments.seed) {}

    void feed(double t, double& F, Composition& z) const
    {
        double xM = 0.0, xD = 0.0;
        feedAt(study.scenario, t, F, xM, xD);
        z = normalised({xM, xD, 1.0 - xM - xD});
        F = std::max(F, 0.0);
    }

    // ---- construction ----------------------------------------------------------------------
    void designColumns();
    void settle();
    void buildTags();
    void initialiseControl();

    // ---- per sample ------------------------------------------------------------------------
    void sample(double dt);
    void controlColumn(int c, double dt);
    void runLoop(Loop& loop, double pv, double cascadeSp, double dt);
    void trackMaster(Loop& master, double op);
    void refreshValues();
    void checkViolations();
    void account(double dt);

    double& tag(const std::string& name) { return values[index.at(name)]; }
    double limit(const std::string& name, bool high) const
    {
        const TagInfo& t = tags[index.at(name)];
        return high ? t.high_limit : t.low_limit;
    }
    Loop& findLoop(const std::string& name, bool requirePresent = true)
    {
        for (auto& cc : control)
            for (auto& l : cc.loops)
                if (l.def.tag == name && (l.present || !requirePresent))
                    return l;
        throw InputError(name, "no such loop in the " + schemeLabel(scheme) + " scheme");
    }
    double boilupFromPressure(int c, double p_MPa) const;
    double pressureForBoilup(int c, double G) const;
};

// ---- design --------------------------------------------------------------------------------

void Simulation::Impl::designColumns()
{
    double F = 0.0;
    Composition z{};
    feed(0.0, F, z);
    for (int c = 0; c < 2; ++c) {
        const ColumnSpec& spec = study.columns[static_cast<std::size_t>(c)];
        const std::string where = "columns[" + std::to_string(c) + "]";
        ColumnDesign& d = design[static_cast<std::size_t>(c)];
        d.stages = static_cast<int>(std::round(spec.packingHeight_m / spec.hetp_m));
        d.feedStage = spec.feedStage;
        d.F = F;
        d.feed = z;
        const int lk = c;  // MEA in stage 1, DEA in stage 2
        d.D = F * (z[static_cast<std::size_t>(lk)] - spec.xwTarget) / (spec.xdTarget - spec.xwTarget);
        if (!(d.D > 0.0 && d.D < F))
            throw InputError(where, "balance (1) gives a distillate flow of " + formatNumber(d.D) + " kmol/h for a feed of " +
                                        formatNumber(F) + " kmol/h: the feed light-key fraction must lie between "
                                        "xw_target and xd_target");
        d.L = spec.refluxRatio * d.D;
        d.V = d.L + d.D;
        d.W = F - d.D;
        d.stageHoldup = spec.stageHoldup_kmol;
        d.drumHoldup = spec.drumHoldup_kmol;
        d.reboilerHoldup = spec.reboilerHoldup_kmol;
        d.pressure_Pa = spec.pressure_kPa * 1000.0;
        d.ua_W_per_K = spec.reboilerUA_kW_per_K * 1000.0;
        d.header_MPa = spec.steamHeader_MPa;
        d.capacity[RefluxValve] = spec.refluxMax_kmol_h;
        d.capacity[DistillateValve] = spec.distillateMax_kmol_h;
        d.capacity[BottomsValve] = spec.bottomsMax_kmol_h;
        auto capacity = [&](double flow, double max, const char* field) {
            if (flow > 0.9 * max)
                throw InputError(where + "." + field, "the design flow " + formatNumber(flow) +
                                                          " kmol/h needs more than 90 % of the valve capacity " +
                                                          formatNumber(max) + " kmol/h");
        };
        capacity(d.D, spec.distillateMax_kmol_h, "distillate_max_kmol_h");
        capacity(d.L, spec.refluxMax_kmol_h, "reflux_max_kmol_h");
        capacity(d.W, spec.bottomsMax_kmol_h, "bottoms_max_kmol_h");
        // The next column's feed: this one's bottoms, assuming the distillate impurity is the
        // next-heavier component (refined by settle()).
        Composition bottoms{};
        bottoms[static_cast<std::size_t>(lk)] = spec.xwTarget;
        for (int i = lk + 1; i < kComponents; ++i)
            bottoms[static_cast<std::size_t>(i)] = F * z[static_cast<std::size_t>(i)];
        bottoms[static_cast<std::size_t>(lk + 1)] -= d.D * (1.0 - spec.xdTarget);
        for (int i = 0; i < lk; ++i)
            bottoms[static_cast<std::size_t>(i)] = 0.0;
        double heavy = 0.0;
        for (int i = lk + 1; i < kComponents; ++i)
            heavy += std::max(bottoms[static_cast<std::size_t>(i)], 0.0);
        for (int i = lk + 1; i < kComponents; ++i)
            bottoms[static_cast<std::size_t>(i)] = std::max(bottoms[static_cast<std::size_t>(i)], 0.0) / heavy *
                                                   (1.0 - spec.xwTarget);
        if (c == 1)
            bottoms[0] = 0.0;
        F = d.W;
        z = normalised(bottoms);
        if (c == 0)
            z[0] = spec.xwTarget;  // stage 2 feed carries stage 1's bottoms MEA
    }
}

void Simulation::Impl::settle()
{
    // False transient at the design flows (holdups constant): integrate the compositions to
    // their steady state. Two passes: the second re-applies (1) to stage 2 with the stage 2
    // feed composition the first pass produced.
    Eigen::VectorXd y;
    for (int pass = 0; pass < 2; ++pass) {
        plant = std::make_unique<Plant>(design, [this](double t, double& F, Composition& z) { feed(t, F, z); });
        plant->setFixedFlows(true);
        if (pass == 0) {
            std::array<std::vector<Composition>, 2> profiles;
            for (int c = 0; c < 2; ++c) {
                const ColumnDesign& d = design[static_cast<std::size_t>(c)];
                const ColumnSpec& spec = study.columns[static_cast<std::size_t>(c)];
                Composition top{}, bottom{};
                top[static_cast<std::size_t>(c)] = spec.xdTarget;
                top[static_cast<std::size_t>(c + 1)] = 1.0 - spec.xdTarget;
                for (int i = 0; i < kComponents; ++i)
                    bottom[static_cast<std::size_t>(i)] =
                        (d.F * d.feed[static_cast<std::size_t>(i)] - d.D * top[static_cast<std::size_t>(i)]) / d.W;
                bottom = normalised(bottom);
                for (int u = 0; u < d.stages + 2; ++u) {
                    const double w = static_cast<double>(u) / (d.stages + 1);
                    Composition x{};
                    for (int i = 0; i < kComponents; ++i)
                        x[static_cast<std::size_t>(i)] =
                            (1.0 - w) * top[static_cast<std::size_t>(i)] + w * bottom[static_cast<std::size_t>(i)];
                    profiles[static_cast<std::size_t>(c)].push_back(normalised(x));
                }
            }
            y = plant->initialState(profiles, {}, {1.0, 1.0});
        }
        OdeOptions options;
        options.relativeTolerance = 1e-8;
        options.absoluteTolerance = 1e-12;
        options.maxSteps = 200000;
        OdeStepper stepper([this](double t, const Eigen::VectorXd& s, Eigen::VectorXd& d) { plant->rhs(t, s, d); }, 0.0,
                           y, options);
        double t = 0.0;
        const double smallestHoldup = std::min(design[0].stageHoldup, design[1].stageHoldup);
        Eigen::VectorXd previous = y;
        bool converged = false;
        for (int k = 0; k < 40 && !converged; ++k) {
            t += 20000.0;
            const Eigen::VectorXd& now = stepper.advanceTo(t);
            // High-purity profiles at fixed D creep for days (the impurity fronts move with the
            // tiny imbalance); settled = no holdup moves by 1e-4 of a stage holdup in 20 000 s.
            converged = (now - previous).lpNorm<Eigen::Infinity>() < 1e-4 * smallestHoldup;
            previous = now;
        }
        if (!converged)
            throw NumericError("the columns do not settle at their design flows (compositions still moving after " +
                               formatNumber(t / 3600.0) + " h)");
        y = previous;
        if (pass == 0) {
            // Stage 2 feed = stage 1 bottoms as settled; re-apply (1) there.
            const ColumnReading first = plant->read(0, 0.0, y);
            ColumnDesign& d2 = design[1];
            const ColumnSpec& spec = study.columns[1];
            d2.feed = first.xB;
            d2.D = d2.F * (d2.feed[1] - spec.xwTarget) / (spec.xdTarget - spec.xwTarget);
            if (!(d2.D > 0.0 && d2.D < d2.F))
                throw InputError("columns[1]", "balance (1) gives no distillate flow between 0 and the feed for the "
                                               "stage 2 feed DEA fraction " + formatNumber(d2.feed[1]));
            d2.L = spec.refluxRatio * d2.D;
            d2.V = d2.L + d2.D;
            d2.W = d2.F - d2.D;
        }
    }

    // Switch to the dynamic model at the same point: valves at the design flows, jackets at
    // the pressure that gives the design boil-up, vacuum valves half open.
    std::array<std::array<double, kValves>, 2> valves{};
    std::array<double, 2> jacket{};
    std::array<std::vector<Composition>, 2> profiles;
    for (int c = 0; c < 2; ++c) {
        const ColumnDesign& d = design[static_cast<std::size_t>(c)];
        const ColumnSpec& spec = study.columns[static_cast<std::size_t>(c)];
        const ColumnReading r = plant->read(c, 0.0, y);
        profiles[static_cast<std::size_t>(c)] = plant->profile(c, y);
        const Composition yB = equilibriumVapour(r.xB, r.tBottom, d.pressure_Pa);
        const double hvap = mixtureHeatOfVaporisation(yB, r.tBottom);
        control[static_cast<std::size_t>(c)].vapourForM3 = yB;
        const double duty = d.V / 3600.0 * hvap;
        const double tSteam = r.tBottom + duty / d.ua_W_per_K;
        const double tHeader = steamSaturationTemperature(d.header_MPa);
        const std::string where = "columns[" + std::to_string(c) + "]";
        if (tSteam > tHeader - 2.0)
            throw InputError(where + ".steam_header_MPa",
                             "the design boil-up " + formatNumber(d.V) + " kmol/h needs steam at " +
                                 formatNumber(tSteam - 273.15, 4) + " °C, but the header at " +
                                 formatNumber(spec.steamHeader_MPa) + " MPa condenses at " +
                                 formatNumber(tHeader - 273.15, 4) + " °C (raise it, the U·A or the column vacuum)");
        jacket[static_cast<std::size_t>(c)] = steamSaturationPressure(tSteam);
        valves[static_cast<std::size_t>(c)][SteamValve] = jacket[static_cast<std::size_t>(c)] / d.header_MPa;
        const double draw = 1.0 - std::exp(-50.0);
        valves[static_cast<std::size_t>(c)][RefluxValve] = d.L / d.capacity[RefluxValve] / draw;
        valves[static_cast<std::size_t>(c)][DistillateValve] = d.D / d.capacity[DistillateValve] / draw;
        valves[static_cast<std::size_t>(c)][BottomsValve] = d.W / d.capacity[BottomsValve] / draw;
        valves[static_cast<std::size_t>(c)][VacuumValve] = 0.5;
    }
    plant = std::make_unique<Plant>(design, [this](double t, double& F, Composition& z) { feed(t, F, z); });
    plant->setCommandRamp(study.sample_s);
    const Eigen::VectorXd y0 = plant->initialState(profiles, valves, jacket);
    OdeOptions options;
    options.relativeTolerance = study.relativeTolerance;
    options.absoluteTolerance = study.absoluteTolerance;
    options.maxSteps = 100000;
    // Units are chained (liquid down, vapour up): stage j couples to j ± 1, three states
    // each. The far couplings (boil-up into every stage, column pressure, stage 2 feed,
    // integrals) stay outside the Newton band.
    options.upperBandwidth = options.lowerBandwidth = 2 * kComponents - 1;
    stepper = std::make_unique<OdeStepper>(
        [this](double t, const Eigen::VectorXd& s, Eigen::VectorXd& d) { plant->rhs(t, s, d); }, 0.0, y0, options);
    for (int c = 0; c < 2; ++c) {
        reading[static_cast<std::size_t>(c)] = plant->read(c, 0.0, y0);
        for (int i = 0; i < kComponents; ++i)
            initialHoldup[static_cast<std::size_t>(i)] +=
                reading[static_cast<std::size_t>(c)].holdupX[static_cast<std::size_t>(i)];
    }
}

double Simulation::Impl::boilupFromPressure(int c, double p_MPa) const
{
    const ColumnDesign& d = design[static_cast<std::size_t>(c)];
    const ColumnControl& cc = control[static_cast<std::size_t>(c)];
    const double tB = cc.measured[BottomT];
    const double hvap = mixtureHeatOfVaporisation(cc.vapourForM3, tB);
    const double tSat = steamSaturationTemperature(std::max(p_MPa, 1e-3));
    return d.ua_W_per_K * std::max(tSat - tB, 0.0) / hvap * 3600.0;
}

double Simulation::Impl::pressureForBoilup(int c, double G) const
{
    // M3: reboiler model inverted — duty G·ΔHvap = U·A·(T_sat(P) − T_bottom).
    const ColumnDesign& d = design[static_cast<std::size_t>(c)];
    const ColumnControl& cc = control[static_cast<std::size_t>(c)];
    const double tB = cc.measured[BottomT];
    const double hvap = mixtureHeatOfVaporisation(cc.vapourForM3, tB);
    const double duty = std::max(G, 0.0) / 3600.0 * hvap;
    const double tSat = std::min(tB + duty / d.ua_W_per_K, 640.0);
    return std::clamp(steamSaturationPressure(std::max(tSat, 274.0)), 0.001, d.header_MPa);
}

// ---- tags and control ----------------------------------------------------------------------

void Simulation::Impl::buildTags()
{
    tags = tagCatalogue();
    for (std::size_t i = 0; i < tags.size(); ++i)
        index[tags[i].tag] = i;
    // Default regulation bands, then the study's.
    for (int c = 0; c < 2; ++c) {
        const ColumnSpec& spec = study.columns[static_cast<std::size_t>(c)];
        tags[index.at(tagName("AT", c, 5))].low_limit = 2.0 * spec.xdTarget - 1.0;
        tags[index.at(tagName("AT", c, 6))].high_limit = 2.0 * spec.xwTarget;
        for (const char* level : {"LT-%01", "LT-%03"}) {
            const std::string name = std::string(level).replace(3, 1, std::to_string(c + 1));
            tags[index.at(name)].low_limit = 20.0;
            tags[index.at(name)].high_limit = 80.0;
        }
        tags[index.at(tagName("PT", c, 2))].low_limit = 0.8 * spec.pressure_kPa;
        tags[index.at(tagName("PT", c, 2))].high_limit = 1.2 * spec.pressure_kPa;
    }
    for (const auto& [name, band] : study.limits) {
        tags[index.at(name)].low_limit = band.first;
        tags[index.at(name)].high_limit = band.second;
    }
    values.assign(tags.size(), 0.0);
    trackers.assign(tags.size(), {});
}

void Simulation::Impl::initialiseControl()
{
    const bool combined = scheme == Scheme::Combined;
    const Instruments& in = study.instruments;
    for (int c = 0; c < 2; ++c) {
        ColumnControl& cc = control[static_cast<std::size_t>(c)];
        const ColumnDesign& d = design[static_cast<std::size_t>(c)];
        const ColumnSpec& spec = study.columns[static_cast<std::size_t>(c)];
        const ColumnReading& r = reading[static_cast<std::size_t>(c)];
        auto setup = [&](Measurement m, double lag, double noise, bool relative, double truth) {
            cc.transmitters[m] = {lag, noise, relative, truth};
            cc.measured[m] = truth;
        };
        const int lk = c;
        setup(FeedFlow, in.flowLag_s, in.flowNoise, true, r.feed);
        setup(FeedX, in.analyzerLag_s, in.analyzerNoise, false, r.feedX[static_cast<std::size_t>(lk)]);
        setup(JacketP, in.pressureLag_s, in.pressureNoise, true, r.pJacket_MPa);
        setup(ColumnP, in.pressureLag_s, in.pressureNoise, true, r.pColumn_kPa);
        setup(RefluxF, in.flowLag_s, in.flowNoise, true, r.reflux);
        setup(DistF, in.flowLag_s, in.flowNoise, true, r.distillate);
        setup(XdM, in.analyzerLag_s, in.analyzerNoise, false, r.xD[static_cast<std::size_t>(lk)]);
        setup(XwM, in.analyzerLag_s, in.analyzerNoise, false, r.xB[static_cast<std::size_t>(lk)]);
        setup(BottomsF, in.flowLag_s, in.flowNoise, true, r.bottoms);
        setup(SteamF, in.flowLag_s, in.flowNoise, true, r.steam_kg_s * 3.6);
        setup(ReboilerL, in.levelLag_s, in.levelNoise, false, kLevelAtDesign * r.reboilerHoldup / d.reboilerHoldup);
        setup(DrumL, in.levelLag_s, in.levelNoise, false, kLevelAtDesign * r.drumHoldup / d.drumHoldup);
        setup(BottomT, in.temperatureLag_s, 0.0, false, r.tBottom);
        setup(TopT, in.temperatureLag_s, 0.0, false, r.tTop);
        if (combined)
            cc.fuzzy = std::make_unique<FuzzyRegulator>(study.fuzzy.rules, "fuzzy.rules");

        for (const LoopDefinition& def : loopCatalogue()) {
            if (def.column != c)
                continue;
            Loop& l = cc.loop(def.role);
            l.def = def;
            l.present = combined ? def.combined : def.feedback;
            // Defaults: tuning, direction, output range, initial SP/OP, cascade source.
            Pid::Tuning t;
            bool direct = false;
            double lo = 0.0, hi = 100.0;
            l.opUnit = "%";
            switch (def.role) {
            case LoopRole::SteamPressure:
                t = {25.0 / d.header_MPa, 20.0, 0.0};
                l.sp = r.pJacket_MPa;
                l.op = 100.0 * r.pJacket_MPa / d.header_MPa;
                l.cascadeAvailable = true;
                break;
            case LoopRole::ColumnPressure:
                t = {0.5 / (0.014 * spec.pressure_kPa), 30.0, 0.0};
                direct = true;
                l.sp = spec.pressure_kPa;
                l.op = 50.0;
                break;
            case LoopRole::Reflux:
                t = {50.0 / d.capacity[RefluxValve], 5.0, 0.0};
                l.sp = d.L;
                l.op = 100.0 * d.L / d.capacity[RefluxValve];
                l.cascadeAvailable = true;
                break;
            case LoopRole::Distillate:
                t = {50.0 / d.capacity[DistillateValve], 5.0, 0.0};
                l.sp = d.D;
                l.op = 100.0 * d.D / d.capacity[DistillateValve];
                l.cascadeAvailable = true;
                break;
            case LoopRole::Xd:
                l.sp = spec.xdTarget;
                if (combined) {
                    t = {100.0, 1800.0, 0.0};  // coarse: α per unit Xd
                    lo = spec.alphaMin;
                    hi = spec.alphaMax;
                    l.op = spec.refluxRatio;
                    l.opUnit = "";
                } else {
                    t = {50.0 * d.D, 2400.0, 0.0};
                    lo = spec.alphaMin * d.D;   // the same reflux floor as P5's α range
                    hi = std::min(spec.alphaMax * d.D, d.capacity[RefluxValve]);
                    l.op = d.L;
                    l.opUnit = "kmol/h";
                }
                break;
            case LoopRole::Fuzzy:
                t = {study.fuzzy.gain, 0.0, 0.0};
                lo = -study.fuzzy.deltaMax_kmol_h;
                hi = study.fuzzy.deltaMax_kmol_h;
                l.sp = spec.xwTarget;
                l.op = 0.0;
                l.opUnit = "kmol/h";
                break;
            case LoopRole::Xw:
                t = {10.0, 2400.0, 0.0};
                direct = true;
                lo = 0.01;
                hi = d.header_MPa;
                l.sp = spec.xwTarget;
                l.op = r.pJacket_MPa;
                l.opUnit = "MPa";
                break;
            case LoopRole::BottomsLevel:
                t = {2.0, 600.0, 0.0};
                direct = true;
                l.sp = kLevelAtDesign;
                l.op = 100.0 * d.W / d.capacity[BottomsValve];
                break;
            case LoopRole::DrumLevel:
                l.sp = kLevelAtDesign;
                l.opUnit = "kmol/h";
                if (combined) {
                    t = {0.02 * d.V, 900.0, 0.0};
                    lo = -0.3 * d.V;
                    hi = 0.3 * d.V;
                    l.op = 0.0;
                } else {
                    t = {0.02 * d.V, 600.0, 0.0};
                    direct = true;
                    hi = d.capacity[DistillateValve];
                    l.op = d.D;
                }
                break;
            }
            l.mode = l.cascadeAvailable ? LoopMode::Cascade : LoopMode::Auto;
            if (auto it = study.loops.find(def.tag); it != study.loops.end()) {
                t = {it->second.kp, it->second.ti_s, it->second.td_s};
                if (def.role == LoopRole::Fuzzy)
                    t.ti_s = t.td_s = 0.0;
                if (!it->second.mode.empty()) {
                    l.mode = parseLoopMode(it->second.mode, "loops." + def.tag + ".mode");
                    if (l.mode == LoopMode::Cascade && !l.cascadeAvailable)
                        throw InputError("loops." + def.tag + ".mode", "this loop has no cascade source");
                }
            }
            l.pid = Pid(t, direct, lo, hi);
        }
        for (Loop& l : cc.loops) {
            const double pv = cc.measured[pvMeasurement(l.def.role)];
            l.pv = pv;
            l.pid.track(l.op, l.sp, pv);
        }
    }
}

void Simulation::Impl::runLoop(Loop& loop, double pv, double cascadeSp, double dt)
{
    loop.pv = pv;
    if (loop.mode == LoopMode::Cascade && std::isfinite(cascadeSp))
        loop.sp = cascadeSp;
    if (loop.mode == LoopMode::Manual)
        loop.pid.track(loop.op, loop.sp, pv);
    else
        loop.op = loop.pid.update(loop.sp, pv, dt);
}

void Simulation::Impl::trackMaster(Loop& master, double op)
{
    master.op = std::clamp(op, master.pid.opLow(), master.pid.opHigh());
    master.pid.track(master.op, master.sp, master.pv);
}

void Simulation::Impl::controlColumn(int c, double dt)
{
    ColumnControl& cc = control[static_cast<std::size_t>(c)];
    const ColumnDesign& d = design[static_cast<std::size_t>(c)];
    const ColumnReading& r = reading[static_cast<std::size_t>(c)];
    const int lk = c;
    const double truth[kMeasurements] = {r.feed, r.feedX[static_cast<std::size_t>(lk)], r.pJacket_MPa, r.pColumn_kPa,
                                         r.reflux, r.distillate, r.xD[static_cast<std::size_t>(lk)],
                                         r.xB[static_cast<std::size_t>(lk)], r.bottoms, r.steam_kg_s * 3.6,
                                         kLevelAtDesign * r.reboilerHoldup / d.reboilerHoldup,
                                         kLevelAtDesign * r.drumHoldup / d.drumHoldup, r.tBottom, r.tTop};
    for (int m = 0; m < kMeasurements; ++m)
        cc.measured[static_cast<std::size_t>(m)] =
            cc.transmitters[static_cast<std::size_t>(m)].sample(truth[m], dt, rng, normal);
    const auto& pv = cc.measured;
    const double nan = kNoLimit;

    Loop& steam = cc.loop(LoopRole::SteamPressure);
    Loop& vacuum = cc.loop(LoopRole::ColumnPressure);
    Loop& reflux = cc.loop(LoopRole::Reflux);
    Loop& distillate = cc.loop(LoopRole::Distillate);
    Loop& xd = cc.loop(LoopRole::Xd);
    Loop& fuzzy = cc.loop(LoopRole::Fuzzy);
    Loop& xw = cc.loop(LoopRole::Xw);
    Loop& bottomsLevel = cc.loop(LoopRole::BottomsLevel);
    Loop& drumLevel = cc.loop(LoopRole::DrumLevel);

    runLoop(vacuum, pv[ColumnP], nan, dt);
    runLoop(bottomsLevel, pv[ReboilerL], nan, dt);

    if (scheme == Scheme::Combined) {
        const double xdSp = xd.sp;
        const double xwSp = fuzzy.sp;
        // Masters first (their outputs feed the models), then the slaves in cascade.
        runLoop(xd, pv[XdM], nan, dt);                                  // P5: α
        fuzzy.pv = pv[XwM];
        if (fuzzy.mode != LoopMode::Manual) {                           // P4: ΔD, integrated
            const double u = cc.fuzzy->evaluate((pv[XdM] - xdSp) / study.fuzzy.xdScale,
                                                (pv[XwM] - xwSp) / study.fuzzy.xwScale);
            // Integrated correction; while no rule asks for a move it bleeds back to M4's D, so
            // a correction made during one upset does not linger into the next.
            const double bleed = study.fuzzy.bleed_s > 0.0 && std::abs(u) < 1e-9 ? dt / study.fuzzy.bleed_s : 0.0;
            fuzzy.op = std::clamp(fuzzy.op * (1.0 - bleed) + fuzzy.pid.tuning().kp * u * dt / 60.0,
                                  fuzzy.pid.opLow(), fuzzy.pid.opHigh());
        }
        runLoop(drumLevel, pv[DrumL], nan, dt);                         // G trim
        const double alpha = xd.op;
        cc.m4 = std::clamp(pv[FeedFlow] * (pv[FeedX] - xwSp) / (xdSp - xwSp), 0.0, d.capacity[DistillateValve]);
        runLoop(distillate, pv[DistF], std::clamp(cc.m4 + fuzzy.op, 0.0, d.capacity[DistillateValve]), dt);
        const double dSp = distillate.sp;
        cc.m1 = alpha * dSp;
        runLoop(reflux, pv[RefluxF], std::min(cc.m1, d.capacity[RefluxValve]), dt);
        cc.m2 = std::max((alpha + 1.0) * dSp + drumLevel.op, 0.0);
        cc.m3 = pressureForBoilup(c, cc.m2);
        runLoop(steam, pv[JacketP], cc.m3, dt);
        // Bumpless return to cascade: what feeds a slave that is not in cascade follows it.
        if (distillate.mode != LoopMode::Cascade)
            fuzzy.op = std::clamp(distillate.sp - cc.m4, fuzzy.pid.opLow(), fuzzy.pid.opHigh());
        if (reflux.mode != LoopMode::Cascade && dSp > 1e-6 && xd.mode != LoopMode::Manual)
            trackMaster(xd, reflux.sp / dSp);
        if (steam.mode != LoopMode::Cascade && drumLevel.mode != LoopMode::Manual)
            trackMaster(drumLevel, boilupFromPressure(c, steam.sp) - (alpha + 1.0) * dSp);
    } else {
        cc.m1 = cc.m2 = cc.m3 = cc.m4 = 0.0;
        runLoop(xd, pv[XdM], nan, dt);                                  // Xd → reflux SP
        runLoop(xw, pv[XwM], nan, dt);                                  // Xw → steam pressure SP
        runLoop(drumLevel, pv[DrumL], nan, dt);                         // drum level → distillate SP
        runLoop(reflux, pv[RefluxF], xd.op, dt);
        runLoop(distillate, pv[DistF], drumLevel.op, dt);
        runLoop(steam, pv[JacketP], xw.op, dt);
        if (reflux.mode != LoopMode::Cascade && xd.mode != LoopMode::Manual)
            trackMaster(xd, reflux.sp);
        if (steam.mode != LoopMode::Cascade && xw.mode != LoopMode::Manual)
            trackMaster(xw, steam.sp);
        if (distillate.mode != LoopMode::Cascade && drumLevel.mode != LoopMode::Manual)
            trackMaster(drumLevel, distillate.sp);
    }

    plant->setValveCommand(c, SteamValve, steam.op / 100.0, time);
    plant->setValveCommand(c, VacuumValve, vacuum.op / 100.0, time);
    plant->setValveCommand(c, RefluxValve, reflux.op / 100.0, time);
    plant->setValveCommand(c, DistillateValve, distillate.op / 100.0, time);
    plant->setValveCommand(c, BottomsValve, bottomsLevel.op / 100.0, time);
}

void Simulation::Impl::refreshValues()
{
    for (int c = 0; c < 2; ++c) {
        const ColumnControl& cc = control[static_cast<std::size_t>(c)];
        const ColumnReading& r = reading[static_cast<std::size_t>(c)];
        const auto& m = cc.measured;
        const int lk = c;
        tag(tagName("FT", c, 1)) = m[FeedFlow];
        tag(tagName("AT", c, 1)) = m[FeedX];
        tag(tagName("PT", c, 1)) = m[JacketP];
        tag(tagName("PT", c, 2)) = m[ColumnP];
        tag(tagName("FT", c, 3)) = m[RefluxF];
        tag(tagName("FT", c, 4)) = m[DistF];
        tag(tagName("AT", c, 5)) = m[XdM];
        tag(tagName("AT", c, 6)) = m[XwM];
        tag(tagName("FT", c, 7)) = m[BottomsF];
        tag(tagName("FT", c, 8)) = m[SteamF];
        tag(tagName("LT", c, 1)) = m[ReboilerL];
        tag(tagName("LT", c, 3)) = m[DrumL];
        tag(tagName("TT", c, 1)) = m[BottomT];
        tag(tagName("TT", c, 2)) = m[TopT];
        tag(tagName("FI", c, 9)) = r.boilup;
        tag(tagName("XI", c, 5)) = r.xD[static_cast<std::size_t>(lk)];
        tag(tagName("XI", c, 6)) = r.xB[static_cast<std::size_t>(lk)];
        if (c == 1)
            tag(tagName("XI", c, 7)) = r.xB[2];
        tag(tagName("JI", c, 1)) = r.duty_W / 1000.0;
        tag(tagName("FY", c, 4)) = cc.m4;
        tag(tagName("FY", c, 3)) = cc.m1;
        tag(tagName("FY", c, 9)) = cc.m2;
        tag(tagName("PY", c, 1)) = cc.m3;
        for (const Loop& l : cc.loops) {
            tag(l.def.tag + ".SP") = l.present ? l.sp : 0.0;
            tag(l.def.tag + ".OP") = l.present ? l.op : 0.0;
        }
    }
}

void Simulation::Impl::checkViolations()
{
    for (std::size_t i = 0; i < tags.size(); ++i) {
        const TagInfo& t = tags[i];
        if (!std::isfinite(t.low_limit) && !std::isfinite(t.high_limit))
            continue;
        const double v = values[i];
        Tracker& tr = trackers[i];
        if (tr.side != 0) {
            Violation& active = violations[tr.index];
            const bool inside = tr.side < 0 ? v >= active.limit : v <= active.limit;
            if (!inside) {
                tr.insideSince = kNoLimit;
                active.peak = tr.side < 0 ? std::min(active.peak, v) : std::max(active.peak, v);
                continue;
            }
            if (!std::isfinite(tr.insideSince))
                tr.insideSince = time;
            if (time - tr.insideSince >= study.violationHold_s) {
                active.end_s = tr.insideSince;
                tr = {};
            } else {
                continue;
            }
        }
        if (std::isfinite(t.low_limit) && v < t.low_limit) {
            violations.push_back({t.tag, "low", time, kNoLimit, v, t.low_limit});
            tr = {-1, violations.size() - 1, kNoLimit};
        } else if (std::isfinite(t.high_limit) && v > t.high_limit) {
            violations.push_back({t.tag, "high", time, kNoLimit, v, t.high_limit});
            tr = {1, violations.size() - 1, kNoLimit};
        }
    }
}

void Simulation::Impl::account(double dt)
{
    for (int c = 0; c < 2; ++c) {
        const ColumnReading& r = reading[static_cast<std::size_t>(c)];
        const double xd = r.xD[static_cast<std::size_t>(c)];
        const double xw = r.xB[static_cast<std::size_t>(c)];
        const double xdLow = limit(tagName("AT", c, 5), false);
        const double xwHigh = limit(tagName("AT", c, 6), true);
        const bool xdOut = std::isfinite(xdLow) && xd < xdLow;
        const bool xwOut = std::isfinite(xwHigh) && xw > xwHigh;
        if (xdOut || xwOut)
            outOfSpecColumn[static_cast<std::size_t>(c)] += dt;
        if (xdOut)
            outOfSpecProduct[static_cast<std::size_t>(c)] += dt;   // MEA (c = 0), DEA (c = 1)
        if (c == 1 && xwOut)
            outOfSpecProduct[2] += dt;                             // TEA
    }
}

void Simulation::Impl::sample(double dt)
{
    const Eigen::VectorXd& y = stepper->state();
    for (int c = 0; c < 2; ++c)
        reading[static_cast<std::size_t>(c)] = plant->read(c, time, y);
    for (int c = 0; c < 2; ++c)
        controlColumn(c, dt);
    refreshValues();
    checkViolations();
    account(dt);
}

// ---- public ----------------------------------------------------------------------------------

Simulation::Simulation(const Study& study, Scheme scheme) : impl_(std::make_unique<Impl>(study, scheme))
{
    if (study.columns.size() != 2)
        throw InputError("columns", "expected exactly 2 columns");
    impl_->designColumns();
    impl_->settle();
    impl_->buildTags();
    impl_->initialiseControl();
    impl_->refreshValues();
}

Simulation::~Simulation() = default;

const Study& Simulation::study() const { return impl_->study; }
Scheme Simulation::scheme() const { return impl_->scheme; }
double Simulation::time() const { return impl_->time; }

void Simulation::advance(double dt_s)
{
    if (!(dt_s >= 0.0) || !std::isfinite(dt_s))
        throw InputError("advance", "the time step must be finite and non-negative");
    Impl& s = *impl_;
    const double target = s.time + dt_s;
    const double ts = s.study.sample_s;
    while (s.time < target - 1e-9 * ts) {
        const double nextSample = static_cast<double>(s.sampleCount + 1) * ts;
        const double to = std::min(target, nextSample);
        s.stepper->advanceTo(to);
        s.time = to;
        if (to >= nextSample - 1e-9 * ts) {
            s.time = nextSample;
            ++s.sampleCount;
            s.sample(ts);
        }
    }
}

const std::vector<TagInfo>& Simulation::tags() const { return impl_->tags; }
const std::vector<double>& Simulation::values() const { return impl_->values; }

std::size_t Simulation::tagIndex(const std::string& tag) const
{
    const auto it = impl_->index.find(tag);
    if (it == impl_->index.end())
        throw InputError(tag, "no such tag");
    return it->second;
}

double Simulation::value(const std::string& tag) const { return impl_->values[tagIndex(tag)]; }

std::vector<LoopState> Simulation::loops() const
{
    std::vector<LoopState> out;
    for (const auto& cc : impl_->control)
        for (const Loop& l : cc.loops) {
            if (!l.present)
                continue;
            LoopState st;
            st.tag = l.def.tag;
            st.description = l.def.description;
            st.pv_tag = l.def.pvTag;
            st.pv = l.pv;
            st.sp = l.sp;
            st.op = l.op;
            st.mode = l.mode;
            st.kp = l.pid.tuning().kp;
            st.ti_s = l.pid.tuning().ti_s;
            st.td_s = l.pid.tuning().td_s;
            st.op_low = l.pid.opLow();
            st.op_high = l.pid.opHigh();
            st.op_unit = l.opUnit;
            st.cascade_available = l.cascadeAvailable;
            out.push_back(st);
        }
    return out;
}

void Simulation::setMode(const std::string& loop, LoopMode mode)
{
    Loop& l = impl_->findLoop(loop);
    if (mode == LoopMode::Cascade && !l.cascadeAvailable)
        throw InputError(loop, "this loop has no cascade source (use manual or auto)");
    // Bumpless: the PID continues from its present output; SP stays where it is.
    l.mode = mode;
    l.pid.track(l.op, l.sp, l.pv);
}

void Simulation::setSetpoint(const std::string& loop, double sp)
{
    Loop& l = impl_->findLoop(loop);
    if (!std::isfinite(sp))
        throw InputError(loop, "the set-point must be a finite number");
    if (l.mode == LoopMode::Cascade)
        throw InputError(loop, "the set-point comes from the cascade; switch the loop to auto first");
    const bool fraction = l.def.role == LoopRole::Xd || l.def.role == LoopRole::Xw || l.def.role == LoopRole::Fuzzy;
    if (sp < 0.0 || (fraction && sp >= 1.0))
        throw InputError(loop, "set-point " + formatNumber(sp) + " is outside the physical range");
    // Xd, Xw set-points are shared by M4, P4 and P5: keep the pair consistent.
    ColumnControl& cc = impl_->control[static_cast<std::size_t>(l.def.column)];
    if (l.def.role == LoopRole::Xd && !(sp > cc.loop(LoopRole::Fuzzy).sp))
        throw InputError(loop, "impossible target: Xd set-point must exceed the Xw set-point");
    if ((l.def.role == LoopRole::Fuzzy || l.def.role == LoopRole::Xw) && !(sp < cc.loop(LoopRole::Xd).sp))
        throw InputError(loop, "impossible target: Xw set-point must be below the Xd set-point");
    l.sp = sp;
    if (l.def.role == LoopRole::Fuzzy)
        cc.loop(LoopRole::Xw).sp = sp;
    if (l.def.role == LoopRole::Xw)
        cc.loop(LoopRole::Fuzzy).sp = sp;
}

void Simulation::setOutput(const std::string& loop, double op)
{
    Loop& l = impl_->findLoop(loop);
    if (l.mode != LoopMode::Manual)
        throw InputError(loop, "the output can be set in manual mode only");
    if (!std::isfinite(op))
        throw InputError(loop, "the output must be a finite number");
    l.op = std::clamp(op, l.pid.opLow(), l.pid.opHigh());
    l.pid.track(l.op, l.sp, l.pv);
}

void Simulation::setTuning(const std::string& loop, double kp, double ti_s, double td_s)
{
    Loop& l = impl_->findLoop(loop);
    if (!(kp >= 0.0) || !(ti_s >= 0.0) || !(td_s >= 0.0) || !std::isfinite(kp + ti_s + td_s))
        throw InputError(loop, "tuning must be finite and non-negative (kp ≥ 0, ti ≥ 0, td ≥ 0)");
    if (l.def.role == LoopRole::Fuzzy)
        ti_s = td_s = 0.0;
    l.pid.setTuning({kp, ti_s, td_s}, l.sp, l.pv);
}

std::pair<long, long> Simulation::solverWork() const
{
    return {impl_->stepper->steps(), impl_->stepper->rhsEvaluations()};
}

const std::vector<Violation>& Simulation::violations() const { return impl_->violations; }

Accounting Simulation::accounting() const
{
    const Impl& s = *impl_;
    const Eigen::VectorXd& y = s.stepper->state();
    Accounting a;
    a.time_s = s.time;
    std::array<double, 3> feed{}, out{}, holdup{};
    std::array<std::array<double, 3>, 3> product{};
    for (int i = 0; i < kComponents; ++i) {
        feed[static_cast<std::size_t>(i)] = y[s.plant->feedIntegral(i)];
        for (int p = 0; p < 3; ++p) {
            product[static_cast<std::size_t>(p)][static_cast<std::size_t>(i)] = y[s.plant->productIntegral(p, i)];
            out[static_cast<std::size_t>(i)] += y[s.plant->productIntegral(p, i)];
        }
        for (int c = 0; c < 2; ++c)
            holdup[static_cast<std::size_t>(i)] += s.reading[static_cast<std::size_t>(c)].holdupX[static_cast<std::size_t>(i)];
    }
    double feedTotal = 0.0, outTotal = 0.0, changeTotal = 0.0;
    for (std::size_t i = 0; i < 3; ++i) {
        const double change = holdup[i] - s.initialHoldup[i];
        feedTotal += feed[i];
        outTotal += out[i];
        changeTotal += change;
        a.componentClosure[i] = feed[i] > 0.0 ? std::abs(feed[i] - out[i] - change) / feed[i] : 0.0;
    }
    a.feed_kmol = feedTotal;
    a.products_kmol = outTotal;
    a.holdupChange_kmol = changeTotal;
    a.balanceClosure = feedTotal > 0.0 ? std::abs(feedTotal - outTotal - changeTotal) / feedTotal : 0.0;
    for (int c = 0; c < 2; ++c) {
        a.steam_t[static_cast<std::size_t>(c)] = y[s.plant->steamIntegral(c)] / 1000.0;
        a.timeOutOfSpec_s[static_cast<std::size_t>(c)] = s.outOfSpecColumn[static_cast<std::size_t>(c)];
    }
    const char* names[3] = {"MEA", "DEA", "TEA"};
    const char* purityTags[3] = {"XI-105", "XI-205", "XI-207"};
    std::array<double, 3> tonnes{};
    for (std::size_t p = 0; p < 3; ++p)
        for (int i = 0; i < kComponents; ++i)
            tonnes[p] += product[p][static_cast<std::size_t>(i)] * molarMass(i) / 1000.0;
    for (std::size_t p = 0; p < 3; ++p) {
        ProductAccount pa;
        pa.product = names[p];
        pa.purityTag = purityTags[p];
        pa.produced_t = tonnes[p];
        double kmol = 0.0;
        for (int i = 0; i < kComponents; ++i)
            kmol += product[p][static_cast<std::size_t>(i)];
        pa.purityMean = kmol > 0.0 ? product[p][p] / kmol : kNoLimit;
        pa.purityNow = s.values[s.index.at(purityTags[p])];
        if (p == 0)
            pa.steam_t = a.steam_t[0];
        else
            pa.steam_t = tonnes[1] + tonnes[2] > 0.0 ? a.steam_t[1] * tonnes[p] / (tonnes[1] + tonnes[2]) : 0.0;
        pa.steamPerTonne = tonnes[p] > 0.0 ? pa.steam_t / tonnes[p] : kNoLimit;
        pa.timeOutOfSpec_s = s.outOfSpecProduct[p];
        a.products.push_back(pa);
    }
    return a;
}

} // namespace verstak::column
