#include "column/simulation.h"

#include "column/simulation_impl.h"
#include "common/error.h"
#include "common/output.h"

#include <algorithm>
#include <cmath>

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

double Transmitter::sample(double truth, double dt, std::mt19937_64& rng, std::normal_distribution<double>& normal)
{
    const double a = lag_s > 0.0 ? 1.0 - std::exp(-dt / lag_s) : 1.0;
    state += a * (truth - state);
    const double sigma = relative ? noise * std::abs(state) : noise;
    return std::clamp(sigma > 0.0 ? state + sigma * normal(rng) : state, low, high);
}

Measurement pvMeasurement(LoopRole role, bool steam)
{
    switch (role) {
    case LoopRole::SteamPressure: return steam ? JacketP : BoilupF;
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

void Simulation::Impl::feed(double t, double& F, std::vector<double>& z) const
{
    schedule.at(t, F, z);
    double sum = 0.0;
    for (double& v : z) {
        v = std::max(v, 0.0);
        sum += v;
    }
    for (double& v : z)
        v /= sum;
    F = std::max(F, 0.0);
}

Loop& Simulation::Impl::findLoop(const std::string& name, bool requirePresent)
{
    for (auto& cc : control)
        for (auto& l : cc.loops)
            if (l.def.tag == name && (l.present || !requirePresent))
                return l;
    throw InputError(name, "no such loop in the " + schemeLabel(scheme) + " scheme");
}

// ---- construction ----------------------------------------------------------------------------

void Simulation::Impl::buildPlant()
{
    // The dynamic model at the design point: valves at the design flows, jackets at the
    // pressure that gives the design boil-up, vacuum valves half open.
    std::vector<std::array<double, kValves>> valves(static_cast<std::size_t>(columns()));
    std::vector<double> jacket(static_cast<std::size_t>(columns()), 0.0);
    control.resize(static_cast<std::size_t>(columns()));
    const double draw = 1.0 - std::exp(-50.0);
    for (int c = 0; c < columns(); ++c) {
        const ColumnDesign& d = design(c);
        const ColumnSpec& spec = study.columns[static_cast<std::size_t>(c)];
        auto& v = valves[static_cast<std::size_t>(c)];
        if (d.heating == Heating::Steam) {
            const double tB = point.bottomTemperature[static_cast<std::size_t>(c)];
            const std::vector<double>& xB = point.profiles[static_cast<std::size_t>(c)].back();
            std::vector<double> yB(xB.size());
            point.mixture.vapour(xB.data(), tB, d.pressure_Pa, yB.data());
            control[static_cast<std::size_t>(c)].vapourForM3 = yB;
            const double duty = d.V / 3600.0 * point.mixture.heatOfVaporisation(yB.data(), tB);
            const double tSteam = tB + duty / d.ua_W_per_K;
            const double tHeader = steamSaturationTemperature(d.header_MPa);
            if (tSteam > tHeader - 2.0)
                throw InputError("columns[" + std::to_string(c) + "].steam_header_MPa",
                                 "the design boil-up " + formatNumber(d.V) + " kmol/h needs steam at " +
                                     formatNumber(tSteam - 273.15, 4) + " °C, but the header at " +
                                     formatNumber(spec.steamHeader_MPa) + " MPa condenses at " +
                                     formatNumber(tHeader - 273.15, 4) + " °C (raise it, the U·A or the column vacuum)");
            jacket[static_cast<std::size_t>(c)] = steamSaturationPressure(tSteam);
            v[SteamValve] = jacket[static_cast<std::size_t>(c)] / d.header_MPa;
        } else {
            v[SteamValve] = d.V / d.capacity[SteamValve] / draw;
        }
        v[RefluxValve] = d.L / d.capacity[RefluxValve] / draw;
        v[DistillateValve] = d.D / d.capacity[DistillateValve] / draw;
        v[BottomsValve] = d.W / d.capacity[BottomsValve] / draw;
        v[VacuumValve] = 0.5;
    }
    plant = std::make_unique<Plant>(point.mixture, point.columns,
                                    [this](double t, double& F, std::vector<double>& z) { feed(t, F, z); },
                                    Actuation::Valves);
    plant->setCommandRamp(study.sample_s);
    const Eigen::VectorXd y0 = plant->initialState(point.profiles, valves, jacket);
    OdeOptions options;
    options.relativeTolerance = study.relativeTolerance;
    options.absoluteTolerance = study.absoluteTolerance;
    options.maxSteps = 100000;
    // Units are chained (liquid down, vapour up): stage j couples to j ± 1, nc states
    // each. The far couplings (boil-up into every stage, column pressure, the next column's
    // feed, integrals) stay outside the Newton band.
    options.upperBandwidth = options.lowerBandwidth = 2 * point.mixture.size() - 1;
    stepper = std::make_unique<OdeStepper>(
        [this](double t, const Eigen::VectorXd& s, Eigen::VectorXd& d) { plant->rhs(t, s, d); }, 0.0, y0, options);
    initialHoldup.assign(static_cast<std::size_t>(point.mixture.size()), 0.0);
    for (int c = 0; c < columns(); ++c) {
        reading.push_back(plant->read(c, 0.0, y0));
        for (std::size_t i = 0; i < initialHoldup.size(); ++i)
            initialHoldup[i] += reading.back().holdupX[i];
    }
    outOfSpecColumn.assign(static_cast<std::size_t>(columns()), 0.0);
    outOfSpecProduct.assign(static_cast<std::size_t>(columns() + 1), 0.0);
}

void Simulation::Impl::buildTags()
{
    tags = tagCatalogue(study);
    for (std::size_t i = 0; i < tags.size(); ++i)
        index[tags[i].tag] = i;
    auto at = [&](const std::string& name) -> int {
        const auto it = index.find(name);
        return it == index.end() ? -1 : static_cast<int>(it->second);
    };
    auto set = [&](const std::string& name, double low, double high) {
        if (const int k = at(name); k >= 0) {
            tags[static_cast<std::size_t>(k)].low_limit = low;
            tags[static_cast<std::size_t>(k)].high_limit = high;
        }
    };
    // Default regulation bands, then the study's.
    for (int c = 0; c < columns(); ++c) {
        const ColumnSpec& spec = study.columns[static_cast<std::size_t>(c)];
        set(tagName("AT", c, 5), 2.0 * spec.xdTarget - 1.0, kNoLimit);
        set(tagName("AT", c, 6), kNoLimit, 2.0 * spec.xwTarget);
        set(tagName("LT", c, 1), 20.0, 80.0);
        set(tagName("LT", c, 3), 20.0, 80.0);
        set(tagName("PT", c, 2), 0.8 * spec.pressure_kPa, 1.2 * spec.pressure_kPa);
        set(tagName("FI", c, 11), kNoLimit, 0.0);
        set(tagName("FI", c, 13), kNoLimit, 0.0);
        set(tagName("LSLL", c, 1), kNoLimit, 0.5);
        set(tagName("FF", c, 10), kNoLimit, 100.0);
    }
    for (const auto& [name, band] : study.limits)
        set(name, band.first, band.second);
    values.assign(tags.size(), 0.0);
    trackers.assign(tags.size(), {});

    for (int c = 0; c < columns(); ++c) {
        ColumnTags& t = control[static_cast<std::size_t>(c)].tags;
        const std::pair<Measurement, std::string> transmitted[] = {
            {FeedFlow, tagName("FT", c, 1)}, {FeedX, tagName("AT", c, 1)},     {JacketP, tagName("PT", c, 1)},
            {ColumnP, tagName("PT", c, 2)},  {RefluxF, tagName("FT", c, 3)},   {DistF, tagName("FT", c, 4)},
            {XdM, tagName("AT", c, 5)},      {XwM, tagName("AT", c, 6)},       {BottomsF, tagName("FT", c, 7)},
            {SteamF, tagName("FT", c, 8)},   {BoilupF, tagName("FT", c, 9)},   {ReboilerL, tagName("LT", c, 1)},
            {DrumL, tagName("LT", c, 3)},    {BottomT, tagName("TT", c, 1)},   {TopT, tagName("TT", c, 2)}};
        for (const auto& [m, name] : transmitted)
            t.measured[static_cast<std::size_t>(m)] = at(name);
        t.boilup = at(tagName("FI", c, 9));
        t.reboilerLevel = at(tagName("LI", c, 1));
        t.drumLevel = at(tagName("LI", c, 3));
        t.xd = at(tagName("XI", c, 5));
        t.xw = at(tagName("XI", c, 6));
        t.heavy = at(tagName("XI", c, 7));
        t.duty = at(tagName("JI", c, 1));
        t.sumpOverflow = at(tagName("FI", c, 11));
        t.drumOverflow = at(tagName("FI", c, 13));
        t.trip = at(tagName("LSLL", c, 1));
        t.flooding = at(tagName("FF", c, 10));
        t.m4 = at(tagName("FY", c, 4));
        t.m1 = at(tagName("FY", c, 3));
        t.m2 = at(tagName("FY", c, 9));
        t.m3 = at(tagName("PY", c, 1));
        t.sp.fill(-1);
        t.op.fill(-1);
    }
    for (const LoopDefinition& l : loopCatalogue(study)) {
        ColumnTags& t = control[static_cast<std::size_t>(l.column)].tags;
        t.sp[static_cast<std::size_t>(l.role)] = at(l.tag + ".SP");
        t.op[static_cast<std::size_t>(l.role)] = at(l.tag + ".OP");
    }
}

// ---- per sample ------------------------------------------------------------------------------

void Simulation::Impl::measure(int c, double dt)
{
    ColumnControl& cc = control[static_cast<std::size_t>(c)];
    const ColumnDesign& d = design(c);
    const ColumnReading& r = reading[static_cast<std::size_t>(c)];
    const auto lk = static_cast<std::size_t>(d.lightKey);
    const double truth[kMeasurements] = {r.feed, r.feedX[lk], r.pJacket_MPa, r.pColumn_kPa, r.reflux, r.distillate,
                                         r.xD[lk], r.xB[lk], r.bottoms, r.steam_kg_s * 3.6, r.boilup,
                                         kLevelAtDesign * r.reboilerHoldup / d.reboilerHoldup,
                                         kLevelAtDesign * r.drumHoldup / d.drumHoldup, r.tBottom, r.tTop};
    for (int m = 0; m < kMeasurements; ++m)
        cc.measured[static_cast<std::size_t>(m)] =
            cc.transmitters[static_cast<std::size_t>(m)].sample(truth[m], dt, rng, normal);
}

void Simulation::Impl::refreshValues()
{
    auto put = [&](int k, double v) {
        if (k >= 0)
            values[static_cast<std::size_t>(k)] = v;
    };
    for (int c = 0; c < columns(); ++c) {
        const ColumnControl& cc = control[static_cast<std::size_t>(c)];
        const ColumnReading& r = reading[static_cast<std::size_t>(c)];
        const ColumnTags& t = cc.tags;
        const auto lk = static_cast<std::size_t>(design(c).lightKey);
        for (int m = 0; m < kMeasurements; ++m)
            put(t.measured[static_cast<std::size_t>(m)], cc.measured[static_cast<std::size_t>(m)]);
        put(t.boilup, r.boilup);
        put(t.reboilerLevel, kLevelAtDesign * r.reboilerHoldup / design(c).reboilerHoldup);
        put(t.drumLevel, kLevelAtDesign * r.drumHoldup / design(c).drumHoldup);
        put(t.xd, r.xD[lk]);
        put(t.xw, r.xB[lk]);
        put(t.heavy, r.xB[lk + 1]);
        put(t.duty, r.duty_W / 1000.0);
        put(t.sumpOverflow, r.sumpOverflow);
        put(t.drumOverflow, r.drumOverflow);
        put(t.trip, cc.tripped ? 1.0 : 0.0);
        put(t.flooding, r.flooding);
        put(t.m4, cc.m4);
        put(t.m1, cc.m1);
        put(t.m2, cc.m2);
        put(t.m3, cc.m3);
        for (std::size_t role = 0; role < cc.loops.size(); ++role) {
            const Loop& l = cc.loops[role];
            put(t.sp[role], l.present ? l.sp : 0.0);
            put(t.op[role], l.present ? l.op : 0.0);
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
    for (int c = 0; c < columns(); ++c) {
        const ColumnReading& r = reading[static_cast<std::size_t>(c)];
        const auto lk = static_cast<std::size_t>(design(c).lightKey);
        const double xd = r.xD[lk];
        const double xw = r.xB[lk];
        const double xdLow = limit(tagName("AT", c, 5), false);
        const double xwHigh = limit(tagName("AT", c, 6), true);
        const bool xdOut = std::isfinite(xdLow) && xd < xdLow;
        const bool xwOut = std::isfinite(xwHigh) && xw > xwHigh;
        if (xdOut || xwOut)
            outOfSpecColumn[static_cast<std::size_t>(c)] += dt;
        if (xdOut)
            outOfSpecProduct[static_cast<std::size_t>(c)] += dt;       // the column's distillate product
        if (c + 1 == columns() && xwOut)
            outOfSpecProduct[static_cast<std::size_t>(c + 1)] += dt;   // the last bottoms product
    }
}

void Simulation::Impl::sample(double dt)
{
    const Eigen::VectorXd& y = stepper->state();
    for (int c = 0; c < columns(); ++c)
        reading[static_cast<std::size_t>(c)] = plant->read(c, time, y);
    for (int c = 0; c < columns(); ++c) {
        measure(c, dt);
        controlColumn(c, dt);
    }
    refreshValues();
    checkViolations();
    account(dt);
}

// ---- public ----------------------------------------------------------------------------------

Simulation::Simulation(const Study& study, Scheme scheme) : impl_(std::make_unique<Impl>(study, scheme))
{
    if (study.columns.empty())
        throw InputError("columns", "the plant needs at least one column");
    impl_->point = designPlant(impl_->study);
    impl_->features = columnFeatures(impl_->study);
    impl_->buildPlant();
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
    const Plant& plant = *s.plant;
    const Eigen::VectorXd& y = s.stepper->state();
    const int nc = plant.components();
    const int products = s.columns() + 1;
    const bool masses = plant.mixture().hasMolarMasses();
    Accounting a;
    a.time_s = s.time;
    std::vector<double> feed(static_cast<std::size_t>(nc)), out(static_cast<std::size_t>(nc)),
        holdup(static_cast<std::size_t>(nc)), spilled(static_cast<std::size_t>(nc));
    std::vector<std::vector<double>> product(static_cast<std::size_t>(products), std::vector<double>(nc));
    for (int i = 0; i < nc; ++i) {
        const auto k = static_cast<std::size_t>(i);
        feed[k] = y[plant.feedIntegral(i)];
        for (int p = 0; p < products; ++p) {
            product[static_cast<std::size_t>(p)][k] = y[plant.productIntegral(p, i)];
            out[k] += y[plant.productIntegral(p, i)];
        }
        for (int c = 0; c < s.columns(); ++c) {
            spilled[k] += y[plant.overflowIntegral(c, i)];
            holdup[k] += s.reading[static_cast<std::size_t>(c)].holdupX[k];
        }
    }
    double feedTotal = 0.0, outTotal = 0.0, spilledTotal = 0.0, changeTotal = 0.0;
    for (std::size_t i = 0; i < feed.size(); ++i) {
        const double change = holdup[i] - s.initialHoldup[i];
        feedTotal += feed[i];
        outTotal += out[i];
        spilledTotal += spilled[i];
        changeTotal += change;
        a.componentClosure.push_back(feed[i] > 0.0 ? std::abs(feed[i] - out[i] - spilled[i] - change) / feed[i] : 0.0);
    }
    a.feed_kmol = feedTotal;
    a.products_kmol = outTotal;
    a.overflow_kmol = spilledTotal;
    a.holdupChange_kmol = changeTotal;
    a.balanceClosure = feedTotal > 0.0 ? std::abs(feedTotal - outTotal - spilledTotal - changeTotal) / feedTotal : 0.0;
    for (int c = 0; c < s.columns(); ++c) {
        a.steam_t.push_back(y[plant.steamIntegral(c)] / 1000.0);
        a.boilup_kmol.push_back(y[plant.boilupIntegral(c)]);
        a.timeOutOfSpec_s.push_back(s.outOfSpecColumn[static_cast<std::size_t>(c)]);
    }
    std::vector<double> amount(static_cast<std::size_t>(products)), kmol(static_cast<std::size_t>(products));
    for (int p = 0; p < products; ++p)
        for (int i = 0; i < nc; ++i) {
            const double n = product[static_cast<std::size_t>(p)][static_cast<std::size_t>(i)];
            kmol[static_cast<std::size_t>(p)] += n;
            amount[static_cast<std::size_t>(p)] += masses ? n * plant.mixture().component(i).molarMass / 1000.0 : n;
        }
    const int last = s.columns() - 1;
    for (int p = 0; p < products; ++p) {
        const auto k = static_cast<std::size_t>(p);
        const int column = std::min(p, last);
        // The last column's steam and boil-up are split between its two products by amount.
        const double share = p < last ? 1.0
                                      : (amount[static_cast<std::size_t>(last)] + amount[static_cast<std::size_t>(last + 1)] >
                                                 0.0
                                             ? amount[k] / (amount[static_cast<std::size_t>(last)] +
                                                            amount[static_cast<std::size_t>(last + 1)])
                                             : 0.0);
        ProductAccount pa;
        const int component = p;   // column p's light key; the last bottoms: the next component
        pa.product = plant.mixture().component(component).name;
        pa.purityTag = p < s.columns() ? tagName("XI", p, 5) : tagName("XI", last, 7);
        pa.produced_t = amount[k];
        pa.produced_kmol = kmol[k];
        pa.purityMean = kmol[k] > 0.0 ? product[k][static_cast<std::size_t>(component)] / kmol[k] : kNoLimit;
        pa.purityNow = s.values[s.index.at(pa.purityTag)];
        pa.steam_t = a.steam_t[static_cast<std::size_t>(column)] * share;
        const bool steam = s.design(column).heating == Heating::Steam;
        pa.steamPerTonne = steam && masses && amount[k] > 0.0 ? pa.steam_t / amount[k] : kNoLimit;
        pa.boilupPerKmol = kmol[k] > 0.0 ? a.boilup_kmol[static_cast<std::size_t>(column)] * share / kmol[k] : kNoLimit;
        pa.timeOutOfSpec_s = s.outOfSpecProduct[k];
        a.products.push_back(pa);
    }
    return a;
}

} // namespace verstak::column
