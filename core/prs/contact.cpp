#include "prs/contact.h"

#include "common/error.h"
#include "common/output.h"

#include <unsupported/Eigen/NonLinearOptimization>
#include <unsupported/Eigen/NumericalDiff>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace verstak::prs {

namespace {

constexpr double kPi = std::numbers::pi;

/// Residuals of the contact conditions for (ρ1, θ1, ρ2, θ2); all four in mm.
struct ContactResiduals
{
    using Scalar = double;
    enum
    {
        InputsAtCompileTime = Eigen::Dynamic,
        ValuesAtCompileTime = Eigen::Dynamic
    };
    using InputType = Eigen::VectorXd;
    using ValueType = Eigen::VectorXd;
    using JacobianType = Eigen::MatrixXd;

    const FlankPair* pair = nullptr;
    double lengthScale = 1.0;
    int* evaluations = nullptr; // shared: NumericalDiff works on a copy

    int inputs() const { return 4; }
    int values() const { return 4; }

    int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& f) const
    {
        ++*evaluations;
        const Flank& a = pair->part;
        const Flank& b = pair->roller;
        const Vec3 pa = a.point(x(0), x(1)), pb = b.point(x(2), x(3));
        const Vec3 na = a.normal(x(0), x(1)), nb = b.normal(x(2), x(3));
        const Vec3 e1 = a.dRho(x(0), x(1)).normalized();
        const Vec3 e2 = na.cross(e1);
        const Vec3 d = pb - pa;
        f.resize(4);
        f << d.dot(e1), d.dot(e2), lengthScale * nb.dot(e1), lengthScale * nb.dot(e2);
        return 0;
    }
};

double wrapAngle(double angle)
{
    return std::remainder(angle, 2.0 * kPi);
}

SurfacePoint surfacePoint(const Flank& flank, double rho, double theta)
{
    return {rho, theta, flank.point(rho, theta), flank.normal(rho, theta), flank.curvature(rho, theta)};
}

Eigen::Matrix3d curvatureTensor(const Flank::Curvature& c)
{
    Eigen::Matrix3d t = Eigen::Matrix3d::Zero();
    for (std::size_t i = 0; i < 2; ++i)
        t += c.k[i] * c.direction[i] * c.direction[i].transpose();
    return t;
}

bool within(double rho, const ToothProfile& profile)
{
    const double slack = 1e-9;
    return rho >= profile.innerRadius() - slack && rho <= profile.outerRadius() + slack;
}

} // namespace

ContactPoint solveContact(const FlankPair& pair)
{
    int evaluations = 0;
    ContactResiduals residuals;
    residuals.pair = &pair;
    residuals.evaluations = &evaluations;
    residuals.lengthScale = pair.roller.profile.pitchRadius();
    const double rollerSide = pair.partBody == Body::Screw ? kPi : 0.0;
    Eigen::VectorXd x(4);
    x << pair.part.profile.pitchRadius(), 0.0, pair.roller.profile.pitchRadius(), rollerSide;

    Eigen::NumericalDiff<ContactResiduals, Eigen::Central> differentiated(residuals);
    Eigen::LevenbergMarquardt<Eigen::NumericalDiff<ContactResiduals, Eigen::Central>> solver(differentiated);
    solver.parameters.xtol = 1e-15;
    solver.parameters.ftol = 1e-15;
    solver.parameters.maxfev = 4000;
    solver.minimize(x);

    Eigen::VectorXd f(4);
    residuals(x, f);
    ContactPoint c;
    c.partBody = pair.partBody;
    c.rollerFacing = pair.rollerFacing;
    c.evaluations = evaluations;
    c.residual = f.cwiseAbs().maxCoeff();
    if (!(c.residual < 1e-10) || !x.allFinite())
        throw NumericError("contact point " + bodyName(pair.partBody) + "–roller (" + flankName(pair.rollerFacing) +
                           " flank): Levenberg–Marquardt did not converge (residual " + formatNumber(c.residual) +
                           " mm after " + std::to_string(c.evaluations) + " evaluations)");
    c.part = surfacePoint(pair.part, x(0), x(1));
    c.roller = surfacePoint(pair.roller, x(2), x(3));
    c.normal = c.part.normal;
    c.normalGap = (c.roller.point - c.part.point).dot(c.normal);
    c.axialNormal = std::abs(c.normal.x());
    c.axialGap = c.normalGap / c.axialNormal;
    c.onFlank = within(x(0), pair.part.profile) && within(x(2), pair.roller.profile);

    const Vec3 mid = 0.5 * (c.part.point + c.roller.point);
    c.offsetFromAxesPlane = mid.z();
    c.angleAboutScrewAxis = std::atan2(mid.z(), mid.y());
    c.radiusOnScrewAxis = std::hypot(mid.y(), mid.z());
    c.angleAboutRollerAxis = wrapAngle(x(3) - rollerSide);
    // Normal split into the axial plane through the point and out of it.
    const Vec3 radial = Vec3(0.0, mid.y(), mid.z()).normalized();
    const Vec3 tangential = Vec3::UnitX().cross(radial);
    c.contactAngle = std::atan2(std::abs(c.normal.dot(radial)), c.axialNormal);
    c.helixTilt = std::asin(std::clamp(c.normal.dot(tangential), -1.0, 1.0));

    // Relative curvature: the sum of both surfaces' curvature tensors (convex positive)
    // restricted to the common tangent plane; its eigenvalues are 2A ≤ 2B.
    const Eigen::Matrix3d sum = curvatureTensor(c.part.curvature) + curvatureTensor(c.roller.curvature);
    const Vec3 e1 = pair.part.dRho(x(0), x(1)).normalized();
    const Vec3 e2 = c.normal.cross(e1);
    Eigen::Matrix<double, 3, 2> basis;
    basis << e1, e2;
    const Eigen::Matrix2d plane = basis.transpose() * sum * basis;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(0.5 * (plane + plane.transpose()));
    c.A = 0.5 * eigen.eigenvalues()(0);
    c.B = 0.5 * eigen.eigenvalues()(1);
    c.majorAxis = (basis * eigen.eigenvectors().col(0)).normalized();
    return c;
}

const ContactPoint& ContactSet::get(Body part, int rollerFacing) const
{
    if (part == Body::Screw)
        return rollerFacing > 0 ? screwRight : screwLeft;
    return rollerFacing > 0 ? nutRight : nutLeft;
}

ContactSet solveContacts(const Study& study)
{
    return {solveContact(makeFlankPair(study, Body::Screw, -1)), solveContact(makeFlankPair(study, Body::Screw, 1)),
            solveContact(makeFlankPair(study, Body::Nut, -1)), solveContact(makeFlankPair(study, Body::Nut, 1))};
}

std::string flankName(int rollerFacing)
{
    return rollerFacing > 0 ? "right" : "left";
}

} // namespace verstak::prs
