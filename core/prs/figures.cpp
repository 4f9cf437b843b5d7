#include "prs/run.h"

#include "common/output.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace verstak::prs {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDegree = kPi / 180.0;
constexpr const char* kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                    "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};

std::string num(double value, int digits = 6)
{
    return formatNumber(value, digits);
}

std::string handName(const Part& p)
{
    return p.starts == 0 ? "grooves" : (p.hand > 0 ? "right" : "left");
}

std::string partText(const Part& p)
{
    return std::to_string(p.starts) + " starts (" + handName(p) + "), d " + num(p.pitchDiameter) + " mm, crest " +
           num(p.crestDiameter) + " mm, root " + num(p.rootDiameter) + " mm, tooth " + num(p.toothThickness) + " mm";
}

Series stepOutline(const std::string& name, const Distribution& d, const std::string& color, double scale)
{
    Series s{name, {}, {}, color};
    for (std::size_t b = 0; b < d.counts.size(); ++b)
    {
        const double lo = d.edges[b] * scale, hi = d.edges[b + 1] * scale;
        const double c = d.counts[b];
        if (b == 0)
        {
            s.x.push_back(lo);
            s.y.push_back(0);
        }
        s.x.insert(s.x.end(), {lo, hi});
        s.y.insert(s.y.end(), {c, c});
    }
    s.x.push_back(d.edges.back() * scale);
    s.y.push_back(0);
    return s;
}

Figure histogramFigure(const Distribution& d, const std::string& id, const std::string& title, const std::string& axis,
                       double scale)
{
    Figure f{id, title, axis, "samples", {}, false, false};
    f.series.push_back(stepOutline("histogram", d, "#1f77b4", scale));
    const int top = *std::max_element(d.counts.begin(), d.counts.end());
    const std::pair<const char*, double> marks[] = {{"5 %", d.p05}, {"50 %", d.p50}, {"95 %", d.p95}};
    for (const auto& [label, value] : marks)
        f.series.push_back({std::string(label) + " = " + num(value * scale, 4), {value * scale, value * scale},
                            {0.0, static_cast<double>(top)}, "#d62728", true});
    return f;
}

const Distribution* find(const std::vector<Distribution>& list, const std::string& quantity)
{
    for (const auto& d : list)
        if (d.quantity == quantity)
            return &d;
    return nullptr;
}

} // namespace

std::vector<std::pair<std::string, std::string>> studyParameters(const Study& s)
{
    std::vector<std::pair<std::string, std::string>> p;
    p.emplace_back("Type", typeId(s.type));
    p.emplace_back("Pitch", num(s.pitch) + " mm");
    p.emplace_back("Profile angle", num(2.0 * s.halfAngle / kDegree) + "°");
    p.emplace_back("Screw", partText(s.screw));
    p.emplace_back("Nut", partText(s.nut) + (s.model.nutOuterDiameter > 0 ? ", outer " + num(s.model.nutOuterDiameter) + " mm" : ""));
    p.emplace_back("Rollers", std::to_string(s.rollers.count) + " × " + partText(s.rollers) + ", flank " +
                                  (s.rollers.flank == FlankShape::Arc ? "arc R " + num(s.rollers.profileRadius) + " mm"
                                                                      : std::string("straight")));
    p.emplace_back("Engaged length", num(s.engagedLength) + " mm (" + std::to_string(engagedTurns(s)) + " turns per roller)");
    p.emplace_back("Material", "E " + num(s.material.E / 1000.0) + " GPa, ν " + num(s.material.nu));
    std::string loads;
    for (const double l : s.load.stiffnessLoads)
        loads += (loads.empty() ? "" : ", ") + num(l);
    p.emplace_back("Load", num(s.load.axial) + " N; stiffness at " + loads + " N; small load " +
                               num(s.load.smallLoadFraction) + " F");
    p.emplace_back("Model", std::string(s.model.bodies == BodyModel::Elastic ? "elastic" : "rigid") + " bodies, " +
                                (s.model.curvatures == CurvatureSource::Article ? "article's flank radii"
                                                                               : "curvatures at the contact points") +
                                (s.model.bodies == BodyModel::Elastic
                                     ? std::string(", nut held at the ") +
                                           (s.model.nutSupport == NutSupport::SameEnd ? "loaded" : "opposite") + " end"
                                     : std::string()));
    const Tolerances& t = s.tolerances;
    p.emplace_back("Tolerances", "pitch ±" + num(t.pitch.screw) + "/" + num(t.pitch.roller) + "/" + num(t.pitch.nut) +
                                     " mm, diameter ±" + num(t.diameter.screw) + "/" + num(t.diameter.roller) + "/" +
                                     num(t.diameter.nut) + " mm (screw/roller/nut) = ±" + num(t.sigmasPerTolerance) +
                                     "σ" + (t.truncate ? ", truncated" : ""));
    p.emplace_back("Monte Carlo", std::to_string(s.monteCarlo.samples) + " samples, seed " +
                                      std::to_string(s.monteCarlo.seed));
    return p;
}

Figure axialSectionFigure(const Analysis& analysis)
{
    const Study& s = analysis.study;
    const double p = s.pitch;
    const FlankPair screwPair = makeFlankPair(s, Body::Screw, 1), nutPair = makeFlankPair(s, Body::Nut, 1);
    const double a = centreDistance(s);
    const double from = analysis.contacts.screwLeft.roller.point.x() - 1.5 * p, to = from + 3.0 * p;
    Figure f{"axial_section", "Axial section in the plane of the axes: profiles and contact points", "x, mm",
             "distance from the screw axis, mm", {}, true, false};
    Series screw{"screw (θ = 0)", {}, {}, "#4c6a92"}, rollerIn{"roller 1, screw side", {}, {}, "#b07d2b"},
        rollerOut{"roller 1, nut side", {}, {}, "#b07d2b", true}, nut{"nut (θ = 0)", {}, {}, "#5f7a3c"};
    const int samples = 600;
    const double rollerInnerCentre = screwPair.roller.toothCentre + screwPair.roller.h * kPi;
    for (int k = 0; k <= samples; ++k)
    {
        const double x = from + (to - from) * k / samples;
        screw.x.push_back(x);
        screw.y.push_back(screwPair.part.profile.surfaceRadius(x - screwPair.part.toothCentre));
        rollerIn.x.push_back(x);
        rollerIn.y.push_back(a - screwPair.roller.profile.surfaceRadius(x - rollerInnerCentre));
        rollerOut.x.push_back(x);
        rollerOut.y.push_back(a + screwPair.roller.profile.surfaceRadius(x - screwPair.roller.toothCentre));
        nut.x.push_back(x);
        nut.y.push_back(nutPair.part.profile.surfaceRadius(x - nutPair.part.toothCentre));
    }
    Series axis{"roller 1 axis", {from, to}, {a, a}, "#7f7f7f", true};
    Series screwPoints{"contacts with the screw (turned into the plane)", {}, {}, "#d62728", false, true};
    Series nutPoints{"contacts with the nut", {}, {}, "#1f77b4", false, true};
    for (const Body body : {Body::Screw, Body::Nut})
        for (const int facing : {-1, 1})
        {
            const ContactPoint& c = analysis.contacts.get(body, facing);
            Series& target = body == Body::Screw ? screwPoints : nutPoints;
            for (const Vec3& q : {c.part.point, c.roller.point})
            {
                // Turn into the plane about the screw axis, carrying the screw's helix along.
                const double turn = std::atan2(q.z(), q.y());
                const double shift = body == Body::Screw ? -screwPair.part.h * turn : -nutPair.part.h * turn;
                target.x.push_back(q.x() + shift);
                target.y.push_back(std::hypot(q.y(), q.z()));
            }
        }
    f.series = {screw, rollerIn, rollerOut, nut, axis, screwPoints, nutPoints};
    return f;
}

std::vector<Figure> makeFigures(const Analysis& a, const std::vector<Distribution>& distributions)
{
    const LoadModel& model = a.model;
    const int n = model.rollers, m = model.turns;
    std::vector<Figure> figures;

    Figure fd{"force_displacement", "Force–displacement of the screw (loading and unloading)", "screw displacement, µm",
              "axial load, N", {}, false, false};
    auto add = [&](const std::string& name, const CurveBranch& b, const std::string& color, bool dashed) {
        Series s{name, {}, b.force, color, dashed};
        for (const double x : b.displacement)
            s.x.push_back(1000.0 * x);
        fd.series.push_back(std::move(s));
    };
    add("loading towards +x", a.curve.loadingPositive, "#1f77b4", false);
    add("unloading from +x", a.curve.unloadingPositive, "#ff7f0e", true);
    add("loading towards −x", a.curve.loadingNegative, "#2ca02c", false);
    add("unloading from −x", a.curve.unloadingNegative, "#d62728", true);
    if (!a.play.preloaded())
        fd.series.push_back({"free play (backlash)", {1000.0 * a.play.negative, 1000.0 * a.play.positive}, {0.0, 0.0},
                             "#7f7f7f"});
    figures.push_back(std::move(fd));

    Figure loads{"thread_loads", "Axial load per thread turn of every roller at the study load", "thread turn from the loaded end",
                 "axial load, N", {}, false, false};
    for (int i = 0; i < n; ++i)
    {
        Series screw{"roller " + std::to_string(i + 1) + ", screw side", {}, {}, kPalette[i % 10], false, false};
        Series nut{"roller " + std::to_string(i + 1) + ", nut side", {}, {}, kPalette[i % 10], true, false};
        for (int j = 0; j < m; ++j)
        {
            const std::size_t k = static_cast<std::size_t>(i * m + j);
            screw.x.push_back(j + 1);
            screw.y.push_back(a.atLoad.screwLoad[0][k] + a.atLoad.screwLoad[1][k]);
            nut.x.push_back(j + 1);
            nut.y.push_back(a.atLoad.nutLoad[0][k] + a.atLoad.nutLoad[1][k]);
        }
        loads.series.push_back(std::move(screw));
        loads.series.push_back(std::move(nut));
    }
    figures.push_back(std::move(loads));

    Figure bars{"roller_loads", "Axial load carried by each roller (from the screw)", "roller", "axial load, N", {}, false, false};
    Series outline{"load per roller", {}, {}, "#1f77b4"};
    for (int i = 0; i < n; ++i)
    {
        const double load = rollerLoad(a.atLoad, model, i);
        outline.x.insert(outline.x.end(), {i + 0.6, i + 0.6, i + 1.4, i + 1.4});
        outline.y.insert(outline.y.end(), {0.0, load, load, 0.0});
    }
    bars.series.push_back(std::move(outline));
    bars.series.push_back({"equal share F/n", {0.5, n + 0.5}, {a.study.load.axial / n, a.study.load.axial / n}, "#7f7f7f", true});
    figures.push_back(std::move(bars));

    Figure stiffness{"stiffness", "Axial stiffness against load", "axial load, N", "stiffness, N/µm", {}, false, false};
    Series tangent{"tangent dF/dX", {}, {}, "#1f77b4"};
    const CurveBranch& up = a.curve.loadingPositive;
    for (std::size_t k = 1; k < up.force.size(); ++k)
        if (up.displacement[k] > up.displacement[k - 1])
        {
            tangent.x.push_back(0.5 * (up.force[k] + up.force[k - 1]));
            tangent.y.push_back((up.force[k] - up.force[k - 1]) / (up.displacement[k] - up.displacement[k - 1]) / 1000.0);
        }
    Series secant{"K_X = F / X_vK (article)", {}, {}, "#d62728", false, true};
    for (const auto& s : a.atLoads)
    {
        secant.x.push_back(s.load);
        secant.y.push_back(s.stiffness / 1000.0);
    }
    stiffness.series = {tangent, secant};
    figures.push_back(std::move(stiffness));

    Figure convergence{"convergence", "Convergence of the equilibrium at the study load", "iteration",
                       "largest force residual, N", {}, false, true};
    Series residual{model.elastic ? "Newton (elastic bodies)" : "screw position root (rigid bodies)", {}, {}, "#1f77b4",
                    false, false};
    const double floor = 1e-15 * std::max(1.0, a.study.load.axial);
    for (std::size_t k = 0; k < a.atLoad.history.size(); ++k)
    {
        residual.x.push_back(static_cast<double>(k));
        residual.y.push_back(std::max(a.atLoad.history[k], floor));
    }
    residual.markers = residual.x.size() < 40;
    convergence.series.push_back(std::move(residual));
    figures.push_back(std::move(convergence));

    figures.push_back(axialSectionFigure(a));

    if (const auto* d = find(distributions, "stiffness_N_per_mm"))
        figures.push_back(histogramFigure(*d, "mc_stiffness", "Monte Carlo: axial stiffness", "stiffness, N/µm", 1e-3));
    if (const auto* d = find(distributions, "backlash_mm"))
        figures.push_back(histogramFigure(*d, "mc_backlash", "Monte Carlo: backlash (free axial play)", "backlash, µm", 1e3));
    if (const auto* d = find(distributions, "peak_thread_load_N"))
        figures.push_back(histogramFigure(*d, "mc_peak_load", "Monte Carlo: largest thread contact load", "axial load, N", 1.0));
    if (const auto* d = find(distributions, "roller_load_share"))
        figures.push_back(histogramFigure(*d, "mc_roller_share", "Monte Carlo: load of the most loaded roller over F/n",
                                          "load share", 1.0));
    return figures;
}

std::vector<Table> makeTables(const Analysis& a, const std::vector<SampleResult>& samples,
                              const std::vector<Distribution>& distributions)
{
    const LoadModel& model = a.model;
    const int n = model.rollers, m = model.turns;
    std::vector<Table> tables;

    double peakLoad = 0, peakPressure = 0, peakA = 0, peakB = 0, mostLoaded = 0;
    for (const Body body : {Body::Screw, Body::Nut})
        for (std::size_t f = 0; f < 2; ++f)
        {
            const auto& values = (body == Body::Screw ? a.atLoad.screwLoad : a.atLoad.nutLoad)[f];
            const ContactLaw& law = (body == Body::Screw ? model.screw : model.nut)[f];
            for (const double v : values)
            {
                peakLoad = std::max(peakLoad, v);
                const HertzContact h = contactStress(law, v);
                if (h.p0 > peakPressure)
                {
                    peakPressure = h.p0;
                    peakA = h.a;
                    peakB = h.b;
                }
            }
        }
    for (int i = 0; i < n; ++i)
        mostLoaded = std::max(mostLoaded, rollerLoad(a.atLoad, model, i));
    const Study& s = a.study;
    Table summary{"summary", "Summary", {"quantity", "value"}, {}};
    summary.rows = {
        {"Type", typeId(s.type)},
        {"Kinematic lead (nut travel per screw turn)", num(kinematicLead(s)) + " mm"},
        {"Lead angles screw / roller / nut", num(leadAngle(s.screw, s.pitch) / kDegree, 4) + "° / " +
                                                 num(leadAngle(s.rollers, s.pitch) / kDegree, 4) + "° / " +
                                                 num(leadAngle(s.nut, s.pitch) / kDegree, 4) + "°"},
        {"Turns per roller and side", std::to_string(m)},
        {"Backlash (free axial play)", num(1000.0 * a.play.backlash(), 5) + " µm" + (a.play.preloaded() ? " (preloaded)" : "")},
        {"X_v0 at the small load", num(1000.0 * a.nominal.smallLoadDisplacement, 5) + " µm"},
        {"Elastic lost motion X_vK", num(1000.0 * a.nominal.lostMotion, 5) + " µm"},
        {"Axial stiffness K_X = F / X_vK", num(a.nominal.stiffness / 1000.0, 5) + " N/µm"},
        {"Largest thread contact load", num(peakLoad, 5) + " N"},
        {"Peak contact pressure", num(peakPressure, 5) + " MPa"},
        {"Contact ellipse there (a × b)", num(peakA, 4) + " × " + num(peakB, 4) + " mm"},
        {"Most loaded roller / (F/n)", num(mostLoaded / (s.load.axial / n), 5)},
        {"Equilibrium iterations, residual", std::to_string(a.atLoad.iterations) + ", " + num(a.atLoad.residual, 3) + " N"},
    };
    tables.push_back(std::move(summary));

    Table contacts{"contact_points", "Initial contact points (nominal geometry, roller 1, first turn)",
                   {"pair", "roller flank", "x, mm", "y, mm", "z (off the axes plane), mm", "angle about screw axis, °",
                    "angle about roller axis, °", "radius on part, mm", "radius on roller, mm", "contact angle, °",
                    "helix tilt, °", "normal clearance, mm", "axial clearance, mm", "part curvatures, 1/mm",
                    "roller curvatures, 1/mm", "A, 1/mm", "B, 1/mm", "LM evaluations"},
                   {}};
    for (const Body body : {Body::Screw, Body::Nut})
        for (const int facing : {-1, 1})
        {
            const ContactPoint& c = a.contacts.get(body, facing);
            const Vec3 mid = 0.5 * (c.part.point + c.roller.point);
            contacts.rows.push_back({body == Body::Screw ? "screw–roller" : "nut–roller", flankName(facing), num(mid.x()),
                                     num(mid.y()), num(c.offsetFromAxesPlane), num(c.angleAboutScrewAxis / kDegree),
                                     num(c.angleAboutRollerAxis / kDegree), num(c.part.rho), num(c.roller.rho),
                                     num(c.contactAngle / kDegree), num(c.helixTilt / kDegree), num(c.normalGap),
                                     num(c.axialGap), num(c.part.curvature.k[0], 4) + ", " + num(c.part.curvature.k[1], 4),
                                     num(c.roller.curvature.k[0], 4) + ", " + num(c.roller.curvature.k[1], 4), num(c.A, 5),
                                     num(c.B, 5), std::to_string(c.evaluations)});
        }
    tables.push_back(std::move(contacts));

    Table stiffness{"stiffness", "Stiffness at the given loads", {"load, N", "X_v, µm", "X_v0, µm", "X_vK, µm", "K_X, N/µm"}, {}};
    for (const auto& k : a.atLoads)
        stiffness.rows.push_back({num(k.load), num(1000.0 * k.displacement), num(1000.0 * k.smallLoadDisplacement),
                                  num(1000.0 * k.lostMotion), num(k.stiffness / 1000.0)});
    tables.push_back(std::move(stiffness));

    Table threads{"thread_loads", "Load of every thread contact at the study load",
                  {"roller", "turn", "pair", "roller flank", "axial load, N", "normal load, N", "peak pressure, MPa",
                   "ellipse a, mm", "ellipse b, mm"},
                  {}, false};
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < m; ++j)
            for (const Body body : {Body::Screw, Body::Nut})
                for (std::size_t f = 0; f < 2; ++f)
                {
                    const double load = (body == Body::Screw ? a.atLoad.screwLoad : a.atLoad.nutLoad)[f][static_cast<std::size_t>(i * m + j)];
                    const ContactLaw& law = (body == Body::Screw ? model.screw : model.nut)[f];
                    const HertzContact h = contactStress(law, load);
                    threads.rows.push_back({std::to_string(i + 1), std::to_string(j + 1), bodyName(body) + "-roller",
                                            f == 1 ? "right" : "left", num(load), num(h.force), num(h.p0), num(h.a), num(h.b)});
                }
    tables.push_back(std::move(threads));

    if (!samples.empty())
    {
        Table mc{"monte_carlo", "Monte Carlo over the tolerances (" + std::to_string(samples.size()) + " samples)",
                 {"quantity", "mean", "sd", "5 %", "50 %", "95 %", "min", "max"}, {}};
        for (const auto& d : distributions)
            mc.rows.push_back({d.quantity, num(d.mean), num(d.sd), num(d.p05), num(d.p50), num(d.p95), num(d.min), num(d.max)});
        tables.push_back(std::move(mc));
        Table all{"monte_carlo_samples", "Monte Carlo samples",
                  {"sample", "stiffness, N/mm", "backlash, mm", "X_v0, mm", "lost motion, mm", "peak thread load, N",
                   "peak pressure, MPa", "roller share"},
                  {}, false};
        for (std::size_t k = 0; k < samples.size(); ++k)
        {
            const auto& r = samples[k];
            all.rows.push_back({std::to_string(k), num(r.stiffness, 17), num(r.backlash, 17), num(r.smallLoadDisplacement, 17),
                                num(r.lostMotion, 17), num(r.peakLoad, 17), num(r.peakPressure, 17), num(r.rollerShare, 17)});
        }
        tables.push_back(std::move(all));
    }
    return tables;
}

} // namespace verstak::prs
