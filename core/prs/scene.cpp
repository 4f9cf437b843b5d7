#include "prs/scene.h"

#include "common/output.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>

namespace verstak::prs {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

/// One part's thread surface: its profile swept helically around its own axis, placed in
/// the global frame by a rotation φ about x (after a shift along x).
struct BodySurface
{
    Body body;
    ToothProfile profile;
    double axisY = 0;      ///< local axis position (roller: a)
    double h = 0;          ///< lead / 2π
    double toothCentre = 0;
    double rotation = 0;   ///< φ of the placement
    double shift = 0;      ///< x shift of the placement
};

struct Placement
{
    double rotation, shift;
    Vec3 toGlobal(const Vec3& local) const
    {
        const double c = std::cos(rotation), s = std::sin(rotation);
        return {local.x() + shift, c * local.y() - s * local.z(), s * local.y() + c * local.z()};
    }
    Vec3 toLocal(const Vec3& global) const
    {
        const double c = std::cos(rotation), s = std::sin(rotation);
        return {global.x() - shift, c * global.y() + s * global.z(), -s * global.y() + c * global.z()};
    }
};

double reduce(double value, double pitch)
{
    return value - pitch * std::round(value / pitch);
}

/// Axial clearance from a flank point facing `facing` (in the mate's frame) to the mate's
/// flank facing back, or NaN where the point is not over the mate's flank.
double clearanceTo(const Vec3& local, int facing, const BodySurface& mate, double pitch)
{
    const double dy = local.y() - mate.axisY;
    const double rho = std::hypot(dy, local.z());
    if (rho < mate.profile.innerRadius() || rho > mate.profile.outerRadius())
        return kNoValue;
    const double theta = std::atan2(local.z(), dy);
    const double mateX = mate.toothCentre - facing * mate.profile.halfThickness(rho) + mate.h * theta;
    // The mate's tooth stands on the `facing` side: its flank's nearest copy (period p).
    return reduce(facing * (mateX - local.x()) - pitch / 2, pitch) + pitch / 2;
}

struct ZetaSample
{
    double zeta;
    int facing; ///< ±1 on a flank, 0 on crest or root
};

/// Profile parameters of one pitch, with the crest and root edges as exact samples.
std::vector<ZetaSample> periodSamples(const ToothProfile& profile, double pitch)
{
    const bool internal = profile.body() == Body::Nut;
    const double crest = profile.halfThickness(internal ? profile.innerRadius() : profile.outerRadius());
    const double root = profile.halfThickness(internal ? profile.outerRadius() : profile.innerRadius());
    constexpr int flankSamples = 10;
    std::vector<ZetaSample> z{{-pitch / 2, 0}};
    for (int k = 0; k <= flankSamples; ++k)
        z.push_back({-root + (root - crest) * k / flankSamples, k == 0 || k == flankSamples ? 0 : -1});
    z.push_back({0.0, 0});
    for (int k = 0; k <= flankSamples; ++k)
        z.push_back({crest + (root - crest) * k / flankSamples, k == 0 || k == flankSamples ? 0 : 1});
    return z;
}

Mesh3D bodyMesh(const BodySurface& b, double pitch, double x0, double x1, int angular, const std::string& name,
                const std::string& color, const std::function<double(const Vec3&, int)>& clearance)
{
    Mesh3D mesh;
    mesh.name = name;
    mesh.color = color;
    const std::vector<ZetaSample> period = periodSamples(b.profile, pitch);
    const double lead = 2.0 * kPi * b.h;
    const double zetaFrom = x0 - b.toothCentre - std::max(0.0, lead) - pitch;
    const double zetaTo = x1 - b.toothCentre - std::min(0.0, lead) + pitch;
    const int firstPeriod = static_cast<int>(std::floor(zetaFrom / pitch));
    const int lastPeriod = static_cast<int>(std::ceil(zetaTo / pitch));
    std::vector<ZetaSample> zetas;
    for (int k = firstPeriod; k <= lastPeriod; ++k)
        for (const auto& s : period)
            zetas.push_back({s.zeta + k * pitch, s.facing});
    const Placement place{b.rotation, b.shift};
    const int columns = static_cast<int>(zetas.size());
    for (int t = 0; t <= angular; ++t)
    {
        const double theta = 2.0 * kPi * t / angular;
        for (const auto& s : zetas)
        {
            const double rho = b.profile.surfaceRadius(s.zeta);
            const Vec3 local{b.toothCentre + s.zeta + b.h * theta, b.axisY + rho * std::cos(theta), rho * std::sin(theta)};
            const Vec3 p = place.toGlobal(local);
            mesh.vertices.push_back({p.x(), p.y(), p.z()});
            mesh.values.push_back(s.facing != 0 && clearance ? clearance(p, s.facing) : kNoValue);
        }
    }
    for (int t = 0; t < angular; ++t)
        for (int c = 0; c + 1 < columns; ++c)
        {
            const int a = t * columns + c, d = a + columns;
            mesh.triangles.push_back({a, a + 1, d + 1});
            mesh.triangles.push_back({a, d + 1, d});
        }
    // Flat ends at x0 and x1.
    mesh.sections = {{{x0, 0, 0}, {1, 0, 0}}, {{x1, 0, 0}, {-1, 0, 0}}};
    return mesh;
}

} // namespace

SectionPlane3D nutOpeningSection()
{
    return {{0, 0, 0}, {0.0, 1.0 / std::sqrt(2.0), -1.0 / std::sqrt(2.0)}};
}

SectionPlane3D axesPlaneSection()
{
    return {{0, 0, 0}, {0, 0, -1}};
}

Scene3D threadScene(const Analysis& analysis, const SceneOptions& options)
{
    const Study& s = analysis.study;
    const double p = s.pitch;
    const int n = analysis.model.rollers, m = analysis.model.turns;
    const int shown = options.turnsShown > 0 ? std::min(options.turnsShown, m) : m;
    const FlankPair screwPair = makeFlankPair(s, Body::Screw, 1), nutPair = makeFlankPair(s, Body::Nut, 1);
    const double hScrew = screwPair.part.h;
    auto surface = [&](const Flank& flank, Body body, double rotation, double shift) {
        return BodySurface{body, flank.profile, flank.axisY, flank.h, flank.toothCentre, rotation, shift};
    };
    const BodySurface screw = surface(screwPair.part, Body::Screw, 0, 0);
    const BodySurface nut = surface(nutPair.part, Body::Nut, 0, 0);
    const BodySurface roller0 = surface(screwPair.roller, Body::Roller, 0, 0);
    auto rollerPlacement = [&](int i) {
        const double phi = 2.0 * kPi * i / n;
        return Placement{phi, hScrew * phi}; // turned with the screw's helix, so it meshes alike
    };

    const double x0 = analysis.contacts.screwLeft.roller.point.x() - 0.75 * p;
    const double x1 = x0 + shown * p;
    Scene3D scene;
    scene.id = kSceneId;
    scene.title = "Thread surfaces, loaded contacts and normals; ellipses magnified";
    scene.axisLabels = {"x, mm", "y, mm", "z, mm"};
    const double cap = options.clearanceCap;
    auto keep = [cap](double gap) { return std::isfinite(gap) && std::abs(gap) <= cap ? gap : kNoValue; };

    // Screw and nut: their mates are the nearest roller, taken into its own frame.
    auto nearestRollerClearance = [&](const Vec3& global, int facing) {
        const double phi = std::atan2(global.z(), global.y());
        const int i = ((static_cast<int>(std::lround(phi / (2.0 * kPi / n))) % n) + n) % n;
        const Vec3 local = rollerPlacement(i).toLocal(global);
        return keep(clearanceTo(local, facing, roller0, p));
    };
    Mesh3D screwMesh = bodyMesh(screw, p, x0 - 2 * p, x1 + 2 * p, 160, "screw", "#8da0b8",
                                [&](const Vec3& g, int f) { return nearestRollerClearance(g, f); });
    scene.meshes.push_back(std::move(screwMesh));
    for (int i = 0; i < n; ++i)
    {
        const Placement place = rollerPlacement(i);
        BodySurface r = roller0;
        r.rotation = place.rotation;
        r.shift = place.shift;
        scene.meshes.push_back(bodyMesh(r, p, x0, x1, 48, i == 0 ? "rollers" : "", "#c9a66b",
                                        [&, place](const Vec3& g, int f) {
                                            const Vec3 local = place.toLocal(g);
                                            const double toScrew = clearanceTo(local, f, screw, p);
                                            return keep(std::isfinite(toScrew) ? toScrew : clearanceTo(local, f, nut, p));
                                        }));
    }
    Mesh3D nutMesh = bodyMesh(nut, p, x0, x1, 200, "nut", "#a3b18a",
                              [&](const Vec3& g, int f) { return nearestRollerClearance(g, f); });
    nutMesh.opacity = 1.0;
    if (options.cutNut)
        nutMesh.sections.push_back(nutOpeningSection());
    scene.meshes.push_back(std::move(nutMesh));
    for (auto& mesh : scene.meshes)
    {
        mesh.colorMap = "red-green";
        mesh.valueMin = 0.0;
        mesh.valueMax = cap;
    }
    scene.meshes.front().valueTitle = "axial clearance to the mating flank, mm";

    // Loaded contacts of every roller and turn: small points coloured by load, normals, and
    // the contact ellipses as outlines, so that the clearance colour of the flanks under
    // them stays readable (filled ellipses and full-size markers covered just that patch).
    ScalarPoints3D points;
    points.title = "axial load per thread contact, N";
    points.colorMap = "green-red";
    points.labelsShown = false;
    points.markerScale = options.markerScale;
    Polyline3D normals{"contact normals", {}, "#202830", 1.0};
    Polyline3D ellipses{"contact ellipses ×" + formatNumber(options.ellipseScale, 3), {}, "#6a3d9a", 0.6};
    const double nan = kNoValue;
    constexpr int kEllipseSegments = 32;
    for (const Body body : {Body::Screw, Body::Nut})
        for (const int facing : {-1, 1})
        {
            const ContactPoint& c = analysis.contacts.get(body, facing);
            const ContactLaw& law = (body == Body::Screw ? analysis.model.screw : analysis.model.nut)[facing > 0 ? 1 : 0];
            const auto& loads = (body == Body::Screw ? analysis.atLoad.screwLoad : analysis.atLoad.nutLoad)[facing > 0 ? 1 : 0];
            const Vec3 mid = 0.5 * (c.part.point + c.roller.point);
            const Vec3 minor = c.normal.cross(c.majorAxis).normalized();
            for (int i = 0; i < n; ++i)
                for (int j = 0; j < shown; ++j)
                {
                    const double load = loads[static_cast<std::size_t>(i * m + j)];
                    if (!(load > 0.0))
                        continue;
                    const Placement place = rollerPlacement(i);
                    auto global = [&](const Vec3& v) -> Vec3 { return place.toGlobal(v + Vec3(j * p, 0, 0)); };
                    auto direction = [&](const Vec3& v) -> Vec3 { return place.toGlobal(v) - place.toGlobal(Vec3::Zero()); };
                    const Vec3 at = global(mid);
                    const HertzContact h = contactStress(law, load);
                    points.points.push_back({at.x(), at.y(), at.z()});
                    points.values.push_back(load);
                    points.labels.push_back("roller " + std::to_string(i + 1) + ", turn " + std::to_string(j + 1) + ", " +
                                            bodyName(body) + " (" + flankName(facing) + "): " + formatNumber(load, 4) +
                                            " N, p0 " + formatNumber(h.p0, 4) + " MPa");
                    const Vec3 tip = at + 1.5 * direction(c.normal);
                    normals.points.push_back({at.x(), at.y(), at.z()});
                    normals.points.push_back({tip.x(), tip.y(), tip.z()});
                    normals.points.push_back({nan, nan, nan});
                    const Vec3 a = options.ellipseScale * h.a * direction(c.majorAxis);
                    const Vec3 b = options.ellipseScale * h.b * direction(minor);
                    for (int k = 0; k <= kEllipseSegments; ++k)
                    {
                        const double t = 2.0 * kPi * k / kEllipseSegments;
                        const Vec3 q = at + std::cos(t) * a + std::sin(t) * b;
                        ellipses.points.push_back({q.x(), q.y(), q.z()});
                    }
                    ellipses.points.push_back({nan, nan, nan});
                }
        }
    if (!points.points.empty())
        scene.scalarPoints.push_back(std::move(points));
    if (!normals.points.empty())
        scene.polylines.push_back(std::move(normals));
    if (!ellipses.points.empty())
        scene.polylines.push_back(std::move(ellipses));
    return scene;
}

} // namespace verstak::prs
