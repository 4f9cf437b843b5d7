#include "column/design.h"

#include "common/error.h"
#include "common/output.h"
#include "numerics/ode.h"

#include <algorithm>
#include <cmath>

namespace verstak::column {
namespace {

std::vector<double> normalised(std::vector<double> x)
{
    double sum = 0.0;
    for (double& v : x) {
        v = std::max(v, 0.0);
        sum += v;
    }
    for (double& v : x)
        v = sum > 0.0 ? v / sum : 1.0 / static_cast<double>(x.size());
    return x;
}

ColumnDesign columnDesign(const Study& study, int c, double F, const std::vector<double>& z)
{
    const ColumnSpec& spec = study.columns[static_cast<std::size_t>(c)];
    const std::string where = "columns[" + std::to_string(c) + "]";
    ColumnDesign d;
    d.stages = spec.stageCount();
    d.feedStage = spec.feedStage;
    d.lightKey = c;
    d.F = F;
    d.feed = z;
    if (spec.designReflux_kmol_h > 0.0) {
        d.L = spec.designReflux_kmol_h;
        d.V = spec.designBoilup_kmol_h;
        d.D = d.V - d.L;
        if (!(d.D < F))
            throw InputError(where + ".boilup_kmol_h", "the design flows give D = V − L = " + formatNumber(d.D) +
                                                           " kmol/h, not below the feed " + formatNumber(F) + " kmol/h");
    } else {
        const double lk = z[static_cast<std::size_t>(c)];
        d.D = F * (lk - spec.xwTarget) / (spec.xdTarget - spec.xwTarget);
        if (!(d.D > 0.0 && d.D < F))
            throw InputError(where, "balance (1) gives no distillate flow between 0 and the feed for the feed " +
                                        study.components[static_cast<std::size_t>(c)].name + " fraction " +
                                        formatNumber(lk));
        d.L = spec.refluxRatio * d.D;
        d.V = d.L + d.D;
    }
    d.W = F - d.D;
    d.stageHoldup = spec.stageHoldup_kmol;
    d.drumHoldup = spec.drumHoldup_kmol;
    d.reboilerHoldup = spec.reboilerHoldup_kmol;
    d.pressure_Pa = spec.pressure_kPa * 1000.0;
    d.heating = spec.heating;
    d.ua_W_per_K = spec.reboilerUA_kW_per_K * 1000.0;
    d.header_MPa = spec.steamHeader_MPa;
    d.liquid = spec.liquid;
    d.tauL_s = spec.tauL_s;
    d.lambda = spec.lambda;
    d.level = spec.levelControl;
    d.drumGain_per_h = spec.drumGain_per_h;
    d.reboilerGain_per_h = spec.reboilerGain_per_h;
    d.capacity[RefluxValve] = spec.refluxMax_kmol_h;
    d.capacity[DistillateValve] = spec.distillateMax_kmol_h;
    d.capacity[BottomsValve] = spec.bottomsMax_kmol_h;
    d.capacity[SteamValve] = spec.boilupMax_kmol_h;
    d.diameter_m = spec.diameter_m;
    d.capacityFactor = spec.capacityFactor_Pa05;
    d.vapourDensity = spec.vapourDensity_kg_m3;
    auto capacity = [&](double flow, double max, const char* field) {
        if (flow > 0.9 * max)
            throw InputError(where + "." + field, "the design flow " + formatNumber(flow) +
                                                      " kmol/h needs more than 90 % of the valve capacity " +
                                                      formatNumber(max) + " kmol/h");
    };
    capacity(d.D, spec.distillateMax_kmol_h, "distillate_max_kmol_h");
    capacity(d.L, spec.refluxMax_kmol_h, "reflux_max_kmol_h");
    capacity(d.W, spec.bottomsMax_kmol_h, "bottoms_max_kmol_h");
    if (spec.heating == Heating::Boilup)
        capacity(d.V, spec.boilupMax_kmol_h, "boilup_max_kmol_h");
    return d;
}

/// Linear profile between a distillate at the targets and the bottoms it leaves.
std::vector<std::vector<double>> initialProfile(const ColumnDesign& d, const ColumnSpec& spec, int nc)
{
    const int lk = d.lightKey;
    std::vector<double> top(static_cast<std::size_t>(nc), 0.0), bottom(static_cast<std::size_t>(nc), 0.0);
    double lighter = 0.0;
    for (int i = 0; i < lk; ++i) {
        top[static_cast<std::size_t>(i)] = std::min(d.F * d.feed[static_cast<std::size_t>(i)] / d.D, 0.5);
        lighter += top[static_cast<std::size_t>(i)];
    }
    top[static_cast<std::size_t>(lk)] = std::max(spec.xdTarget - lighter, 0.5 * spec.xdTarget);
    top[static_cast<std::size_t>(lk + 1)] = 1.0 - spec.xdTarget;
    top = normalised(top);
    for (int i = 0; i < nc; ++i)
        bottom[static_cast<std::size_t>(i)] =
            (d.F * d.feed[static_cast<std::size_t>(i)] - d.D * top[static_cast<std::size_t>(i)]) / d.W;
    bottom = normalised(bottom);
    std::vector<std::vector<double>> units;
    for (int u = 0; u < d.stages + 2; ++u) {
        const double w = static_cast<double>(u) / (d.stages + 1);
        std::vector<double> x(static_cast<std::size_t>(nc));
        for (int i = 0; i < nc; ++i)
            x[static_cast<std::size_t>(i)] =
                (1.0 - w) * top[static_cast<std::size_t>(i)] + w * bottom[static_cast<std::size_t>(i)];
        units.push_back(normalised(x));
    }
    return units;
}

/// Newton on the steady state of one column at its design flows. Unknowns: the component
/// holdups; equations: the component balances, with each unit's last one replaced by its
/// total holdup = the design holdup (the flows are fixed, so the totals are otherwise free).
/// Returns false if it does not converge (the caller keeps integrating).
bool polish(const Plant& plant, Eigen::VectorXd& y)
{
    const int n = plant.holdupStates();
    const int nc = plant.components();
    const ColumnDesign& d = plant.design(0);
    const int units = d.stages + 2;
    auto residual = [&](const Eigen::VectorXd& state, Eigen::VectorXd& r) {
        Eigen::VectorXd dydt(state.size());
        plant.rhs(0.0, state, dydt);
        r = dydt.head(n);
        for (int u = 0; u < units; ++u) {
            const double design = u == 0 ? d.drumHoldup : u == units - 1 ? d.reboilerHoldup : d.stageHoldup;
            const int o = plant.unitOffset(0, u);
            r[o + nc - 1] = (state.segment(o, nc).sum() - design) / 3600.0;
        }
    };
    const double tolerance = 1e-13 * d.F / 3600.0;
    Eigen::VectorXd r(n), trial(n);
    residual(y, r);
    Eigen::MatrixXd J(n, n);
    for (int iteration = 0; iteration < 30; ++iteration) {
        const double norm = r.lpNorm<Eigen::Infinity>();
        if (norm < tolerance)
            return true;
        for (int j = 0; j < n; ++j) {
            Eigen::VectorXd shifted = y;
            const double h = 1e-7 * d.stageHoldup + 1e-7 * std::abs(y[j]);
            shifted[j] += h;
            residual(shifted, trial);
            J.col(j) = (trial - r) / h;
        }
        const Eigen::VectorXd step = J.partialPivLu().solve(-r);
        if (!step.allFinite())
            return false;
        double scale = 1.0;
        bool better = false;
        for (int k = 0; k < 12 && !better; ++k, scale *= 0.5) {
            Eigen::VectorXd next = y;
            next.head(n) += scale * step;
            if ((next.head(n).array() < -1e-9 * d.stageHoldup).any())
                continue;
            next.head(n) = next.head(n).cwiseMax(0.0);
            residual(next, trial);
            if (trial.allFinite() && trial.lpNorm<Eigen::Infinity>() < norm) {
                y = next;
                r = trial;
                better = true;
            }
        }
        if (!better)
            return false;
    }
    return r.lpNorm<Eigen::Infinity>() < tolerance;
}

/// The settled profile of column c alone at its design flows and feed.
std::vector<std::vector<double>> settleColumn(const Study& study, const Mixture& mixture, const ColumnDesign& d, int c)
{
    const double F = d.F;
    const std::vector<double> z = d.feed;
    Plant plant(mixture, {d}, [F, z](double, double& f, std::vector<double>& x) {
        f = F;
        x = z;
    }, Actuation::Design);
    Eigen::VectorXd y = plant.initialState({initialProfile(d, study.columns[static_cast<std::size_t>(c)], mixture.size())},
                                           {}, {0.0});
    OdeOptions options;
    options.relativeTolerance = 1e-8;
    options.absoluteTolerance = 1e-12;
    options.maxSteps = 200000;
    options.upperBandwidth = options.lowerBandwidth = 2 * mixture.size() - 1;
    OdeStepper stepper([&plant](double t, const Eigen::VectorXd& s, Eigen::VectorXd& dy) { plant.rhs(t, s, dy); }, 0.0, y,
                       options);
    double t = 0.0;
    Eigen::VectorXd previous = y;
    for (int k = 0; k < 60; ++k) {
        t += 20000.0;
        const Eigen::VectorXd now = stepper.advanceTo(t);
        // Close enough for Newton: no holdup moves by 1e-3 of a stage holdup in 20 000 s. If
        // Newton fails, go on to the strict test (1e-5: high-purity fronts creep for days).
        const double change = (now - previous).lpNorm<Eigen::Infinity>();
        previous = now;
        // Newton's dense Jacobian only where it is cheap (n² memory, n³ work).
        if (change < 1e-3 * d.stageHoldup && plant.holdupStates() <= 1500) {
            Eigen::VectorXd polished = now;
            if (polish(plant, polished))
                return plant.profile(0, polished);
        }
        if (change < 1e-5 * d.stageHoldup)
            return plant.profile(0, now);
    }
    throw NumericError("column " + std::to_string(c + 1) + " does not settle at its design flows (compositions still "
                       "moving after " + formatNumber(t / 3600.0) + " h)");
}

} // namespace

Mixture makeMixture(const Study& study) { return Mixture(study.vle, study.components); }

DesignPoint designPlant(const Study& study)
{
    DesignPoint point;
    point.mixture = makeMixture(study);
    double F = 0.0;
    std::vector<double> z;
    FeedSchedule(study).at(0.0, F, z);
    z = normalised(z);
    for (int c = 0; c < static_cast<int>(study.columns.size()); ++c) {
        ColumnDesign d = columnDesign(study, c, F, z);
        std::vector<std::vector<double>> profile = settleColumn(study, point.mixture, d, c);
        const std::vector<double>& xB = profile.back();
        double tB = 0.0;
        if (point.mixture.hasTemperatures())
            tB = point.mixture.bubbleTemperature(xB.data(), d.pressure_Pa);
        F = d.W;
        z = xB;
        point.columns.push_back(std::move(d));
        point.profiles.push_back(std::move(profile));
        point.bottomTemperature.push_back(tB);
    }
    return point;
}

} // namespace verstak::column
