// Loosely coupled GNSS/INS: the strapdown mechanisation of a recorded IMU log corrected
// by a 15-state error-state Kalman filter (position, velocity and attitude errors in NED,
// accelerometer and gyro biases in the body axes) whose measurement is INS − GNSS
// position and velocity. Closed loop, the estimated errors are fed back into the
// solution and the IMU corrections after every update (an extended KF); open loop, the
// INS runs free and the filter estimates its growing errors on the linear model. GNSS
// outages are cut out of the log; the GNSS fixes inside them are the reference.
#pragma once

#include "common/progress.h"
#include "ins/estimators.h"
#include "ins/logs.h"

#include <array>
#include <string>
#include <vector>

namespace verstak::ins {

enum class HeadingAlignment
{
    Gyrocompass,  ///< from the Earth rate (navigation-grade gyros only)
    Given,        ///< heading_deg of the study
    GnssVelocity  ///< the rotation that maps the free-inertial velocity onto the GNSS velocity once moving
};

struct AlignmentSpec
{
    double staticSeconds = 10.0;  ///< the log starts at rest for this long: levelling, gyro bias
    HeadingAlignment heading = HeadingAlignment::GnssVelocity;
    double givenHeading = 0.0;    ///< rad
    double fitSeconds = 5.0;      ///< GnssVelocity: seconds of motion the heading is fitted over
    double motionSpeed = 0.3;     ///< m/s of GNSS speed that counts as moving
};

struct LooseFilterSpec
{
    bool feedback = true;         ///< closed loop (NKF) or open loop (KF)
    bool adaptive = false;        ///< AKF/NAKF: innovation statistics adapt R or Q
    AdaptiveSpec adaptiveSpec{20, true};
    double accelNoise = 0.02;     ///< m/s/√s (velocity random walk)
    double gyroNoise = 0.002;     ///< rad/√s (angle random walk)
    double accelBiasSigma = 0.1;  ///< m/s², initial 1σ
    double gyroBiasSigma = 0.002; ///< rad/s, initial 1σ after the static estimate
    double accelBiasWalk = 1e-3;  ///< m/s²/√s
    double gyroBiasWalk = 1e-5;   ///< rad/s/√s
    double tiltSigma = 0.01;      ///< rad, initial 1σ of roll and pitch
    double headingSigma = 0.1;    ///< rad, initial 1σ of the heading
    double positionFloor = 0.1;   ///< m: R is the receiver's σ but at least this (lever arm, multipath)
    double velocityFloor = 0.05;  ///< m/s
};

struct Outage
{
    double start = 0.0, end = 0.0; ///< s after the first IMU sample used
};

struct OutageMetrics
{
    Outage outage;
    int epochs = 0;               ///< GNSS fixes inside, the reference
    double maxPosition = 0.0;     ///< m, horizontal
    double rmsPosition = 0.0;
    double endPosition = 0.0;     ///< m, at the last fix inside
    double maxVelocity = 0.0;     ///< m/s, horizontal
    double rmsVelocity = 0.0;
    // At each reference fix inside the outage.
    std::vector<double> time;                      ///< s after the start of the run
    std::vector<double> positionError, velocityError; ///< horizontal, m and m/s
    std::vector<std::array<double, 2>> track;      ///< the free-inertial solution, north and east from the first fix, m
};

/// The solution every `decimation` IMU steps and the filter's view of it.
struct LooseRecord
{
    std::vector<double> t;                        ///< s after the start
    std::vector<std::array<double, 3>> position;  ///< north, east, down from the first fix, m
    std::vector<std::array<double, 3>> velocity;  ///< NED, m/s
    std::vector<std::array<double, 3>> attitude;  ///< roll, pitch, heading, rad
    std::vector<std::array<double, 3>> sigma;     ///< 1σ north, east position (m), heading (rad)
    std::vector<std::array<double, 6>> bias;      ///< accel x y z (m/s²), gyro x y z (rad/s) estimates
    // At every GNSS update.
    std::vector<double> updateTime;
    std::vector<std::array<double, 6>> innovation; ///< INS − GNSS − H x⁻: position NED (m), velocity NED (m/s)
    std::vector<std::array<double, 6>> innovationSigma; ///< sqrt of diag S
    std::vector<double> nis;
    std::vector<double> divergenceEvents;
};

struct LooseCost
{
    double mechanisationNs = 0.0; ///< per IMU step
    double predictionNs = 0.0;    ///< covariance propagation per IMU step
    double updateNs = 0.0;        ///< per GNSS update
    long steps = 0, updates = 0;
};

struct LooseRun
{
    double startTime = 0.0;       ///< the first IMU sample used (GPST s); the series count from it
    double initialHeading = 0.0;  ///< rad, from the alignment
    LooseRecord record;
    std::vector<OutageMetrics> outages;
    /// Horizontal distance of the solution from each GNSS fix outside the outages, m.
    double maxAidedDistance = 0.0;
    double rmsAidedDistance = 0.0;
    LooseCost cost;
};

/// The first IMU sample used is the first one at or after the first GNSS fix.
LooseRun runLoose(const ImuLog& imu, const GnssLog& gnss, const AlignmentSpec& alignment,
                  const LooseFilterSpec& filter, const std::vector<Outage>& outages, double recordRate,
                  Progress* progress = nullptr, double progressStart = 0.0, double progressSpan = 1.0);

/// The heading ψ that rotates the horizontal velocities `ins` onto `gnss` best in least
/// squares: atan2(Σ a × b, Σ a · b) (closed form of the 2-D Procrustes problem).
double fitHeading(const std::vector<Eigen::Vector2d>& ins, const std::vector<Eigen::Vector2d>& gnss);

} // namespace verstak::ins
