#include "prs/study.h"

#include "common/error.h"
#include "common/output.h"
#include "common/text.h"
#include "common/threads.h"

#include <cmath>
#include <cstdlib>
#include <numbers>

namespace verstak::prs {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDegree = kPi / 180.0;
/// How closely the pitch circles must close (d_nut = d_screw + 2 d_roller), mm.
constexpr double kPitchCircleTolerance = 1e-3;
/// Relative tolerance of the lead-angle conditions n/d.
constexpr double kLeadTolerance = 1e-4;

std::string mm(double value)
{
    return formatNumber(value, 6) + " mm";
}

int readHand(const JsonField& part, int starts)
{
    if (!part.has("hand"))
    {
        if (starts == 0)
            return 1;
        part["hand"].fail("missing (\"right\" or \"left\")");
    }
    const JsonField field = part["hand"];
    const std::string hand = field.string();
    if (hand == "right")
        return 1;
    if (hand == "left")
        return -1;
    field.fail("expected \"right\" or \"left\", found \"" + clipForMessage(hand) + "\"");
}

Part readPart(const JsonField& object, double pitch, int minStarts, const std::set<std::string>& extra)
{
    std::set<std::string> known{"starts", "hand", "pitch_diameter_mm", "crest_diameter_mm", "root_diameter_mm",
                                "tooth_thickness_mm"};
    known.insert(extra.begin(), extra.end());
    rejectUnknownFields(object, known);
    Part part;
    part.starts = static_cast<int>(object["starts"].integerIn(minStarts, 100));
    part.hand = readHand(object, part.starts);
    part.pitchDiameter = object["pitch_diameter_mm"].numberIn(0.1, 10000.0);
    part.crestDiameter = object["crest_diameter_mm"].numberIn(0.1, 10000.0);
    part.rootDiameter = object["root_diameter_mm"].numberIn(0.1, 10000.0);
    part.toothThickness = object.numberInOr("tooth_thickness_mm", 0.01 * pitch, 0.99 * pitch, 0.5 * pitch);
    return part;
}

/// External parts: root < pitch < crest; the nut: crest (minor) < pitch < root (major).
void checkDiameters(const JsonField& object, const Part& part, bool internal)
{
    const double low = internal ? part.crestDiameter : part.rootDiameter;
    const double high = internal ? part.rootDiameter : part.crestDiameter;
    const std::string lowName = internal ? "crest_diameter_mm" : "root_diameter_mm";
    const std::string highName = internal ? "root_diameter_mm" : "crest_diameter_mm";
    if (!(low < part.pitchDiameter && part.pitchDiameter < high))
        object["pitch_diameter_mm"].fail("must lie between " + lowName + " (" + mm(low) + ") and " + highName + " (" +
                                         mm(high) + "), found " + mm(part.pitchDiameter) +
                                         (internal ? " (the nut's crest is its minor diameter)" : ""));
}

void checkFit(const JsonField& root, const Study& s)
{
    const double a = centreDistance(s);
    const double expected = s.screw.pitchDiameter + 2.0 * s.rollers.pitchDiameter;
    if (std::abs(s.nut.pitchDiameter - expected) > kPitchCircleTolerance)
        root["nut"]["pitch_diameter_mm"].fail("the rollers must touch screw and nut on their pitch circles: expected "
                                              "d_screw + 2·d_roller = " + mm(expected) + ", found " +
                                              mm(s.nut.pitchDiameter));
    // Neighbouring rollers on the orbit of radius a, centres 2a·sin(π/n) apart.
    const int n = s.rollers.count;
    const double spacing = 2.0 * a * std::sin(kPi / n);
    if (s.rollers.crestDiameter >= spacing)
    {
        const int most = static_cast<int>(std::floor(kPi / std::asin(std::min(1.0, s.rollers.crestDiameter / (2.0 * a)))));
        root["rollers"]["count"].fail(std::to_string(n) + " rollers of crest diameter " + mm(s.rollers.crestDiameter) +
                                      " overlap around the screw (centres " + mm(spacing) + " apart on the orbit of "
                                      "diameter " + mm(2 * a) + "); at most " + std::to_string(most) + " fit");
    }
}

/// n/d of two parts equal (their helices have equal lead angles on the pitch diameters).
bool leadAnglesMatch(const Part& a, const Part& b)
{
    const double x = a.starts / a.pitchDiameter, y = b.starts / b.pitchDiameter;
    return std::abs(x - y) <= kLeadTolerance * std::max(x, y);
}

std::string leadText(const std::string& name, const Part& p)
{
    return "n/d of the " + name + " = " + std::to_string(p.starts) + "/" + formatNumber(p.pitchDiameter) + " = " +
           formatNumber(p.starts / p.pitchDiameter, 5) + " 1/mm";
}

void checkStarts(const JsonField& root, const Study& s)
{
    const JsonField screw = root["screw"], nut = root["nut"], rollers = root["rollers"];
    const std::string type = typeId(s.type);
    auto sameAsScrew = [&] {
        if (s.nut.starts != s.screw.starts)
            nut["starts"].fail("the " + type + " type has as many nut starts as screw starts (" +
                               std::to_string(s.screw.starts) + "), found " + std::to_string(s.nut.starts));
        if (s.nut.hand != s.screw.hand)
            nut["hand"].fail("the nut's thread must have the hand of the screw's for the " + type + " type");
    };
    switch (s.type)
    {
    case PrsType::Standard:
        if (s.rollers.starts == 0)
            rollers["starts"].fail("the standard type has threaded rollers (≥ 1 start); grooved rollers are the "
                                   "recirculating or differential type");
        sameAsScrew();
        if (s.rollers.hand != s.nut.hand)
            rollers["hand"].fail("the rollers roll inside the nut without axial travel only with the nut's hand");
        if (!leadAnglesMatch(s.rollers, s.nut))
            rollers["starts"].fail("the rollers roll inside the nut without axial travel only if the lead angles match: " +
                                   leadText("rollers", s.rollers) + ", " + leadText("nut", s.nut));
        break;
    case PrsType::Inverted:
        if (s.rollers.starts == 0)
            rollers["starts"].fail("the inverted type has threaded rollers (≥ 1 start)");
        sameAsScrew();
        if (s.rollers.hand != -s.screw.hand)
            rollers["hand"].fail("the rollers travel with the screw only if their helices lie parallel to the screw's "
                                 "where they touch: an external mesh needs the opposite hand to the screw's");
        if (!leadAnglesMatch(s.rollers, s.screw))
            rollers["starts"].fail("the rollers travel with the screw only if the lead angles match: " +
                                   leadText("rollers", s.rollers) + ", " + leadText("screw", s.screw));
        break;
    case PrsType::Recirculating:
        if (s.rollers.starts != 0)
            rollers["starts"].fail("the recirculating type has grooved rollers (0 starts, annular grooves), found " +
                                   std::to_string(s.rollers.starts));
        sameAsScrew();
        break;
    case PrsType::Differential:
        if (s.rollers.starts != 0)
            rollers["starts"].fail("the differential type has grooved rollers (0 starts), found " +
                                   std::to_string(s.rollers.starts));
        if (s.nut.starts != 0)
            nut["starts"].fail("the differential type has an annularly grooved nut (0 starts): the screw alone is "
                               "threaded, found " + std::to_string(s.nut.starts));
        break;
    }
    if (s.screw.starts == 0)
        screw["starts"].fail("the screw must be threaded (≥ 1 start)");
    // Equally spaced rollers see the screw's and the nut's threads shifted by
    // (L_screw − L_nut)/n per roller; they mesh alike only if that is whole pitches.
    const int difference = s.screw.hand * s.screw.starts - s.nut.hand * s.nut.starts;
    if (difference % s.rollers.count != 0)
        rollers["count"].fail("equally spaced rollers mesh alike only if n_screw − n_nut (" + std::to_string(difference) +
                              ", with hands) is a multiple of the number of rollers, found " +
                              std::to_string(s.rollers.count));
}

void checkProfiles(const JsonField& root, const Study& s)
{
    const double p = s.pitch;
    const JsonField rollers = root["rollers"];
    if (s.rollers.flank == FlankShape::Arc)
    {
        const double r = 0.5 * s.rollers.pitchDiameter, R = s.rollers.profileRadius;
        const double sinA = std::sin(s.halfAngle);
        const double centre = r - R * sinA;
        const double rootR = 0.5 * s.rollers.rootDiameter, crestR = 0.5 * s.rollers.crestDiameter;
        if (centre > rootR)
            rollers["profile_radius_mm"].fail("the flank arc turns back above the roller's root: it must be at least "
                                              "(r − r_root)/sin α = " + mm((r - rootR) / sinA) + ", found " + mm(R));
        if (crestR - centre > R)
            rollers["profile_radius_mm"].fail("the flank arc ends below the roller's crest: it must be at least " +
                                              mm((crestR - r) / (1.0 - sinA)) + ", found " + mm(R));
    }
    else if (s.model.curvatures == CurvatureSource::Article)
        rollers["flank"].fail("a straight roller flank has no curvature along the profile in the article's radii (a line "
                              "contact): use \"arc\" or model.curvatures \"contact_points\"");
    for (const Body body : {Body::Screw, Body::Roller, Body::Nut})
    {
        const ToothProfile tooth(s, body);
        const bool internal = body == Body::Nut;
        const double crest = internal ? tooth.innerRadius() : tooth.outerRadius();
        const double base = internal ? tooth.outerRadius() : tooth.innerRadius();
        const std::string name = body == Body::Roller ? "rollers" : bodyName(body);
        if (!(tooth.halfThickness(crest) > 0.0))
            root[name]["tooth_thickness_mm"].fail("the " + bodyName(body) + " tooth comes to a point below its crest: "
                                                  "make it thicker or the profile angle smaller");
        if (!(2.0 * tooth.halfThickness(base) < p))
            root[name]["tooth_thickness_mm"].fail("neighbouring " + bodyName(body) + " teeth overlap at the root (" +
                                                  mm(2.0 * tooth.halfThickness(base)) + " thick, pitch " + mm(p) +
                                                  "): make it thinner or the root shallower");
    }
}

template <typename T>
T choice(const JsonField& field, const std::vector<std::pair<std::string, T>>& options)
{
    const std::string value = field.string();
    std::string list;
    for (const auto& [name, option] : options)
    {
        if (name == value)
            return option;
        list += (list.empty() ? "\"" : ", \"") + name + "\"";
    }
    field.fail("unknown value \"" + clipForMessage(value) + "\" (expected " + list + ")");
}

Tolerance readTolerance(const JsonField& object, double limit)
{
    rejectUnknownFields(object, {"screw", "roller", "nut"});
    return {object.numberInOr("screw", 0.0, limit, 0.0), object.numberInOr("roller", 0.0, limit, 0.0),
            object.numberInOr("nut", 0.0, limit, 0.0)};
}

} // namespace

Study parseStudy(const Json& json, const std::string& source)
{
    const JsonField root = JsonField::root(json, source);
    rejectUnknownFields(root, {"verstak", "domain", "name", "description", "type", "pitch_mm", "profile_angle_deg",
                               "engaged_length_mm", "screw", "nut", "rollers", "material", "load", "model",
                               "tolerances", "monte_carlo"});
    Study s;
    s.name = root.stringOr("name", "");
    s.description = root.stringOr("description", "");
    s.type = choice<PrsType>(root["type"], {{"standard", PrsType::Standard},
                                            {"inverted", PrsType::Inverted},
                                            {"recirculating", PrsType::Recirculating},
                                            {"differential", PrsType::Differential}});
    s.pitch = root["pitch_mm"].numberIn(0.05, 50.0);
    s.halfAngle = 0.5 * root["profile_angle_deg"].numberIn(20.0, 140.0) * kDegree;
    s.screw = readPart(root["screw"], s.pitch, 0, {});
    s.nut = readPart(root["nut"], s.pitch, 0, {"outer_diameter_mm"});
    const JsonField rollers = root["rollers"];
    static_cast<Part&>(s.rollers) = readPart(rollers, s.pitch, 0, {"count", "flank", "profile_radius_mm"});
    s.rollers.count = static_cast<int>(rollers["count"].integerIn(1, 64));
    s.rollers.flank = choice<FlankShape>(rollers["flank"], {{"arc", FlankShape::Arc}, {"straight", FlankShape::Straight}});
    if (s.rollers.flank == FlankShape::Arc)
        s.rollers.profileRadius = rollers["profile_radius_mm"].numberIn(0.01, 10000.0);
    checkDiameters(root["screw"], s.screw, false);
    checkDiameters(root["nut"], s.nut, true);
    checkDiameters(rollers, s.rollers, false);
    s.engagedLength = root["engaged_length_mm"].numberIn(s.pitch, 2000.0 * s.pitch);

    if (root.has("material"))
    {
        const JsonField material = root["material"];
        rejectUnknownFields(material, {"E_GPa", "poisson"});
        s.material.E = material["E_GPa"].numberIn(1.0, 1500.0) * 1000.0;
        s.material.nu = material["poisson"].numberIn(0.0, 0.49);
    }
    else
        root["material"].fail("missing ({\"E_GPa\": 206, \"poisson\": 0.3} for steel)");

    const JsonField load = root["load"];
    rejectUnknownFields(load, {"axial_N", "stiffness_loads_N", "curve_points", "small_load_fraction"});
    s.load.axial = load["axial_N"].numberIn(1e-3, 1e8);
    if (load.has("stiffness_loads_N"))
    {
        const JsonField loads = load["stiffness_loads_N"];
        if (loads.size() > 50)
            loads.fail("expected at most 50 loads, found " + std::to_string(loads.size()));
        for (std::size_t k = 0; k < loads.size(); ++k)
            s.load.stiffnessLoads.push_back(loads[k].numberIn(1e-3, 1e8));
    }
    else
        s.load.stiffnessLoads = {s.load.axial};
    s.load.curvePoints = static_cast<int>(load.integerInOr("curve_points", 3, 201, 21));
    s.load.smallLoadFraction = load.numberInOr("small_load_fraction", 1e-4, 0.5, 0.01);

    if (root.has("model"))
    {
        const JsonField model = root["model"];
        rejectUnknownFields(model, {"bodies", "curvatures", "nut_support", "screw_bore_mm"});
        if (model.has("bodies"))
            s.model.bodies = choice<BodyModel>(model["bodies"], {{"rigid", BodyModel::Rigid}, {"elastic", BodyModel::Elastic}});
        if (model.has("curvatures"))
            s.model.curvatures = choice<CurvatureSource>(
                model["curvatures"], {{"article", CurvatureSource::Article}, {"contact_points", CurvatureSource::ContactPoints}});
        if (model.has("nut_support"))
            s.model.nutSupport = choice<NutSupport>(
                model["nut_support"], {{"same_end", NutSupport::SameEnd}, {"opposite_end", NutSupport::OppositeEnd}});
        s.model.screwBoreDiameter = model.numberInOr("screw_bore_mm", 0.0, 0.9 * s.screw.rootDiameter, 0.0);
    }
    const JsonField nut = root["nut"];
    if (nut.has("outer_diameter_mm"))
        s.model.nutOuterDiameter = nut["outer_diameter_mm"].numberIn(s.nut.rootDiameter * 1.01, 20000.0);
    else if (s.model.bodies == BodyModel::Elastic)
        nut["outer_diameter_mm"].fail("missing: the elastic model needs the nut's outer diameter for its axial compliance");

    if (root.has("tolerances"))
    {
        const JsonField t = root["tolerances"];
        rejectUnknownFields(t, {"pitch_mm", "diameter_mm", "sigmas", "truncate"});
        if (t.has("pitch_mm"))
            s.tolerances.pitch = readTolerance(t["pitch_mm"], 0.25 * s.pitch);
        if (t.has("diameter_mm"))
            s.tolerances.diameter = readTolerance(t["diameter_mm"], 0.25 * s.pitch);
        s.tolerances.sigmasPerTolerance = t.numberInOr("sigmas", 1.0, 10.0, 3.0);
        s.tolerances.truncate = t.booleanOr("truncate", true);
    }
    if (root.has("monte_carlo"))
    {
        const JsonField mc = root["monte_carlo"];
        rejectUnknownFields(mc, {"samples", "seed", "threads", "histogram_bins"});
        s.monteCarlo.samples = static_cast<int>(mc.integerInOr("samples", 0, 1000000, 0));
        s.monteCarlo.seed = static_cast<unsigned long long>(mc.integerInOr("seed", 0, 9007199254740992LL, 1));
        s.monteCarlo.threads = static_cast<int>(mc.integerInOr("threads", 0, kMaxThreads, 0));
        s.monteCarlo.histogramBins = static_cast<int>(mc.integerInOr("histogram_bins", 5, 200, 20));
    }

    checkFit(root, s);
    checkStarts(root, s);
    checkProfiles(root, s);
    return s;
}

} // namespace verstak::prs
