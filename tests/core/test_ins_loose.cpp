// The loosely coupled GNSS/INS filter: the heading fit against its closed form, a
// simulated static IMU whose gyro bias the aided filter must find, and the real walking
// log: aided, the solution stays near the GNSS track; in outages of 10, 30 and 60 s the
// free-inertial error grows, the more the longer the outage.
#include "common/error.h"
#include "ins/earth.h"
#include "ins/loose.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace verstak;
using namespace verstak::ins;

namespace {

const std::string kDir = std::string(VERSTAK_SOURCE_DIR) + "/resources/recordings/ins/walk-0827/";

} // namespace

TEST(InsLoose, HeadingFitInvertsARotation)
{
    const double psi = 1.234;
    std::vector<Eigen::Vector2d> a, b;
    for (int i = 0; i < 8; ++i)
    {
        const Eigen::Vector2d v(std::cos(0.7 * i) + 0.3 * i, std::sin(1.3 * i));
        a.push_back(v);
        b.push_back(Eigen::Rotation2Dd(psi) * v);
    }
    EXPECT_NEAR(fitHeading(a, b), psi, 1e-12);
}

TEST(InsLoose, StaticImuGyroBiasIsEstimatedWithZeroVelocityAndPositionAiding)
{
    // A perfect static IMU at 55.75° with a 0.05 °/s gyro bias on its north (x) axis, aligned by
    // gyrocompassing (which a north bias leaves at heading 0, and which takes no bias estimate
    // from the static interval): aided by a fixed position, the filter's gyro bias estimate
    // converges to the bias (the tilt it causes drives the velocity as g·t).
    const double lat = 55.75 * kDegree, bias = 0.05 * kDegree;
    const Eigen::Quaterniond q = quaternionFromEuler(0.0, 0.0, 0.0);
    ImuLog imu;
    GnssLog gnss;
    imu.source = "imu";
    gnss.source = "gnss";
    for (int k = 0; k <= 100 * 200; ++k)
    {
        ImuSample s;
        s.t = 1000.0 + 0.01 * k;
        s.gyro = q.toRotationMatrix().transpose() * earthRateNed(lat);
        s.gyro.x() += bias;
        s.accel = q.toRotationMatrix().transpose() * Eigen::Vector3d(0.0, 0.0, -normalGravity(lat, 0.0));
        imu.samples.push_back(s);
    }
    for (int k = 0; k <= 4 * 200; ++k)
    {
        GnssFix f;
        f.t = 1000.0 + 0.25 * k;
        f.lat = lat;
        f.lon = 0.5;
        f.sigmaPosition.setConstant(0.01);
        f.sigmaVelocity.setConstant(0.01);
        gnss.fixes.push_back(f);
    }
    AlignmentSpec alignment;
    alignment.heading = HeadingAlignment::Gyrocompass;
    LooseFilterSpec spec; // a constant bias: the filter is told its random walk is small
    spec.gyroBiasWalk = 1e-8;
    spec.accelBiasWalk = 1e-6;
    const LooseRun run = runLoose(imu, gnss, alignment, spec, {}, 10.0);
    const auto& b = run.record.bias.back();
    EXPECT_NEAR(b[3], bias, 0.02 * bias);
    EXPECT_NEAR(b[4], 0.0, 0.02 * bias);
    EXPECT_LT(run.maxAidedDistance, 0.05);
}

TEST(InsLoose, WalkingLogAidedStaysOnTheGnssTrackAndOutagesDrift)
{
    // Stated distances: aided, every estimator predicts each GNSS fix (before using it) within
    // 0.5 m; the free-inertial error of a consumer MEMS IMU carried by a walker grows to
    // metres in 10 s, tens of metres in 30 s and up to some 150 m in 60 s, and the longer
    // outage is never better at its end than the shorter one.
    const ImuLog imu = readImuLog(kDir + "imu_1730.csv", ImuFormat::RawWithTag);
    const GnssLog gnss = readGnssLog(kDir + "gnss_1730_sf.pos", GnssFormat::Pos);
    const AlignmentSpec alignment;
    for (bool feedback : {true, false})
        for (bool adaptive : {false, true})
        {
            LooseFilterSpec spec;
            spec.feedback = feedback;
            spec.adaptive = adaptive;
            const std::string what = std::string(feedback ? "closed" : "open") + (adaptive ? " adaptive" : "");
            const LooseRun aided = runLoose(imu, gnss, alignment, spec, {}, 10.0);
            EXPECT_LT(aided.maxAidedDistance, 0.5) << what;
            EXPECT_LT(aided.rmsAidedDistance, 0.2) << what;
            // The heading fitted to the GNSS velocity does not depend on the estimator (this log's value).
            EXPECT_NEAR(aided.initialHeading / kDegree, 90.7, 0.1) << what;
            // Walking makes the heading observable: its 1σ shrinks from the prior 5.7° to about 1°.
            EXPECT_LT(aided.record.sigma.back()[2] / kDegree, 1.5) << what;
            double previousEnd = 0.0;
            for (auto [length, bound] : {std::pair{10.0, 5.0}, {30.0, 50.0}, {60.0, 150.0}})
            {
                const LooseRun out = runLoose(imu, gnss, alignment, spec, {{40.0, 40.0 + length}}, 10.0);
                const OutageMetrics& m = out.outages.front();
                EXPECT_EQ(m.epochs, static_cast<int>(4 * length)) << what; // 4 Hz GNSS
                EXPECT_LT(m.maxPosition, bound) << what << ", " << length << " s";
                EXPECT_GT(m.maxPosition, 0.1 * bound) << what << ", " << length << " s";
                EXPECT_GE(m.endPosition, previousEnd) << what << ", " << length << " s";
                previousEnd = m.endPosition;
            }
        }
}
