// The control system of Simulation: loop defaults and the scheme's sample step (the
// article's M1–M4 + P4 + P5 feed-forward scheme, or plain LV dual-composition feedback),
// with the reboiler's empty-trip interlock.
#include "column/simulation_impl.h"

#include "column/thermo.h"
#include "common/error.h"

#include <algorithm>
#include <cmath>

namespace verstak::column {

double Simulation::Impl::boilupFromPressure(int c, double p_MPa) const
{
    const ColumnDesign& d = design(c);
    const ColumnControl& cc = control[static_cast<std::size_t>(c)];
    if (d.heating == Heating::Boilup)
        return p_MPa;   // the P1 loop's set-point is the boil-up itself
    const double tB = cc.measured[BottomT];
    const double hvap = point.mixture.heatOfVaporisation(cc.vapourForM3.data(), tB);
    const double tSat = steamSaturationTemperature(std::max(p_MPa, 1e-3));
    return d.ua_W_per_K * std::max(tSat - tB, 0.0) / hvap * 3600.0;
}

double Simulation::Impl::pressureForBoilup(int c, double G) const
{
    // M3: reboiler model inverted — duty G·ΔHvap = U·A·(T_sat(P) − T_bottom). With boil-up
    // heating there is no M3: the boil-up set-point goes straight to P1.
    const ColumnDesign& d = design(c);
    if (d.heating == Heating::Boilup)
        return std::clamp(G, 0.0, d.capacity[SteamValve]);
    const ColumnControl& cc = control[static_cast<std::size_t>(c)];
    const double tB = cc.measured[BottomT];
    const double hvap = point.mixture.heatOfVaporisation(cc.vapourForM3.data(), tB);
    const double duty = std::max(G, 0.0) / 3600.0 * hvap;
    const double tSat = std::min(tB + duty / d.ua_W_per_K, 640.0);
    return std::clamp(steamSaturationPressure(std::max(tSat, 274.0)), 0.001, d.header_MPa);
}

void Simulation::Impl::initialiseControl()
{
    const bool combined = scheme == Scheme::Combined;
    const Instruments& in = study.instruments;
    const std::vector<LoopDefinition> catalogue = loopCatalogue(study);
    for (int c = 0; c < columns(); ++c) {
        ColumnControl& cc = control[static_cast<std::size_t>(c)];
        const ColumnDesign& d = design(c);
        const ColumnSpec& spec = study.columns[static_cast<std::size_t>(c)];
        const ColumnReading& r = reading[static_cast<std::size_t>(c)];
        const bool steamHeating = d.heating == Heating::Steam;
        auto setup = [&](Measurement m, double lag, double noise, bool relative, double truth) {
            Transmitter& t = cc.transmitters[static_cast<std::size_t>(m)];
            t.lag_s = lag;
            t.noise = noise;
            t.relative = relative;
            t.state = truth;
            cc.measured[static_cast<std::size_t>(m)] = truth;
        };
        const auto lk = static_cast<std::size_t>(d.lightKey);
        setup(FeedFlow, in.flowLag_s, in.flowNoise, true, r.feed);
        setup(FeedX, in.analyzerLag_s, in.analyzerNoise, false, r.feedX[lk]);
        setup(JacketP, in.pressureLag_s, in.pressureNoise, true, r.pJacket_MPa);
        setup(ColumnP, in.pressureLag_s, in.pressureNoise, true, r.pColumn_kPa);
        setup(RefluxF, in.flowLag_s, in.flowNoise, true, r.reflux);
        setup(DistF, in.flowLag_s, in.flowNoise, true, r.distillate);
        setup(XdM, in.analyzerLag_s, in.analyzerNoise, false, r.xD[lk]);
        setup(XwM, in.analyzerLag_s, in.analyzerNoise, false, r.xB[lk]);
        setup(BottomsF, in.flowLag_s, in.flowNoise, true, r.bottoms);
        setup(SteamF, in.flowLag_s, in.flowNoise, true, r.steam_kg_s * 3.6);
        setup(BoilupF, in.flowLag_s, in.flowNoise, true, r.boilup);
        setup(ReboilerL, in.levelLag_s, in.levelNoise, false, kLevelAtDesign * r.reboilerHoldup / d.reboilerHoldup);
        setup(DrumL, in.levelLag_s, in.levelNoise, false, kLevelAtDesign * r.drumHoldup / d.drumHoldup);
        setup(BottomT, in.temperatureLag_s, 0.0, false, r.tBottom);
        setup(TopT, in.temperatureLag_s, 0.0, false, r.tTop);
        for (Measurement m : {ReboilerL, DrumL}) {   // a level transmitter's range
            cc.transmitters[static_cast<std::size_t>(m)].low = 0.0;
            cc.transmitters[static_cast<std::size_t>(m)].high = 100.0;
        }
        if (combined)
            cc.fuzzy = std::make_unique<FuzzyRegulator>(study.fuzzy, "fuzzy");

        for (const LoopDefinition& def : catalogue) {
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
                if (steamHeating) {
                    t = {25.0 / d.header_MPa, 20.0, 0.0};
                    l.sp = r.pJacket_MPa;
                    l.op = 100.0 * r.pJacket_MPa / d.header_MPa;
                } else {
                    t = {50.0 / d.capacity[SteamValve], 5.0, 0.0};
                    l.sp = d.V;
                    l.op = 100.0 * d.V / d.capacity[SteamValve];
                }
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
                    l.op = d.L / d.D;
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
                l.sp = spec.xwTarget;
                direct = true;
                if (steamHeating) {
                    t = {10.0, 2400.0, 0.0};
                    lo = 0.01;
                    hi = d.header_MPa;
                    l.op = r.pJacket_MPa;
                    l.opUnit = "MPa";
                } else {
                    t = {10.0 * d.V, 2400.0, 0.0};
                    hi = d.capacity[SteamValve];
                    l.op = d.V;
                    l.opUnit = "kmol/h";
                }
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
            const double pv = cc.measured[pvMeasurement(l.def.role, steamHeating)];
            l.pv = pv;
            l.pid.track(l.op, l.sp, pv);
        }
    }
}

void Simulation::Impl::runLoop(Loop& loop, double pv, double cascadeSp, double dt)
{
    if (!loop.present)
        return;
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
    const ColumnDesign& d = design(c);
    const bool steamHeating = d.heating == Heating::Steam;
    const auto& pv = cc.measured;
    const double nan = kNoLimit;

    Loop& heat = cc.loop(LoopRole::SteamPressure);
    Loop& vacuum = cc.loop(LoopRole::ColumnPressure);
    Loop& reflux = cc.loop(LoopRole::Reflux);
    Loop& distillate = cc.loop(LoopRole::Distillate);
    Loop& xd = cc.loop(LoopRole::Xd);
    Loop& fuzzy = cc.loop(LoopRole::Fuzzy);
    Loop& xw = cc.loop(LoopRole::Xw);
    Loop& bottomsLevel = cc.loop(LoopRole::BottomsLevel);
    Loop& drumLevel = cc.loop(LoopRole::DrumLevel);
    const double heatPv = pv[steamHeating ? JacketP : BoilupF];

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
        cc.m3 = steamHeating ? pressureForBoilup(c, cc.m2) : 0.0;
        runLoop(heat, heatPv, pressureForBoilup(c, cc.m2), dt);
        // Bumpless return to cascade: what feeds a slave that is not in cascade follows it.
        if (distillate.mode != LoopMode::Cascade)
            fuzzy.op = std::clamp(distillate.sp - cc.m4, fuzzy.pid.opLow(), fuzzy.pid.opHigh());
        if (reflux.mode != LoopMode::Cascade && dSp > 1e-6 && xd.mode != LoopMode::Manual)
            trackMaster(xd, reflux.sp / dSp);
        if (heat.mode != LoopMode::Cascade && drumLevel.mode != LoopMode::Manual)
            trackMaster(drumLevel, boilupFromPressure(c, heat.sp) - (alpha + 1.0) * dSp);
    } else {
        cc.m1 = cc.m2 = cc.m3 = cc.m4 = 0.0;
        runLoop(xd, pv[XdM], nan, dt);                                  // Xd → reflux SP
        runLoop(xw, pv[XwM], nan, dt);                                  // Xw → steam pressure (boil-up) SP
        runLoop(drumLevel, pv[DrumL], nan, dt);                         // drum level → distillate SP
        runLoop(reflux, pv[RefluxF], xd.op, dt);
        runLoop(distillate, pv[DistF], drumLevel.op, dt);
        runLoop(heat, heatPv, xw.op, dt);
        if (reflux.mode != LoopMode::Cascade && xd.mode != LoopMode::Manual)
            trackMaster(xd, reflux.sp);
        if (heat.mode != LoopMode::Cascade && xw.mode != LoopMode::Manual)
            trackMaster(xw, heat.sp);
        if (distillate.mode != LoopMode::Cascade && drumLevel.mode != LoopMode::Manual)
            trackMaster(drumLevel, distillate.sp);
    }

    // Emergency protection: an empty reboiler trips its heating (true level, its own switch)
    // until the sump has refilled.
    const ColumnReading& r = reading[static_cast<std::size_t>(c)];
    const double level = kLevelAtDesign * r.reboilerHoldup / d.reboilerHoldup;
    if (!cc.tripped && level < kTripLevel)
        cc.tripped = true;
    else if (cc.tripped && level > kTripReset)
        cc.tripped = false;

    plant->setValveCommand(c, SteamValve, cc.tripped ? 0.0 : heat.op / 100.0, time);
    if (vacuum.present)
        plant->setValveCommand(c, VacuumValve, vacuum.op / 100.0, time);
    plant->setValveCommand(c, RefluxValve, reflux.op / 100.0, time);
    plant->setValveCommand(c, DistillateValve, distillate.op / 100.0, time);
    plant->setValveCommand(c, BottomsValve, bottomsLevel.op / 100.0, time);
}

} // namespace verstak::column
