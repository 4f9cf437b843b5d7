#include "prs/geometry.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace verstak::prs {

namespace {

constexpr double kPi = std::numbers::pi;

double wrapToHalfPitch(double zeta, double pitch)
{
    return zeta - pitch * std::round(zeta / pitch);
}

} // namespace

std::string typeId(PrsType type)
{
    switch (type)
    {
    case PrsType::Standard: return "standard";
    case PrsType::Inverted: return "inverted";
    case PrsType::Recirculating: return "recirculating";
    case PrsType::Differential: return "differential";
    }
    return "standard";
}

std::string bodyName(Body body)
{
    switch (body)
    {
    case Body::Screw: return "screw";
    case Body::Roller: return "roller";
    case Body::Nut: return "nut";
    }
    return "screw";
}

double lead(const Part& part, double pitch)
{
    return static_cast<double>(part.hand * part.starts) * pitch;
}

double leadAngle(const Part& part, double pitch)
{
    return std::atan(std::abs(lead(part, pitch)) / (kPi * part.pitchDiameter));
}

double centreDistance(const Study& study)
{
    return 0.5 * (study.screw.pitchDiameter + study.rollers.pitchDiameter);
}

int engagedTurns(const Study& study)
{
    return static_cast<int>(std::floor(study.engagedLength / study.pitch + 1e-9)) + 1;
}

double kinematicLead(const Study& study)
{
    const double dv = study.screw.pitchDiameter, dg = study.nut.pitchDiameter;
    return (lead(study.nut, study.pitch) * dv + lead(study.screw, study.pitch) * dg) / (dv + dg);
}

ToothProfile::ToothProfile(const Study& study, Body body) : body_(body), pitch_(study.pitch)
{
    const Part& part = body == Body::Screw ? study.screw : body == Body::Nut ? study.nut : study.rollers;
    pitchRadius_ = 0.5 * part.pitchDiameter;
    halfAtPitch_ = 0.5 * part.toothThickness;
    tanAlpha_ = std::tan(study.halfAngle);
    if (body == Body::Nut)
    {
        inner_ = 0.5 * part.crestDiameter;
        outer_ = 0.5 * part.rootDiameter;
    }
    else
    {
        inner_ = 0.5 * part.rootDiameter;
        outer_ = 0.5 * part.crestDiameter;
    }
    if (body == Body::Roller && study.rollers.flank == FlankShape::Arc)
    {
        // The arc passes through the pitch point (t = T/2 at ρ = r) with the slope of the
        // straight flank there; its centre lies on the inner side of the flank.
        arc_ = true;
        arcRadius_ = study.rollers.profileRadius;
        arcCentreX_ = halfAtPitch_ - arcRadius_ * std::cos(study.halfAngle);
        arcCentreRho_ = pitchRadius_ - arcRadius_ * std::sin(study.halfAngle);
    }
}

double ToothProfile::halfThickness(double rho) const
{
    if (arc_)
    {
        const double u = rho - arcCentreRho_;
        return arcCentreX_ + std::sqrt(std::max(0.0, arcRadius_ * arcRadius_ - u * u));
    }
    const double sign = body_ == Body::Nut ? 1.0 : -1.0;
    return halfAtPitch_ + sign * (rho - pitchRadius_) * tanAlpha_;
}

double ToothProfile::slope(double rho) const
{
    if (arc_)
    {
        const double u = rho - arcCentreRho_;
        return -u / std::sqrt(std::max(1e-300, arcRadius_ * arcRadius_ - u * u));
    }
    return body_ == Body::Nut ? tanAlpha_ : -tanAlpha_;
}

double ToothProfile::curvature(double rho) const
{
    if (!arc_)
        return 0.0;
    const double u = rho - arcCentreRho_;
    const double w = std::max(1e-300, arcRadius_ * arcRadius_ - u * u);
    return -arcRadius_ * arcRadius_ / (w * std::sqrt(w));
}

double ToothProfile::surfaceRadius(double zeta) const
{
    const double z = std::abs(wrapToHalfPitch(zeta, pitch_));
    if (body_ == Body::Nut)
    {
        // Internal tooth: material outside the surface, the tooth widening outwards.
        if (z <= halfThickness(inner_))
            return inner_;
        if (z >= halfThickness(outer_))
            return outer_;
        return pitchRadius_ + (z - halfAtPitch_) / tanAlpha_;
    }
    if (z <= halfThickness(outer_))
        return outer_;
    if (z >= halfThickness(inner_))
        return inner_;
    if (arc_)
    {
        const double dx = z - arcCentreX_;
        return arcCentreRho_ + std::sqrt(std::max(0.0, arcRadius_ * arcRadius_ - dx * dx));
    }
    return pitchRadius_ + (halfAtPitch_ - z) / tanAlpha_;
}

double Flank::x(double rho, double theta) const
{
    return toothCentre + facing * profile.halfThickness(rho) + h * theta;
}

Vec3 Flank::point(double rho, double theta) const
{
    return {x(rho, theta), axisY + rho * std::cos(theta), rho * std::sin(theta)};
}

Vec3 Flank::dRho(double rho, double theta) const
{
    return {facing * profile.slope(rho), std::cos(theta), std::sin(theta)};
}

Vec3 Flank::dTheta(double rho, double theta) const
{
    return {h, -rho * std::sin(theta), rho * std::cos(theta)};
}

Vec3 Flank::normal(double rho, double theta) const
{
    Vec3 n = dRho(rho, theta).cross(dTheta(rho, theta)).normalized();
    if (n.x() * facing < 0)
        n = -n;
    return n;
}

Flank::Curvature Flank::curvature(double rho, double theta) const
{
    const Vec3 pr = dRho(rho, theta), pt = dTheta(rho, theta);
    const Vec3 prr{facing * profile.curvature(rho), 0.0, 0.0};
    const Vec3 prt{0.0, -std::sin(theta), std::cos(theta)};
    const Vec3 ptt{0.0, -rho * std::cos(theta), -rho * std::sin(theta)};
    const Vec3 n = normal(rho, theta);
    Eigen::Matrix2d first, second;
    first << pr.dot(pr), pr.dot(pt), pr.dot(pt), pt.dot(pt);
    // With the outward normal a convex surface bends away from it: II is negative there,
    // so the convex-positive curvatures are the eigenvalues of −II against I.
    second << -prr.dot(n), -prt.dot(n), -prt.dot(n), -ptt.dot(n);
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> solver(second, first);
    Curvature c;
    for (int i = 0; i < 2; ++i)
    {
        c.k[static_cast<std::size_t>(i)] = solver.eigenvalues()(i);
        const Eigen::Vector2d v = solver.eigenvectors().col(i);
        c.direction[static_cast<std::size_t>(i)] = (v(0) * pr + v(1) * pt).normalized();
    }
    return c;
}

FlankPair makeFlankPair(const Study& study, Body partBody, int rollerFacing)
{
    const double p = study.pitch;
    const double hRoller = lead(study.rollers, p) / (2.0 * kPi);
    // Roller 0 faces the screw at θ = π and the nut at θ = 0; its tooth is centred at
    // x = p/2 where it faces the screw, in the middle of the screw's thread groove.
    Flank roller{ToothProfile(study, Body::Roller), centreDistance(study), hRoller, p / 2 - hRoller * kPi,
                 rollerFacing};
    const Part& part = partBody == Body::Screw ? study.screw : study.nut;
    // The part's tooth stands next to the roller's on the side the roller flank faces,
    // half a pitch from the roller tooth's centre line, and faces back at it.
    const double rollerCentreHere = partBody == Body::Screw ? p / 2 : roller.toothCentre;
    Flank mate{ToothProfile(study, partBody), 0.0, lead(part, p) / (2.0 * kPi), rollerCentreHere + rollerFacing * p / 2,
               -rollerFacing};
    return {mate, roller, partBody, rollerFacing};
}

} // namespace verstak::prs
