// Strapdown mechanisation in the local-level north–east–down frame: attitude, velocity
// and position from the IMU's angle and velocity increments, with the Earth rate, the
// transport rate, normal gravity (earth.h) and the two-sample coning and sculling
// corrections (each increment with the one before it). Initial alignment at rest:
// levelling from the mean specific force, heading by gyrocompassing from the mean angular
// rate or given. The frames: n = NED at the current position, b = the IMU body axes.
#pragma once

#include <Eigen/Dense>
#include <Eigen/Geometry>

namespace verstak::ins {

/// One IMU sample: the angular rate and the specific force in the body axes.
struct ImuSample
{
    double t = 0.0;                                 ///< s
    Eigen::Vector3d gyro = Eigen::Vector3d::Zero();  ///< rad/s
    Eigen::Vector3d accel = Eigen::Vector3d::Zero(); ///< m/s², specific force
};

/// Angle and velocity increments over one interval (t − dt, t].
struct ImuIncrement
{
    double dt = 0.0;
    Eigen::Vector3d dtheta = Eigen::Vector3d::Zero(); ///< rad
    Eigen::Vector3d dv = Eigen::Vector3d::Zero();     ///< m/s
};

/// The increments between two rate samples (trapezoid: the rates are samples, not means).
ImuIncrement incrementBetween(const ImuSample& a, const ImuSample& b);

struct NavState
{
    double t = 0.0;
    double lat = 0.0, lon = 0.0, h = 0.0;          ///< rad, rad, m above the ellipsoid
    Eigen::Vector3d v = Eigen::Vector3d::Zero();   ///< NED, m/s
    Eigen::Quaterniond q = Eigen::Quaterniond::Identity(); ///< body → NED (C_nb)
    Eigen::Matrix3d C() const { return q.toRotationMatrix(); }
    /// Roll, pitch, yaw (rad), the ZYX Euler angles of C_nb.
    Eigen::Vector3d euler() const;
};

Eigen::Quaterniond quaternionFromEuler(double roll, double pitch, double yaw);
/// The rotation by the rotation vector φ (|φ| = angle, φ/|φ| = axis).
Eigen::Quaterniond rotationQuaternion(const Eigen::Vector3d& phi);
/// The rotation vector of q (inverse of rotationQuaternion).
Eigen::Vector3d rotationVector(const Eigen::Quaterniond& q);

/// Earth rate ω_ie in NED at latitude lat.
Eigen::Vector3d earthRateNed(double lat);
/// Transport rate ω_en in NED: the rotation of the local-level frame moving over the ellipsoid.
Eigen::Vector3d transportRateNed(double lat, double h, const Eigen::Vector3d& v);
/// Normal gravity as a NED vector (0, 0, γ(lat, h)).
Eigen::Vector3d gravityNed(double lat, double h);

/// The body rotation vector over an interval: the angle increment plus the two-sample
/// coning correction (1/12) Δθ_prev × Δθ (Savage's form with the previous interval).
Eigen::Vector3d bodyRotationVector(const Eigen::Vector3d& dthetaPrev, const Eigen::Vector3d& dtheta, bool coning);
/// The velocity increment in the body frame at the start of the interval: Δv plus the
/// rotation compensation ½ Δθ × Δv and the sculling correction (1/12)(Δθ_prev × Δv + Δv_prev × Δθ).
Eigen::Vector3d bodyVelocityIncrement(const ImuIncrement& prev, const ImuIncrement& now, bool sculling);

struct StrapdownOptions
{
    bool coningSculling = true;
    bool holdHeight = false;   ///< keep h and v_D (the vertical channel aided by a known height)
};

class Strapdown
{
public:
    explicit Strapdown(const NavState& initial, const StrapdownOptions& options = {});

    /// Advance over one interval (t, t + dt] with its increments.
    void step(const ImuIncrement& increment);

    const NavState& state() const { return s_; }
    /// For the feedback of an estimated error (the filter corrects the solution).
    NavState& state() { return s_; }
    /// The specific force of the last interval in NED, m/s² (the error model needs it).
    const Eigen::Vector3d& specificForceNed() const { return fn_; }
    /// Restart the coning/sculling memory (after a gap in the increments).
    void forgetPrevious() { havePrevious_ = false; }

private:
    NavState s_;
    StrapdownOptions options_;
    ImuIncrement previous_;
    bool havePrevious_ = false;
    Eigen::Vector3d fn_ = Eigen::Vector3d::Zero();
};

enum class HeadingSource
{
    Gyrocompass, ///< from the horizontal Earth rate (needs a gyro well below 15 °/h · cos φ)
    Given
};

/// Alignment at rest from the mean specific force and angular rate over the static
/// interval: roll and pitch by levelling, the heading by gyrocompassing or given.
Eigen::Quaterniond alignAtRest(const Eigen::Vector3d& meanAccel, const Eigen::Vector3d& meanGyro,
                               HeadingSource heading, double givenHeading = 0.0);

} // namespace verstak::ins
