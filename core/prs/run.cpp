#include "prs/run.h"

#include "common/error.h"
#include "common/limits.h"
#include "common/text.h"
#include "common/threads.h"
#include "prs/scene.h"
#include "prs/study.h"

#include <cmath>
#include <cstdlib>
#include <numbers>

namespace verstak::prs {

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

Json vec(const Vec3& v)
{
    return Json::array({v.x(), v.y(), v.z()});
}

Json contactJson(const ContactPoint& c)
{
    auto surface = [](const SurfacePoint& s) {
        return Json{{"point_mm", vec(s.point)},
                    {"radius_mm", s.rho},
                    {"angle_deg", s.theta / kDegree},
                    {"normal", vec(s.normal)},
                    {"principal_curvatures_per_mm", {s.curvature.k[0], s.curvature.k[1]}},
                    {"principal_directions", {vec(s.curvature.direction[0]), vec(s.curvature.direction[1])}}};
    };
    return {{"pair", c.partBody == Body::Screw ? "screw-roller" : "nut-roller"},
            {"roller_flank", flankName(c.rollerFacing)},
            {"part", surface(c.part)},
            {"roller", surface(c.roller)},
            {"normal", vec(c.normal)},
            {"normal_clearance_mm", c.normalGap},
            {"axial_clearance_mm", c.axialGap},
            {"axial_normal_component", c.axialNormal},
            {"contact_angle_deg", c.contactAngle / kDegree},
            {"helix_tilt_deg", c.helixTilt / kDegree},
            {"offset_from_axes_plane_mm", c.offsetFromAxesPlane},
            {"angle_about_screw_axis_deg", c.angleAboutScrewAxis / kDegree},
            {"angle_about_roller_axis_deg", c.angleAboutRollerAxis / kDegree},
            {"radius_about_screw_axis_mm", c.radiusOnScrewAxis},
            {"relative_curvature_per_mm", {{"A", c.A}, {"B", c.B}}},
            {"ellipse_major_axis", vec(c.majorAxis)},
            {"solver", {{"evaluations", c.evaluations}, {"residual_mm", c.residual}}}};
}

/// Loads of every roller and turn on one flank kind, rollers as rows.
Json perRoller(const std::vector<double>& values, int rollers, int turns)
{
    Json rows = Json::array();
    for (int i = 0; i < rollers; ++i)
    {
        Json row = Json::array();
        for (int j = 0; j < turns; ++j)
            row.push_back(values[static_cast<std::size_t>(i * turns + j)]);
        rows.push_back(std::move(row));
    }
    return rows;
}

Json branchJson(const CurveBranch& b)
{
    return {{"force_N", b.force}, {"displacement_mm", b.displacement}};
}

Json equilibriumJson(const Analysis& a)
{
    const LoadModel& model = a.model;
    const Equilibrium& eq = a.atLoad;
    Json loads, pressure, semiA, semiB;
    double peakLoad = 0, peakPressure = 0, peakA = 0, peakB = 0;
    for (const Body body : {Body::Screw, Body::Nut})
        for (std::size_t f = 0; f < 2; ++f)
        {
            const std::string key = bodyName(body) + "_" + (f == 1 ? "right" : "left");
            const auto& values = (body == Body::Screw ? eq.screwLoad : eq.nutLoad)[f];
            const ContactLaw& law = (body == Body::Screw ? model.screw : model.nut)[f];
            std::vector<double> p0(values.size()), major(values.size()), minor(values.size());
            for (std::size_t k = 0; k < values.size(); ++k)
            {
                const HertzContact h = contactStress(law, values[k]);
                p0[k] = h.p0;
                major[k] = h.a;
                minor[k] = h.b;
                if (values[k] > peakLoad)
                    peakLoad = values[k];
                if (h.p0 > peakPressure)
                {
                    peakPressure = h.p0;
                    peakA = h.a;
                    peakB = h.b;
                }
            }
            loads[key] = perRoller(values, model.rollers, model.turns);
            pressure[key] = perRoller(p0, model.rollers, model.turns);
            semiA[key] = perRoller(major, model.rollers, model.turns);
            semiB[key] = perRoller(minor, model.rollers, model.turns);
        }
    Json rollerLoads = Json::array();
    for (int i = 0; i < model.rollers; ++i)
        rollerLoads.push_back(rollerLoad(eq, model, i));
    return {{"load_N", eq.force},
            {"screw_displacement_mm", eq.screwDisplacement},
            {"roller_axial_mm", eq.rollerAxial},
            {"roller_radial_mm", eq.rollerRadial},
            {"roller_loads_N", rollerLoads},
            {"thread_loads_N", loads},
            {"peak_pressure_MPa", pressure},
            {"ellipse_a_mm", semiA},
            {"ellipse_b_mm", semiB},
            {"peak_thread_load_N", peakLoad},
            {"peak_contact_pressure_MPa", peakPressure},
            {"peak_ellipse_semi_axes_mm", {peakA, peakB}},
            {"iterations", eq.iterations},
            {"residual_N", eq.residual},
            {"convergence_N", eq.history}};
}

Json stiffnessJson(const Stiffness& s)
{
    return {{"load_N", s.load},
            {"displacement_mm", s.displacement},
            {"x_v0_mm", s.smallLoadDisplacement},
            {"lost_motion_mm", s.lostMotion},
            {"stiffness_N_per_mm", s.stiffness}};
}

Json lawJson(const ContactLaw& law)
{
    return {{"axial_clearance_mm", law.clearance},
            {"axial_normal_component", law.axialNormal},
            {"hertz_A_per_mm", law.hertz.A},
            {"hertz_B_per_mm", law.hertz.B},
            {"ellipse_ratio_b_over_a", law.hertz.ratio},
            {"elliptic_K", law.hertz.K},
            {"elliptic_E", law.hertz.E},
            {"axial_stiffness_N_per_mm1_5", law.stiffness},
            {"tooth_compliance_mm_per_N", law.toothCompliance}};
}

/// Work of a run in thread-contact evaluations: per sample two equilibria, each about
/// 700 (rigid: nested root finding) or 2000 (elastic: Newton with a sparse LU)
/// evaluations of every contact.
void checkRunWork(const Study& study, const LoadModel& model, bool allowLarge)
{
    const double contacts = static_cast<double>(model.rollers) * model.turns;
    const double perSample = 2.0 * contacts * (model.elastic ? 2000.0 : 700.0);
    checkWork(perSample * study.monteCarlo.samples, kStepLimit, "monte_carlo.samples", "thread-contact evaluations",
              allowLarge);
    checkWork(perSample * (2.0 * study.load.curvePoints + 2.0 * static_cast<double>(study.load.stiffnessLoads.size())),
              kStepLimit, "load.curve_points", "thread-contact evaluations", allowLarge);
}

int optionThreads(const CommandInput& in, const Study& study)
{
    const auto it = in.options.find("threads");
    if (it == in.options.end())
        return study.monteCarlo.threads;
    char* end = nullptr;
    const long value = std::strtol(it->second.c_str(), &end, 10);
    if (it->second.empty() || *end != '\0' || value < 0 || value > kMaxThreads)
        throw InputError("--threads", "expected 0…" + std::to_string(kMaxThreads) +
                                          " (0 = all hardware threads), found '" + clipForMessage(it->second) + "'");
    return static_cast<int>(value);
}

} // namespace

RunOutput makeRunOutput(const Analysis& a, const std::vector<SampleResult>& samples)
{
    const Study& s = a.study;
    RunOutput out;
    out.title = "PRS — " + (s.name.empty() ? typeId(s.type) + " roller screw" : s.name);
    out.parameters = studyParameters(s);
    Json& r = out.result;
    r["type"] = typeId(s.type);
    r["centre_distance_mm"] = centreDistance(s);
    r["turns_per_roller"] = a.model.turns;
    r["kinematic_lead_mm"] = kinematicLead(s);
    r["lead_angles_deg"] = {{"screw", leadAngle(s.screw, s.pitch) / kDegree},
                            {"roller", leadAngle(s.rollers, s.pitch) / kDegree},
                            {"nut", leadAngle(s.nut, s.pitch) / kDegree}};
    Json contacts = Json::array();
    for (const Body body : {Body::Screw, Body::Nut})
        for (const int facing : {-1, 1})
            contacts.push_back(contactJson(a.contacts.get(body, facing)));
    r["contact_points"] = contacts;
    r["model"] = {{"bodies", s.model.bodies == BodyModel::Elastic ? "elastic" : "rigid"},
                  {"curvatures", s.model.curvatures == CurvatureSource::Article ? "article" : "contact_points"},
                  {"screw_left", lawJson(a.model.screw[0])},
                  {"screw_right", lawJson(a.model.screw[1])},
                  {"nut_left", lawJson(a.model.nut[0])},
                  {"nut_right", lawJson(a.model.nut[1])}};
    if (a.model.elastic)
        r["model"]["segment_compliance_mm_per_N"] = {
            {"screw", a.model.screwSegment}, {"roller", a.model.rollerSegment}, {"nut", a.model.nutSegment}};
    r["backlash_mm"] = a.play.backlash();
    r["free_play_mm"] = {a.play.negative, a.play.positive};
    r["preloaded"] = a.play.preloaded();
    r["x_v0_mm"] = a.nominal.smallLoadDisplacement;
    r["lost_motion_mm"] = a.nominal.lostMotion;
    r["stiffness_N_per_mm"] = a.nominal.stiffness;
    r["at_load"] = equilibriumJson(a);
    Json stiffness = Json::array();
    for (const auto& k : a.atLoads)
        stiffness.push_back(stiffnessJson(k));
    r["stiffness"] = stiffness;
    r["force_displacement"] = {{"loading_positive", branchJson(a.curve.loadingPositive)},
                               {"unloading_positive", branchJson(a.curve.unloadingPositive)},
                               {"loading_negative", branchJson(a.curve.loadingNegative)},
                               {"unloading_negative", branchJson(a.curve.unloadingNegative)}};
    const std::vector<Distribution> distributions = summarise(samples, s.monteCarlo.histogramBins);
    if (!samples.empty())
    {
        Json list = Json::array();
        for (const auto& d : distributions)
            list.push_back({{"quantity", d.quantity},
                            {"mean", d.mean},
                            {"sd", d.sd},
                            {"min", d.min},
                            {"max", d.max},
                            {"p05", d.p05},
                            {"p50", d.p50},
                            {"p95", d.p95},
                            {"histogram", {{"edges", d.edges}, {"counts", d.counts}}}});
        r["monte_carlo"] = {{"samples", samples.size()}, {"seed", s.monteCarlo.seed}, {"distributions", list}};
    }
    r["warnings"] = a.warnings;
    out.figures = makeFigures(a, distributions);
    out.tables = makeTables(a, samples, distributions);
    SceneOptions options;
    options.turnsShown = std::min(a.model.turns, 40);
    out.scenes.push_back(threadScene(a, options));
    return out;
}

Domain domain()
{
    Command run;
    run.name = "run";
    run.usage = "STUDY.json [--threads N]";
    run.summary = "contact points of the threads, load per thread per roller (rigid or elastic bodies), backlash, "
                  "lost motion and axial stiffness, force–displacement curve, Monte Carlo over the tolerances "
                  "(split over the processes under mpirun with the same result as one process)";
    run.options = {"threads"};
    run.runPart = [](const CommandInput& in, int part, int parts, Progress& progress) {
        const Study study = parseStudy(in.study, in.path);
        const ContactSet contacts = solveContacts(study);
        const LoadModel model = makeLoadModel(study, contacts);
        checkRunWork(study, model, in.allowLarge);
        const auto total = static_cast<std::uint64_t>(study.monteCarlo.samples);
        const auto share = [&](int p) { return total * static_cast<std::uint64_t>(p) / static_cast<std::uint64_t>(parts); };
        const std::uint64_t first = share(part), end = share(part + 1);
        const auto samples = runSamples(study, model, first, end, optionThreads(in, study), progress, 0.0, 1.0);
        return Json{{"first", first}, {"end", end}, {"samples", samplesJson(samples)}};
    };
    run.mergeParts = [](const CommandInput& in, const std::vector<Json>& parts) {
        const Study study = parseStudy(in.study, in.path);
        std::vector<SampleResult> samples;
        for (const auto& part : parts)
            for (const auto& s : samplesFromJson(part.at("samples")))
                samples.push_back(s);
        return makeRunOutput(analyse(study), samples);
    };
    run.run = [runPart = run.runPart, mergeParts = run.mergeParts](const CommandInput& in, Progress& progress) {
        return mergeParts(in, {runPart(in, 0, 1, progress)});
    };

    Domain prs;
    prs.id = "prs";
    prs.title = "PRS — planetary roller screw: contact points, load distribution, stiffness";
    prs.commands = {run};
    prs.validate = [](const Json& study, const std::string& source) { parseStudy(study, source); };
    return prs;
}

} // namespace verstak::prs
