// INS error models of the article: one horizontal channel and the 8-state platform model,
// linear (continuous F, noise intensity Qc, measurement H) and nonlinear (the exact
// rotation of the specific force by the platform misalignment), both in the local-level
// east–north–up frame. The models are small fixed-size Eigen types: the filters run them
// at 100 Hz and their cost per step is one of the results.
#pragma once

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <string>

namespace verstak::ins {

/// Sensor errors of an IMU grade. In a simulation these are the true errors; in a filter
/// they are what the filter designer assumes (and may be deliberately wrong).
struct SensorGrade
{
    double accelBias = 0.0;    ///< m/s²: simulation: the true constant bias; filter: its 1σ
    double accelNoise = 0.0;   ///< m/s/√s, velocity random walk (white accelerometer noise)
    double gyroBias = 0.0;     ///< rad/s: simulation: the true constant drift; filter: its 1σ
    double gyroNoise = 0.0;    ///< rad/√s, angle random walk (white gyro noise)
    double markovSigma = 0.0;  ///< rad/s, Λ: σ of the first-order Markov drift
    double markovTau = 3600.0; ///< s, its correlation time 1/μ
    double mu() const { return 1.0 / markovTau; }
};

/// What the error dynamics depend on along the trajectory.
struct ModelContext
{
    double g = 9.80665;        ///< m/s²
    double R = 6371000.0;      ///< m
    double aE = 0.0, aN = 0.0; ///< horizontal accelerations of the vehicle, m/s²
    double tanLat = 0.0;
    bool operator==(const ModelContext&) const = default;
};

/// 3×3 rotation exp(−[φ×]) applied to f, for any scalar type (Eigen AutoDiff gives the
/// Jacobian). Rodrigues' formula; its coefficients by series near φ = 0.
template <class S>
Eigen::Matrix<S, 3, 1> rotateBy(const Eigen::Matrix<S, 3, 1>& phi, const Eigen::Matrix<S, 3, 1>& f)
{
    using std::cos;
    using std::sin;
    using std::sqrt;
    const S s = phi.squaredNorm();
    S a, b; // sin θ / θ, (1 − cos θ) / θ²
    if (s < S(1e-8))
    {
        a = S(1.0) - s / S(6.0) + s * s / S(120.0);
        b = S(0.5) - s / S(24.0) + s * s / S(720.0);
    }
    else
    {
        const S theta = sqrt(s);
        a = sin(theta) / theta;
        b = (S(1.0) - cos(theta)) / s;
    }
    // exp(−K) f = f − a K f + b K² f with K = [φ×].
    const Eigen::Matrix<S, 3, 1> kf = phi.cross(f);
    const Eigen::Matrix<S, 3, 1> kkf = phi.cross(kf);
    return f - a * kf + b * kkf;
}

/// One horizontal channel (east): x = [δV, Φ, ε, B] — velocity error (m/s), platform tilt
/// about north (rad), gyro drift (rad/s, first-order Markov), accelerometer bias (m/s²,
/// a random constant).
///   dδV/dt = −g Φ + B (+ accelerometer noise)      dΦ/dt = δV/R + ε (+ gyro noise)
///   dε/dt = −μ ε + sqrt(2μ) Λ w                      dB/dt = 0
/// The measurement is the velocity error (INS minus GNSS velocity).
struct ChannelModel
{
    static constexpr int N = 4;
    static constexpr int M = 1;
    using State = Eigen::Matrix<double, N, 1>;
    using Matrix = Eigen::Matrix<double, N, N>;
    using HMatrix = Eigen::Matrix<double, M, N>;

    SensorGrade grade;

    Matrix F(const ModelContext& c) const;
    Matrix Qc() const;  ///< white-noise intensity G Qc Gᵀ
    HMatrix H() const;
    /// Nonlinear error dynamics: the tilt rotates the specific force (a, g) exactly,
    /// dδV/dt = a (cos Φ − 1) − g sin Φ + B.
    template <class S>
    Eigen::Matrix<S, N, 1> rates(const Eigen::Matrix<S, N, 1>& x, const ModelContext& c) const
    {
        using std::cos;
        using std::sin;
        Eigen::Matrix<S, N, 1> d;
        d(0) = S(c.aE) * (cos(x(1)) - S(1.0)) - S(c.g) * sin(x(1)) + x(3);
        d(1) = x(0) / S(c.R) + x(2);
        d(2) = -S(grade.mu()) * x(2);
        d(3) = S(0.0);
        return d;
    }
    /// Where the constant true sensor errors enter (simulation only): the gyro drift.
    State forcing(const SensorGrade& truth) const;
    State initialSigma(double velocity, double tilt) const; ///< 1σ of the initial errors
    static std::array<std::string, N> stateIds() { return {"dV", "tilt", "drift", "accel_bias"}; }
    static std::array<std::string, N> stateUnits() { return {"m/s", "rad", "rad/s", "m/s²"}; }
};

/// The article's 8-state platform model (11): x = [δV_E, δV_N, Φ_E, Φ_N, Φ_H, ε_E, ε_N, ε_H];
/// the accelerometer biases B_E, B_N drive it as noise, as in the article's w_k.
///   dδV_E/dt = −g Φ_N + a_N Φ_H + B_E        dΦ_E/dt = −δV_N / R + ε_E
///   dδV_N/dt =  g Φ_E − a_E Φ_H + B_N        dΦ_N/dt =  δV_E / R + ε_N
///   dΦ_H/dt = δV_E tan φ / R + ε_H           dε/dt = −μ ε + sqrt(2μ) Λ w
/// The measurement is [δV_E, δV_N].
struct PlatformModel
{
    static constexpr int N = 8;
    static constexpr int M = 2;
    using State = Eigen::Matrix<double, N, 1>;
    using Matrix = Eigen::Matrix<double, N, N>;
    using HMatrix = Eigen::Matrix<double, M, N>;

    SensorGrade grade;

    Matrix F(const ModelContext& c) const;
    Matrix Qc() const;
    HMatrix H() const;
    /// Nonlinear: dδV_h/dt = [(exp(−[Φ×]) − I) f]_EN with f = (a_E, a_N, g), the exact
    /// rotation of the specific force by the misalignment Φ (large azimuth errors).
    template <class S>
    Eigen::Matrix<S, N, 1> rates(const Eigen::Matrix<S, N, 1>& x, const ModelContext& c) const
    {
        const Eigen::Matrix<S, 3, 1> phi(x(2), x(3), x(4));
        const Eigen::Matrix<S, 3, 1> f(S(c.aE), S(c.aN), S(c.g));
        const Eigen::Matrix<S, 3, 1> df = rotateBy(phi, f) - f;
        Eigen::Matrix<S, N, 1> d;
        d(0) = df(0);
        d(1) = df(1);
        d(2) = -x(1) / S(c.R) + x(5);
        d(3) = x(0) / S(c.R) + x(6);
        d(4) = x(0) * S(c.tanLat) / S(c.R) + x(7);
        d.template tail<3>() = -S(grade.mu()) * x.template tail<3>();
        return d;
    }
    /// The constant true accelerometer biases and gyro drifts (simulation only).
    State forcing(const SensorGrade& truth) const;
    State initialSigma(double velocity, double tilt, double azimuth) const;
    static std::array<std::string, N> stateIds()
    {
        return {"dVE", "dVN", "tiltE", "tiltN", "azimuth", "driftE", "driftN", "driftH"};
    }
    static std::array<std::string, N> stateUnits()
    {
        return {"m/s", "m/s", "rad", "rad", "rad", "rad/s", "rad/s", "rad/s"};
    }
};

} // namespace verstak::ins
