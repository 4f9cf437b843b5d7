// Initial contact points of the mating thread surfaces (the article's first capability).
//
// Each pair (screw–roller, nut–roller) is two helicoids with their profiles in the axial
// section (geometry.h). For the nominal geometry the solver finds the points P1 on the
// part's flank and P2 on the roller's flank where the normals are collinear and the
// connecting vector lies along them — the stationary point of the distance, i.e. the
// closest approach (or the deepest interference). Unknowns (ρ1, θ1, ρ2, θ2); residuals
// the tangential components of P2 − P1 and of the roller's normal in the part's tangent
// plane; solved by Eigen's Levenberg–Marquardt (unsupported/NonLinearOptimization) from
// the pitch points in the plane of the axes. The thread turns of one roller repeat the
// point every pitch along x; the rollers repeat it turned by 2π/n.
#pragma once

#include "prs/geometry.h"

#include <string>

namespace verstak::prs {

struct SurfacePoint
{
    double rho = 0, theta = 0;    ///< parameters on the part's own helicoid
    Vec3 point = Vec3::Zero();
    Vec3 normal = Vec3::Zero();   ///< out of the part's material
    Flank::Curvature curvature;
};

struct ContactPoint
{
    Body partBody = Body::Screw;
    int rollerFacing = 1;
    SurfacePoint part, roller;
    Vec3 normal = Vec3::Zero();   ///< common normal, from the part into the roller
    double normalGap = 0;         ///< signed clearance along the normal, mm (< 0: interference)
    double axialGap = 0;          ///< the same clearance measured along x, mm
    double axialNormal = 0;       ///< |n_x|: axial share of a normal force
    double contactAngle = 0;      ///< rad, normal from the x axis in the axial plane through the point
    double helixTilt = 0;         ///< rad, normal out of that axial plane
    double offsetFromAxesPlane = 0; ///< z of the midpoint, mm
    double angleAboutScrewAxis = 0; ///< rad, atan2(z, y) of the midpoint
    double angleAboutRollerAxis = 0; ///< rad, from the roller's line of centres
    double radiusOnScrewAxis = 0;   ///< mm, distance of the midpoint from the screw axis
    double A = 0, B = 0;          ///< half the principal relative curvatures, 1/mm
    Vec3 majorAxis = Vec3::UnitX(); ///< direction of the contact ellipse's major axis
    int evaluations = 0;
    double residual = 0;          ///< largest residual at the solution (mm)
    bool onFlank = true;          ///< both points lie between root and crest of their flanks
};

/// Solve the contact of one pair; throws NumericError if the solver does not converge.
ContactPoint solveContact(const FlankPair& pair);

/// The four nominal contacts of roller 0: screw–roller and nut–roller, roller flank
/// facing −x (left) and +x (right).
struct ContactSet
{
    ContactPoint screwLeft, screwRight, nutLeft, nutRight;
    const ContactPoint& get(Body part, int rollerFacing) const;
};
ContactSet solveContacts(const Study& study);

std::string flankName(int rollerFacing); ///< "left" / "right" (the roller's flank)

} // namespace verstak::prs
