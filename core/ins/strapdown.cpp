#include "ins/strapdown.h"

#include "ins/earth.h"

#include <algorithm>
#include <cmath>

namespace verstak::ins {

namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& a)
{
    Eigen::Matrix3d m;
    m << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
    return m;
}

} // namespace

ImuIncrement incrementBetween(const ImuSample& a, const ImuSample& b)
{
    ImuIncrement inc;
    inc.dt = b.t - a.t;
    inc.dtheta = 0.5 * (a.gyro + b.gyro) * inc.dt;
    inc.dv = 0.5 * (a.accel + b.accel) * inc.dt;
    return inc;
}

Eigen::Vector3d NavState::euler() const
{
    const Eigen::Matrix3d c = C();
    return {std::atan2(c(2, 1), c(2, 2)), -std::asin(std::clamp(c(2, 0), -1.0, 1.0)), std::atan2(c(1, 0), c(0, 0))};
}

Eigen::Quaterniond quaternionFromEuler(double roll, double pitch, double yaw)
{
    return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                              Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                              Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
}

Eigen::Quaterniond rotationQuaternion(const Eigen::Vector3d& phi)
{
    const double angle = phi.norm();
    // sin(θ/2)/θ by its series near 0, so that tiny increments keep full precision.
    const double half = angle < 1e-4 ? 0.5 - angle * angle / 48.0 : std::sin(0.5 * angle) / angle;
    return Eigen::Quaterniond(std::cos(0.5 * angle), half * phi.x(), half * phi.y(), half * phi.z());
}

Eigen::Vector3d rotationVector(const Eigen::Quaterniond& q)
{
    Eigen::Quaterniond p = q.w() < 0.0 ? Eigen::Quaterniond(-q.w(), -q.x(), -q.y(), -q.z()) : q;
    const double s = p.vec().norm();
    if (s < 1e-12)
        return 2.0 * p.vec();
    return 2.0 * std::atan2(s, p.w()) / s * p.vec();
}

Eigen::Vector3d earthRateNed(double lat)
{
    return {kEarthRate * std::cos(lat), 0.0, -kEarthRate * std::sin(lat)};
}

Eigen::Vector3d transportRateNed(double lat, double h, const Eigen::Vector3d& v)
{
    const double re = transverseRadius(lat) + h, rn = meridianRadius(lat) + h;
    return {v.y() / re, -v.x() / rn, -v.y() * std::tan(lat) / re};
}

Eigen::Vector3d gravityNed(double lat, double h)
{
    return {0.0, 0.0, normalGravity(lat, h)};
}

Eigen::Vector3d bodyRotationVector(const Eigen::Vector3d& dthetaPrev, const Eigen::Vector3d& dtheta, bool coning)
{
    return coning ? Eigen::Vector3d(dtheta + dthetaPrev.cross(dtheta) / 12.0) : dtheta;
}

Eigen::Vector3d bodyVelocityIncrement(const ImuIncrement& prev, const ImuIncrement& now, bool sculling)
{
    if (!sculling)
        return now.dv;
    return now.dv + 0.5 * now.dtheta.cross(now.dv) + (prev.dtheta.cross(now.dv) + prev.dv.cross(now.dtheta)) / 12.0;
}

Strapdown::Strapdown(const NavState& initial, const StrapdownOptions& options) : s_(initial), options_(options)
{
}

void Strapdown::step(const ImuIncrement& increment)
{
    const double dt = increment.dt;
    // Without a previous interval the corrections use this one: Δθ × Δθ = 0.
    const ImuIncrement& prev = havePrevious_ ? previous_ : increment;
    const bool correct = options_.coningSculling && havePrevious_;

    const Eigen::Vector3d wie = earthRateNed(s_.lat);
    const Eigen::Vector3d wen = transportRateNed(s_.lat, s_.h, s_.v);
    const Eigen::Vector3d zeta = (wie + wen) * dt; // rotation of the n frame over the interval

    // Velocity: the specific-force increment rotated to n at the start of the interval,
    // with the half-interval rotation of n; Coriolis and gravity.
    const Eigen::Vector3d dvb = bodyVelocityIncrement(prev, increment, correct);
    const Eigen::Vector3d dvn = (Eigen::Matrix3d::Identity() - 0.5 * skew(zeta)) * (s_.C() * dvb);
    const Eigen::Vector3d vOld = s_.v;
    s_.v += dvn + (gravityNed(s_.lat, s_.h) - (2.0 * wie + wen).cross(vOld)) * dt;
    if (options_.holdHeight)
        s_.v.z() = 0.0;
    fn_ = dt > 0.0 ? Eigen::Vector3d(dvn / dt) : Eigen::Vector3d::Zero();

    // Attitude: body rotation on the right, the n-frame rotation on the left.
    const Eigen::Vector3d phi = bodyRotationVector(prev.dtheta, increment.dtheta, correct);
    s_.q = (rotationQuaternion(-zeta) * s_.q * rotationQuaternion(phi)).normalized();

    // Position by the trapezoid of the velocities.
    const Eigen::Vector3d vMean = 0.5 * (vOld + s_.v);
    if (!options_.holdHeight)
        s_.h -= vMean.z() * dt;
    const double hMid = s_.h + 0.5 * vMean.z() * dt;
    const double latOld = s_.lat;
    s_.lat += vMean.x() / (meridianRadius(latOld) + hMid) * dt;
    const double latMid = 0.5 * (latOld + s_.lat);
    s_.lon += vMean.y() / ((transverseRadius(latMid) + hMid) * std::cos(latMid)) * dt;
    s_.t += dt;
    previous_ = increment;
    havePrevious_ = true;
}

Eigen::Quaterniond alignAtRest(const Eigen::Vector3d& meanAccel, const Eigen::Vector3d& meanGyro,
                               HeadingSource heading, double givenHeading)
{
    // At rest f_b = C_bn (0, 0, −g) = (g sin θ, −g sin φ cos θ, −g cos φ cos θ).
    const double roll = std::atan2(-meanAccel.y(), -meanAccel.z());
    const double pitch = std::atan2(meanAccel.x(), std::hypot(meanAccel.y(), meanAccel.z()));
    double yaw = givenHeading;
    if (heading == HeadingSource::Gyrocompass)
    {
        // The rate in the levelled frame is C_z(ψ)ᵀ ω_ie = (Ω cos L cos ψ, −Ω cos L sin ψ, ·).
        const Eigen::Vector3d w = (Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                                   Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX())) * meanGyro;
        yaw = std::atan2(-w.y(), w.x());
    }
    return quaternionFromEuler(roll, pitch, yaw);
}

} // namespace verstak::ins
