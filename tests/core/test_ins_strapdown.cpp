// The strapdown mechanisation against closed forms: a static IMU measures the Earth rate
// and normal gravity (the WGS-84 table value) and is aligned by levelling and
// gyrocompassing, with the gyrocompass heading error ε_E / (Ω cos L); free inertial it
// stays put with perfect sensors, an accelerometer bias drives the Schuler oscillation
// B/ω_s² (1 − cos ω_s t), a vertical one the unstable vertical channel
// b/k (cosh √k t − 1), and levelling absorbs a horizontal bias. Coning: the drift of the
// uncorrected attitude update and the residual of the two-sample correction against
// their closed forms; sculling: the rectified velocity B·J1(A).
#include "ins/earth.h"
#include "ins/strapdown.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace verstak::ins;

namespace {

constexpr double kPi = std::numbers::pi;

/// What a perfect IMU at rest on the rotating Earth measures, plus sensor biases.
ImuSample staticImu(double lat, double h, const Eigen::Quaterniond& qnb, const Eigen::Vector3d& accelBias = {0, 0, 0},
                    const Eigen::Vector3d& gyroBias = {0, 0, 0})
{
    const Eigen::Matrix3d Cbn = qnb.toRotationMatrix().transpose();
    ImuSample s;
    s.gyro = Cbn * earthRateNed(lat) + gyroBias;
    s.accel = Cbn * Eigen::Vector3d(0.0, 0.0, -normalGravity(lat, h)) + accelBias;
    return s;
}

NavState restingAt(double lat, double h, const Eigen::Quaterniond& q)
{
    NavState s;
    s.lat = lat;
    s.lon = 0.3;
    s.h = h;
    s.q = q;
    return s;
}

/// Free-inertial run at rest for `duration` s in steps of dt; calls `probe(t, state)` every `every` steps.
template <class Probe>
void runAtRest(Strapdown& ins, const ImuSample& imu, double duration, double dt, int every, Probe probe)
{
    ImuIncrement inc;
    inc.dt = dt;
    inc.dtheta = imu.gyro * dt;
    inc.dv = imu.accel * dt;
    const long steps = std::lround(duration / dt);
    for (long k = 1; k <= steps; ++k)
    {
        ins.step(inc);
        if (k % every == 0)
            probe(static_cast<double>(k) * dt, ins.state());
    }
}

double northMetres(const NavState& s, const NavState& start)
{
    return (s.lat - start.lat) * (meridianRadius(start.lat) + start.h);
}

double eastMetres(const NavState& s, const NavState& start)
{
    return (s.lon - start.lon) * (transverseRadius(start.lat) + start.h) * std::cos(start.lat);
}

} // namespace

TEST(InsStrapdown, NormalGravityMatchesTheWgs84Values)
{
    // NIMA TR8350.2: γ_e = 9.7803253359 and γ_p = 9.8321849378 m/s² (the formula has γ_e and k only).
    EXPECT_NEAR(normalGravity(0.0), 9.7803253359, 1e-10);
    EXPECT_NEAR(normalGravity(90.0 * kDegree), 9.8321849378, 1e-9);
    // The free-air gradient: 3.086e-6 s⁻² per metre.
    EXPECT_NEAR(normalGravity(0.7, 1000.0) - normalGravity(0.7), -3.086e-3, 1e-12);
}

TEST(InsStrapdown, StaticImuMeasuresEarthRateAndGravityAndAligns)
{
    const double lat = 55.75 * kDegree, h = 150.0;
    const Eigen::Quaterniond q = quaternionFromEuler(2.0 * kDegree, -1.5 * kDegree, 30.0 * kDegree);
    const ImuSample imu = staticImu(lat, h, q);
    EXPECT_NEAR(imu.gyro.norm(), 7.292115e-5, 1e-12);
    EXPECT_NEAR(imu.accel.norm(), normalGravity(lat, h), 1e-12);

    NavState aligned;
    aligned.q = alignAtRest(imu.accel, imu.gyro, HeadingSource::Gyrocompass);
    const Eigen::Vector3d e = aligned.euler();
    EXPECT_NEAR(e(0), 2.0 * kDegree, 1e-12);
    EXPECT_NEAR(e(1), -1.5 * kDegree, 1e-12);
    EXPECT_NEAR(e(2), 30.0 * kDegree, 1e-12);
    aligned.q = alignAtRest(imu.accel, imu.gyro, HeadingSource::Given, -100.0 * kDegree);
    EXPECT_NEAR(aligned.euler()(2), -100.0 * kDegree, 1e-12);
}

TEST(InsStrapdown, GyrocompassHeadingErrorIsEastDriftOverHorizontalEarthRate)
{
    const double lat = 55.75 * kDegree;
    const double drift = 0.01 * kDegree / 3600.0; // 0.01 °/h on the east axis (body y at heading 0)
    const Eigen::Quaterniond q = quaternionFromEuler(0.0, 0.0, 0.0);
    const ImuSample imu = staticImu(lat, 0.0, q, {0, 0, 0}, {0, drift, 0});
    NavState aligned;
    aligned.q = alignAtRest(imu.accel, imu.gyro, HeadingSource::Gyrocompass);
    const double expected = -std::atan(drift / (kEarthRate * std::cos(lat))); // ≈ −4.06′
    EXPECT_NEAR(aligned.euler()(2), expected, 1e-9);
    EXPECT_NEAR(aligned.euler()(2) / kDegree * 60.0, -4.06, 0.01);
}

TEST(InsStrapdown, PerfectStaticImuStaysPutFreeInertialForAnHour)
{
    const double lat = 55.75 * kDegree, h = 150.0;
    const Eigen::Quaterniond q = quaternionFromEuler(2.0 * kDegree, -1.5 * kDegree, 30.0 * kDegree);
    const NavState start = restingAt(lat, h, q);
    Strapdown ins(start);
    double worstPosition = 0.0, worstVelocity = 0.0, worstAttitude = 0.0;
    runAtRest(ins, staticImu(lat, h, q), 3600.0, 0.01, 100, [&](double, const NavState& s) {
        worstPosition = std::max({worstPosition, std::abs(northMetres(s, start)), std::abs(eastMetres(s, start)),
                                  std::abs(s.h - h)});
        worstVelocity = std::max(worstVelocity, s.v.norm());
        worstAttitude = std::max(worstAttitude, rotationVector(start.q.conjugate() * s.q).norm());
    });
    // The free vertical channel amplifies rounding by e^(t/570 s) ≈ 550 over the hour; still sub-millimetre.
    EXPECT_LT(worstPosition, 1e-3);
    EXPECT_LT(worstVelocity, 1e-5);
    EXPECT_LT(worstAttitude, 1e-10);
}

TEST(InsStrapdown, AccelerometerBiasDrivesTheSchulerOscillation)
{
    // At the equator (no Foucault coupling), height held, true attitude: a north bias B
    // gives δN = B/ω_s² (1 − cos ω_s t), ω_s² = g / R_N (the vertical turns by 1/R_N per metre north).
    const double lat = 0.0, B = 1e-3 * kStandardGravity;
    const Eigen::Quaterniond q = Eigen::Quaterniond::Identity(); // body x north
    const NavState start = restingAt(lat, 0.0, q);
    StrapdownOptions options;
    options.holdHeight = true;
    Strapdown ins(start, options);
    const double ws = std::sqrt(normalGravity(lat) / meridianRadius(lat));
    const double amplitude = B / (ws * ws); // ≈ 6.4 km
    double worst = 0.0, worstEast = 0.0;
    runAtRest(ins, staticImu(lat, 0.0, q, {B, 0, 0}), 2.0 * kPi / ws, 0.05, 20, [&](double t, const NavState& s) {
        worst = std::max(worst, std::abs(northMetres(s, start) - amplitude * (1.0 - std::cos(ws * t))));
        worstEast = std::max(worstEast, std::abs(eastMetres(s, start)));
    });
    EXPECT_LT(worst, 2e-3 * 2.0 * amplitude) << "amplitude " << amplitude << " m";
    EXPECT_LT(worstEast, 2e-3 * 2.0 * amplitude);
}

TEST(InsStrapdown, VerticalChannelIsUnstableAsTheFreeAirGradientSays)
{
    // δḧ = k δh + b with k = 3.086e-6 s⁻² (the normal-gravity gradient): δh = b/k (cosh √k t − 1).
    const double lat = 30.0 * kDegree, b = 1e-5; // 1 µg-class vertical bias (upward specific force)
    const Eigen::Quaterniond q = quaternionFromEuler(0.0, 0.0, 0.0);
    const NavState start = restingAt(lat, 0.0, q);
    Strapdown ins(start);
    const double k = 3.086e-6;
    double worst = 0.0, last = 0.0;
    runAtRest(ins, staticImu(lat, 0.0, q, {0, 0, -b}), 1800.0, 0.05, 20, [&](double t, const NavState& s) {
        const double expected = b / k * (std::cosh(std::sqrt(k) * t) - 1.0);
        worst = std::max(worst, std::abs(s.h - expected));
        last = expected;
    });
    EXPECT_GT(last, 30.0); // ≈ 35 m after 30 min from a 1e-5 m/s² bias
    EXPECT_LT(worst, 0.01 * last);
}

TEST(InsStrapdown, LevellingAbsorbsAHorizontalAccelerometerBias)
{
    // Aligned by levelling on the biased accelerometers, the tilt cancels the bias. The tilt
    // error is fixed in inertial space (ψ' = −ω_in × ψ) while the bias turns with the Earth,
    // so the cancellation holds for t ≪ 1/Ω: after 10 min some metres against the
    // B/ω_s² (1 − cos ω_s t) ≈ 1.7 km of the same bias under the true attitude.
    const double lat = 55.75 * kDegree, B = 1e-3 * kStandardGravity, duration = 600.0;
    const Eigen::Quaterniond truth = quaternionFromEuler(0.0, 0.0, 0.0);
    const ImuSample imu = staticImu(lat, 0.0, truth, {B, -0.5 * B, 0});
    NavState start = restingAt(lat, 0.0, alignAtRest(imu.accel, imu.gyro, HeadingSource::Given, 0.0));
    StrapdownOptions options;
    options.holdHeight = true;
    Strapdown ins(start, options);
    double worst = 0.0;
    runAtRest(ins, imu, duration, 0.05, 20, [&](double, const NavState& s) {
        worst = std::max({worst, std::abs(northMetres(s, start)), std::abs(eastMetres(s, start))});
    });
    Strapdown biased(restingAt(lat, 0.0, truth), options);
    double far = 0.0;
    runAtRest(biased, imu, duration, 0.05, 20,
              [&](double, const NavState& s) { far = std::max(far, std::abs(northMetres(s, start))); });
    const double ws = std::sqrt(normalGravity(lat) / meridianRadius(lat));
    EXPECT_NEAR(far, B / (ws * ws) * (1.0 - std::cos(ws * duration)), 0.02 * far);
    EXPECT_LT(worst, 0.02 * far);
}

namespace {

/// Coning of half-angle α: the attitude q(t) = (cos α/2, sin α/2 cos Ωt, sin α/2 sin Ωt, 0):
/// ω = (−Ω sin α sin Ωt, Ω sin α cos Ωt, −2Ω sin² α/2), integrated exactly over each interval.
struct Coning
{
    double alpha, omega;
    Eigen::Quaterniond attitude(double t) const
    {
        const double s = std::sin(0.5 * alpha);
        return Eigen::Quaterniond(std::cos(0.5 * alpha), s * std::cos(omega * t), s * std::sin(omega * t), 0.0);
    }
    Eigen::Vector3d increment(double t0, double t1) const
    {
        const double r = std::sin(alpha);
        return {r * (std::cos(omega * t1) - std::cos(omega * t0)), r * (std::sin(omega * t1) - std::sin(omega * t0)),
                -2.0 * std::pow(std::sin(0.5 * alpha), 2) * omega * (t1 - t0)};
    }
};

/// Attitude error (rotation vector of truth⁻¹ · computed) after `duration` s of coning.
Eigen::Vector3d coningError(const Coning& c, double T, double duration, bool correct)
{
    Eigen::Quaterniond q = c.attitude(0.0);
    Eigen::Vector3d previous = c.increment(-T, 0.0);
    const long steps = std::lround(duration / T);
    for (long k = 1; k <= steps; ++k)
    {
        const Eigen::Vector3d d = c.increment(static_cast<double>(k - 1) * T, static_cast<double>(k) * T);
        q = (q * rotationQuaternion(bodyRotationVector(previous, d, correct))).normalized();
        previous = d;
    }
    return rotationVector(c.attitude(static_cast<double>(steps) * T).conjugate() * q);
}

} // namespace

TEST(InsStrapdown, ConingDriftMatchesItsClosedForm)
{
    // The interval's true rotation has the non-commutativity ½∫α×ω = ½ sin²α (x − sin x)
    // about z, x = ΩT; uncorrected it is lost every step; the two-sample term
    // (1/12) Δθ_prev × Δθ supplies sin²α (2 sin x − sin 2x)/12 of it (residual ≈ sin²α x⁵/60).
    const double T = 0.01, duration = 10.0;
    for (double hz : {2.0, 5.0, 10.0})
    {
        const Coning c{1.0 * kDegree, 2.0 * kPi * hz};
        const double x = c.omega * T, r2 = std::pow(std::sin(c.alpha), 2);
        const double lost = 0.5 * r2 * (x - std::sin(x)) / T * duration;
        const double residual = (0.5 * r2 * (x - std::sin(x)) - r2 * (2.0 * std::sin(x) - std::sin(2.0 * x)) / 12.0) / T *
                                duration;
        const Eigen::Vector3d plain = coningError(c, T, duration, false);
        const Eigen::Vector3d corrected = coningError(c, T, duration, true);
        EXPECT_NEAR(plain.z(), -lost, 0.01 * lost) << hz << " Hz";
        EXPECT_NEAR(corrected.z(), -residual, 0.01 * residual) << hz << " Hz";
        EXPECT_LT(std::abs(corrected.z()), 0.1 * lost) << hz << " Hz";
    }
}

TEST(InsStrapdown, ScullingRectificationMatchesBesselJ1)
{
    // Angular oscillation θ_x = A sin Ωt with a body acceleration f_y = B sin Ωt: over whole
    // periods the reference-frame velocity gains v_z = t · B · J1(A) (⟨sin u sin(A sin u)⟩ = J1(A)).
    const double A = 0.2, Bacc = 1.0, omega = 2.0 * kPi * 5.0, T = 0.01, duration = 10.0;
    auto run = [&](bool correct) {
        Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
        Eigen::Vector3d v = Eigen::Vector3d::Zero();
        auto increment = [&](double t0, double t1) {
            ImuIncrement inc;
            inc.dt = t1 - t0;
            inc.dtheta = {A * (std::sin(omega * t1) - std::sin(omega * t0)), 0.0, 0.0};
            inc.dv = {0.0, Bacc / omega * (std::cos(omega * t0) - std::cos(omega * t1)), 0.0};
            return inc;
        };
        ImuIncrement previous = increment(-T, 0.0);
        const long steps = std::lround(duration / T);
        for (long k = 1; k <= steps; ++k)
        {
            const ImuIncrement now = increment(static_cast<double>(k - 1) * T, static_cast<double>(k) * T);
            v += q * bodyVelocityIncrement(previous, now, correct);
            q = (q * rotationQuaternion(bodyRotationVector(previous.dtheta, now.dtheta, correct))).normalized();
            previous = now;
        }
        return v;
    };
    const double exact = duration * Bacc * std::cyl_bessel_j(1.0, A);
    const Eigen::Vector3d corrected = run(true), plain = run(false);
    EXPECT_NEAR(corrected.z(), exact, 1e-3 * exact);
    EXPECT_GT(std::abs(plain.z() - exact), 0.01 * exact); // without the corrections 1.6 % is lost
    EXPECT_NEAR(corrected.y(), 0.0, 1e-9);
}
