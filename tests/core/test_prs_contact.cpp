// PRS contact points and Hertz contact, each against an independent route: the contact
// conditions re-evaluated on the surfaces, the mirror symmetry of the mechanism, closed
// forms of Hertz theory and the Boussinesq integral of the Hertz pressure.
#include "io/json.h"
#include "prs/contact.h"
#include "prs/hertz.h"
#include "prs/study.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

using namespace verstak;
using namespace verstak::prs;

namespace {

constexpr double kPi = std::numbers::pi;

Json exampleJson(const std::string& name)
{
    return loadJsonFile(std::string(VERSTAK_SOURCE_DIR) + "/resources/studies/prs/" + name + ".json");
}

Study example(const std::string& name)
{
    return parseStudy(exampleJson(name), name);
}

double distance(const FlankPair& pair, double r1, double t1, double r2, double t2)
{
    return (pair.roller.point(r2, t2) - pair.part.point(r1, t1)).norm();
}

} // namespace

TEST(PrsContact, NormalsCollinearAndGapStationary)
{
    for (const std::string name : {"standard_published", "inverted", "recirculating", "differential"})
    {
        const Study study = example(name);
        for (const Body body : {Body::Screw, Body::Nut})
            for (const int facing : {-1, 1})
            {
                const FlankPair pair = makeFlankPair(study, body, facing);
                const ContactPoint c = solveContact(pair);
                SCOPED_TRACE(name + " " + bodyName(body) + " " + flankName(facing));
                // Collinear normals, and the connecting vector along them.
                EXPECT_LT(c.part.normal.cross(c.roller.normal).norm(), 1e-9);
                EXPECT_LT((c.roller.point - c.part.point).cross(c.part.normal).norm(), 1e-9);
                EXPECT_NEAR(c.part.normal.dot(c.roller.normal), -1.0, 1e-12);
                // Stationary distance: its derivative along each surface parameter, by
                // central differences, per millimetre moved on the surface.
                const double d0 = distance(pair, c.part.rho, c.part.theta, c.roller.rho, c.roller.theta);
                EXPECT_NEAR(std::abs(c.normalGap), d0, 1e-12);
                const double eps = 1e-6;
                const double speed[4] = {pair.part.dRho(c.part.rho, c.part.theta).norm(),
                                         pair.part.dTheta(c.part.rho, c.part.theta).norm(),
                                         pair.roller.dRho(c.roller.rho, c.roller.theta).norm(),
                                         pair.roller.dTheta(c.roller.rho, c.roller.theta).norm()};
                for (int k = 0; k < 4; ++k)
                {
                    double plus[4] = {c.part.rho, c.part.theta, c.roller.rho, c.roller.theta};
                    double minus[4] = {c.part.rho, c.part.theta, c.roller.rho, c.roller.theta};
                    plus[k] += eps;
                    minus[k] -= eps;
                    const double slope = (distance(pair, plus[0], plus[1], plus[2], plus[3]) -
                                          distance(pair, minus[0], minus[1], minus[2], minus[3])) /
                                         (2 * eps * speed[k]);
                    EXPECT_LT(std::abs(slope), 1e-9) << "parameter " << k;
                }
            }
    }
}

TEST(PrsContact, MirrorSymmetricFlanksGiveMirrorSymmetricPoints)
{
    // Turning the mechanism half a turn about the y axis maps it onto itself and swaps the
    // flanks: (x, y, z) → (2·x_tooth − x, y, −z), normals (−nx, ny, −nz).
    for (const std::string name : {"standard_published", "inverted", "recirculating"})
    {
        const Study study = example(name);
        const ContactSet set = solveContacts(study);
        for (const Body body : {Body::Screw, Body::Nut})
        {
            SCOPED_TRACE(name + " " + bodyName(body));
            const ContactPoint& left = set.get(body, -1);
            const ContactPoint& right = set.get(body, 1);
            const double toothX = body == Body::Screw ? study.pitch / 2
                                                      : makeFlankPair(study, Body::Nut, 1).roller.toothCentre;
            const double shift = std::remainder(left.roller.point.x() + right.roller.point.x() - 2 * toothX, study.pitch);
            EXPECT_NEAR(shift, 0.0, 1e-9);
            EXPECT_NEAR(left.roller.point.y(), right.roller.point.y(), 1e-9);
            EXPECT_NEAR(left.roller.point.z(), -right.roller.point.z(), 1e-9);
            EXPECT_NEAR(left.part.point.z(), -right.part.point.z(), 1e-9);
            EXPECT_NEAR(left.normal.x(), -right.normal.x(), 1e-9);
            EXPECT_NEAR(left.normal.y(), right.normal.y(), 1e-9);
            EXPECT_NEAR(left.normal.z(), -right.normal.z(), 1e-9);
            EXPECT_NEAR(left.normalGap, right.normalGap, 1e-12);
            EXPECT_NEAR(left.A, right.A, 1e-9);
            EXPECT_NEAR(left.B, right.B, 1e-9);
        }
    }
}

TEST(PrsContact, MatchingLeadsPutThePointOnThePlaneOfTheAxes)
{
    // Standard type: roller and nut have equal lead angles (internal mesh, same hand),
    // screw and roller do not. With p/2 teeth on that pair the flanks touch (gap 0).
    Json json = exampleJson("standard_published");
    json["nut"]["tooth_thickness_mm"] = 1.0;
    json["rollers"]["tooth_thickness_mm"] = 1.0;
    const ContactSet standard = solveContacts(parseStudy(json, "standard"));
    for (const int f : {-1, 1})
    {
        EXPECT_NEAR(standard.get(Body::Nut, f).normalGap, 0.0, 1e-12);
        EXPECT_NEAR(standard.get(Body::Nut, f).part.point.z(), 0.0, 1e-9);
        EXPECT_NEAR(standard.get(Body::Nut, f).roller.point.z(), 0.0, 1e-9);
        EXPECT_GT(std::abs(standard.get(Body::Screw, f).offsetFromAxesPlane), 0.3); // 0.6 mm off the plane
    }
    // Inverted type: the roller's helix matches the screw's (external mesh, opposite hand).
    Json inverted = exampleJson("inverted");
    inverted["screw"]["tooth_thickness_mm"] = 1.0;
    inverted["rollers"]["tooth_thickness_mm"] = 1.0;
    const ContactSet set = solveContacts(parseStudy(inverted, "inverted"));
    for (const int f : {-1, 1})
    {
        EXPECT_NEAR(set.get(Body::Screw, f).normalGap, 0.0, 1e-12);
        EXPECT_NEAR(set.get(Body::Screw, f).offsetFromAxesPlane, 0.0, 1e-9);
        EXPECT_GT(std::abs(set.get(Body::Nut, f).offsetFromAxesPlane), 0.1);
    }
    // A grooved roller on the same screw: the helices cross at γ_screw, the point leaves the plane.
    inverted["type"] = "recirculating";
    inverted["rollers"]["starts"] = 0;
    const ContactSet crossed = solveContacts(parseStudy(inverted, "crossed"));
    EXPECT_GT(std::abs(crossed.get(Body::Screw, 1).offsetFromAxesPlane), 0.1);
}

TEST(PrsContact, GroovedArcRollerIsASphereAndClearanceFollowsTheTooth)
{
    // The arc centred on the roller axis, revolved without a helix: a sphere of radius R.
    const Study study = example("recirculating");
    const ContactSet set = solveContacts(study);
    for (const Body body : {Body::Screw, Body::Nut})
        for (const int f : {-1, 1})
        {
            const auto& k = set.get(body, f).roller.curvature.k;
            EXPECT_NEAR(k[0], 1.0 / study.rollers.profileRadius, 1e-9);
            EXPECT_NEAR(k[1], 1.0 / study.rollers.profileRadius, 1e-9);
        }
    // Where the helices match, a roller tooth thinner by 2Δ opens each flank by Δ axially
    // (to first order: the tilted normals move the closest points by O(Δ²)).
    Json json = exampleJson("standard_published");
    const double before = solveContacts(parseStudy(json, "a")).nutRight.axialGap;
    json["rollers"]["tooth_thickness_mm"] = 0.99 - 2 * 0.004;
    const double after = solveContacts(parseStudy(json, "b")).nutRight.axialGap;
    EXPECT_NEAR(after - before, 0.004, 1e-7);
}

TEST(PrsHertz, SphereOnPlaneClosedForm)
{
    const double R = 4.5, E = 113186.8, F = 60.0;
    const HertzCoefficients c = hertzCoefficients(0.5 / R, 0.5 / R, E);
    const HertzContact h = hertzForForce(c, F);
    const double a = std::cbrt(3.0 * F * R / (4.0 * E));
    EXPECT_NEAR(h.a / a, 1.0, 1e-12);
    EXPECT_NEAR(h.b / a, 1.0, 1e-12);
    EXPECT_NEAR(h.approach / (a * a / R), 1.0, 1e-12);
    EXPECT_NEAR(h.p0 / (3.0 * F / (2.0 * kPi * a * a)), 1.0, 1e-12);
    EXPECT_NEAR(hertzForApproach(c, h.approach).force / F, 1.0, 1e-12);
}

TEST(PrsHertz, CrossedCylindersAndTheCurvatureSum)
{
    // Equal cylinders crossed at 90° touch like a sphere of their radius on a plane.
    const double R = 3.0, E = 100000.0, F = 25.0;
    const auto [A, B] = relativeCurvature(1.0 / R, 0.0, 1.0 / R, 0.0, kPi / 2);
    EXPECT_NEAR(A, 0.5 / R, 1e-15);
    EXPECT_NEAR(B, 0.5 / R, 1e-15);
    const HertzContact crossed = hertzForForce(hertzCoefficients(A, B, E), F);
    const double a = std::cbrt(3.0 * F * R / (4.0 * E));
    EXPECT_NEAR(crossed.a / a, 1.0, 1e-12);
    EXPECT_NEAR(crossed.approach / (a * a / R), 1.0, 1e-12);
    // Unequal cylinders at 90°: the planes of curvature are the ellipse's axes.
    const auto [A2, B2] = relativeCurvature(1.0 / 2.0, 0.0, 1.0 / 8.0, 0.0, kPi / 2);
    EXPECT_NEAR(A2, 0.5 / 8.0, 1e-15);
    EXPECT_NEAR(B2, 0.5 / 2.0, 1e-15);
    // Parallel cylinders make a line contact, which is refused.
    const auto [A3, B3] = relativeCurvature(1.0 / R, 0.0, 1.0 / R, 0.0, 0.0);
    EXPECT_NEAR(A3, 0.0, 1e-15);
    EXPECT_THROW(hertzCoefficients(A3, B3, E), std::runtime_error);
}

TEST(PrsHertz, CircularLimitOfTheEllipticSolution)
{
    const double R = 5.0, E = 113186.8, F = 40.0;
    const HertzContact circle = hertzForForce(hertzCoefficients(0.5 / R, 0.5 / R, E), F);
    for (const double epsilon : {1e-3, 1e-5, 1e-8})
    {
        const HertzCoefficients c = hertzCoefficients(0.5 / R, 0.5 / R * (1.0 + epsilon), E);
        const HertzContact h = hertzForForce(c, F);
        // The contact is first-order in ε: a, b, δ, p0 approach the circle's like ε.
        EXPECT_NEAR(h.a / circle.a, 1.0, 2 * epsilon);
        EXPECT_NEAR(h.b / circle.a, 1.0, 2 * epsilon);
        EXPECT_NEAR(h.approach / circle.approach, 1.0, 2 * epsilon);
        EXPECT_NEAR(h.p0 / circle.p0, 1.0, 2 * epsilon);
        EXPECT_LT(c.eccentricity, 10 * std::sqrt(epsilon));
    }
}

TEST(PrsHertz, EllipticContactSatisfiesTheBoussinesqIntegral)
{
    // The displacement of the surface under the Hertz pressure p0 √(1 − x²/a² − y²/b²),
    // u(P) = 1/(π E*) ∬ p / |Q − P| dQ, must be δ − A x² − B y² inside the ellipse.
    const double A = 0.03, B = 0.12, E = 113186.8, F = 80.0;
    const HertzContact h = hertzForForce(hertzCoefficients(A, B, E), F);
    auto displacement = [&](double px, double py) {
        // Polar coordinates about P remove the 1/r singularity; the inner integral runs to
        // the ellipse's edge with s = s_max (1 − t²), which smooths the square root there.
        constexpr int angles = 720;
        const double nodes[] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
                                0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
        const double weights[] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
                                  0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
        double total = 0;
        for (int k = 0; k < angles; ++k)
        {
            const double phi = 2.0 * kPi * (k + 0.5) / angles;
            const double cx = std::cos(phi) / h.a, cy = std::sin(phi) / h.b;
            const double x0 = px / h.a, y0 = py / h.b;
            // (x0 + s cx)² + (y0 + s cy)² = 1
            const double qa = cx * cx + cy * cy, qb = 2 * (x0 * cx + y0 * cy), qc = x0 * x0 + y0 * y0 - 1;
            const double smax = (-qb + std::sqrt(qb * qb - 4 * qa * qc)) / (2 * qa);
            double inner = 0;
            constexpr int panels = 16;
            for (int panel = 0; panel < panels; ++panel)
                for (int g = 0; g < 8; ++g)
                {
                    const double t = (panel + 0.5 * (nodes[g] + 1.0)) / panels;
                    const double s = smax * (1 - t * t);
                    const double x = x0 + s * cx, y = y0 + s * cy;
                    const double p = h.p0 * std::sqrt(std::max(0.0, 1 - x * x - y * y));
                    inner += weights[g] * 0.5 / panels * p * 2 * smax * t;
                }
            total += inner * 2.0 * kPi / angles;
        }
        return total / (kPi * E);
    };
    EXPECT_NEAR(displacement(0, 0) / h.approach, 1.0, 1e-6);
    const double x = 0.5 * h.a, y = 0.4 * h.b;
    EXPECT_NEAR(displacement(x, 0) / (h.approach - A * x * x), 1.0, 1e-6);
    EXPECT_NEAR(displacement(0, y) / (h.approach - B * y * y), 1.0, 1e-6);
}
