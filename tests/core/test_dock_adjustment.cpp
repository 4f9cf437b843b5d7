// Dock adjustment on synthetic observations with known errors: σ̂0² averages 1 over
// repeated networks, the global test's false-alarm rate is its level, the scatter of the
// adjusted points is their cofactor matrix, data snooping names a 20″ blunder, the
// adjustment is no worse than the minimum-distance chain (Gauss–Markov), and the ship
// pose fit recovers a known pose within its covariance.
#include "dock_synthetic.h"

#include "dock/analysis.h"
#include "dock/posefit.h"

#include <gtest/gtest.h>

#include <iostream>

using namespace dock_test;

namespace {

Study parse(const Json& json)
{
    return parseStudy(json, "synthetic.json");
}

/// A network study with its measured angles replaced by one noisy realisation.
Study measured(const Json& json, std::mt19937_64& random, bool backsights = false)
{
    Study study = parse(json);
    study.measured = parseMeasuredAnglesCsv(csv(sightings(study, &random, backsights)), "synthetic.csv");
    return study;
}

} // namespace

TEST(DockAdjustment, NoiseFreeObservationsGiveTheTruePointsAndZeroResiduals)
{
    const Json json = network(4, 8, 6.0, Vec3(3, 3, 2));
    Study study = parse(json);
    study.measured = parseMeasuredAnglesCsv(csv(sightings(study, nullptr)), "exact.csv");
    const Solved s = solve(study);
    ASSERT_EQ(s.adjustment.points.size(), 8u);
    for (const auto& p : s.adjustment.points)
        EXPECT_LT((p.position - study.points[p.index].drawing).norm(), 1e-9) << p.name;
    EXPECT_LT(s.adjustment.weightedSquares, 1e-12);
    // n = 8 points × 4 stations × 2 angles + 4 × 3 station coordinates, u = 24 + 12.
    EXPECT_EQ(s.adjustment.redundancy, 64 + 12 - 36);
    double sum = 0.0;
    for (const auto& o : s.adjustment.observations)
        sum += o.redundancy;
    EXPECT_NEAR(sum, s.adjustment.redundancy, 1e-6); // Σ r_i = n − u
}

TEST(DockAdjustment, VarianceFactorAndGlobalTestOverMonteCarloRuns)
{
    const Json json = network(4, 10, 6.0, Vec3(4, 4, 3));
    std::mt19937_64 random(20240601);
    const int runs = 600;
    double sum = 0.0;
    int rejected = 0;
    int redundancy = 0;
    // The scatter of one adjusted point against its cofactor matrix.
    Mat3 scatter = Mat3::Zero(), cofactor = Mat3::Zero();
    const Study truth = parse(json);
    for (int run = 0; run < runs; ++run)
    {
        const Solved s = solve(measured(json, random));
        redundancy = s.adjustment.redundancy;
        sum += s.adjustment.sigma0Squared;
        rejected += s.adjustment.globalTestPassed ? 0 : 1;
        const Vec3 e = s.adjustment.points[3].position - truth.points[3].drawing;
        scatter += e * e.transpose();
        cofactor = s.adjustment.points[3].cofactor;
    }
    const double mean = sum / runs;
    // σ̂0² ~ χ²(r)/r: its mean over N runs has σ = √(2/(rN)).
    const double tolerance = 4.0 * std::sqrt(2.0 / (redundancy * runs));
    std::cout << "mean σ̂0² " << mean << " (r = " << redundancy << ", ±" << tolerance << "), global test rejected "
              << rejected << " of " << runs << " at α = 0.05\n";
    EXPECT_NEAR(mean, 1.0, tolerance);
    // Binomial(600, 0.05): 30 ± 4σ (σ = 5.3).
    EXPECT_GT(rejected, 30 - 22);
    EXPECT_LT(rejected, 30 + 22);
    scatter /= runs;
    for (int a = 0; a < 3; ++a)
        EXPECT_NEAR(scatter(a, a) / cofactor(a, a), 1.0, 4.0 * std::sqrt(2.0 / runs)) << "axis " << a;
}

TEST(DockAdjustment, DataSnoopingNamesA20ArcSecondBlunder)
{
    // Every point from 5 stations, δT 5″ (σ 1.7″): well determined, r_i ≈ 0.6.
    const Json json = network(5, 12, 5.0);
    std::mt19937_64 random(77);
    int found = 0;
    const int runs = 40;
    for (int run = 0; run < runs; ++run)
    {
        Study study = parse(json);
        std::vector<TrueSighting> list = sightings(study, &random);
        const std::size_t blunder = (7 * run + 3) % list.size();
        list[blunder].azimuth += 20.0 * kArcSecond;
        study.measured = parseMeasuredAnglesCsv(csv(list), "blunder.csv");
        const Solved s = solve(study);
        if (s.adjustment.suspect)
        {
            const AdjustedObservation& o = s.adjustment.observations[*s.adjustment.suspect];
            found += o.row == blunder && o.kind == ObservationKind::Horizontal ? 1 : 0;
        }
        if (run == 0)
        {
            ASSERT_TRUE(s.adjustment.suspect);
            EXPECT_FALSE(s.adjustment.globalTestPassed);
        }
    }
    std::cout << "20″ blunder named by the w-test in " << found << " of " << runs << " networks\n";
    EXPECT_GE(found, runs - 3);
    // Without the blunder, no suspect in most networks: the snooping level is 0.001 per observation.
    int clean = 0;
    for (int run = 0; run < 20; ++run)
        clean += solve(measured(json, random)).adjustment.suspect ? 0 : 1;
    EXPECT_GE(clean, 16);
}

TEST(DockAdjustment, NoWorseThanTheMinimumDistanceChain)
{
    // Gauss–Markov: the adjustment's covariance is below that of any other linear unbiased
    // estimate from the same observations — here the minimum-distance chain's, propagated
    // independently through MeasurementChain (angle and station errors only).
    Json json = loadJsonFile(std::string(VERSTAK_SOURCE_DIR) + "/resources/studies/dock/network.json");
    json.erase("pose_error");
    json.erase("drawing_error");
    json.erase("heat_map");
    Study study = parseStudy(json, "network.json");
    // Exact readings: both covariances at the same (nominal) geometry.
    study.measured = parseMeasuredAnglesCsv(csv(sightings(study, nullptr)), "exact.csv");
    const Solved s = solve(study);
    ASSERT_EQ(s.adjustment.points.size(), study.points.size());
    for (std::size_t i = 0; i < study.points.size(); ++i)
    {
        const MeasurementChain chain(study, i);
        const Mat3 C = propagate(chain.jacobian(), chain.sources()).covariance;
        const Mat3 Q = s.adjustment.points[i].cofactor;
        const Eigen::SelfAdjointEigenSolver<Mat3> difference(C - Q);
        EXPECT_GT(difference.eigenvalues()(0), -1e-9 * C.trace()) << study.points[i].name;
        EXPECT_LT(Q.trace(), C.trace() * 1.000001);
        // Not a trivial bound: the two are of the same size.
        EXPECT_GT(Q.trace(), 0.3 * C.trace());
    }
}

TEST(DockAdjustment, CircleReadingsWithBacksightsGiveTheOrientedAnswer)
{
    // Exact readings (noisy ones would differ: the circle adds an unknown per station).
    const Json json = network(3, 6, 5.0, Vec3(2, 2, 1));
    Study oriented = parse(json);
    oriented.measured = parseMeasuredAnglesCsv(csv(sightings(oriented, nullptr, true)), "exact.csv");
    // The same readings on circles turned by arbitrary orientations ω: Hz = ω − A.
    Study circle = oriented;
    const double omega[] = {0.3, 2.9, -1.7};
    for (auto& row : circle.measured)
    {
        const double w = omega[findStationIndex(circle, row.station)];
        row.horizontal = fromAzimuth(row.angles.azimuth, HorizontalKind::Circle, w);
        row.horizontalKind = HorizontalKind::Circle;
        row.angles.azimuth = row.horizontal;
    }
    const Solved a = solve(oriented), b = solve(circle);
    ASSERT_EQ(a.adjustment.points.size(), b.adjustment.points.size());
    for (std::size_t i = 0; i < a.adjustment.points.size(); ++i)
        EXPECT_LT((a.adjustment.points[i].position - b.adjustment.points[i].position).norm(), 1e-9);
    for (std::size_t k = 0; k < 3; ++k)
    {
        ASSERT_TRUE(b.orientations[k]);
        ASSERT_TRUE(b.adjustment.stations[k].orientation);
        EXPECT_NEAR(wrapAngle(*b.orientations[k] - omega[k]), 0.0, 1e-12);
        EXPECT_NEAR(wrapAngle(*b.adjustment.stations[k].orientation - omega[k]), 0.0, 1e-12);
        EXPECT_GT(*b.adjustment.stations[k].orientationSigma, 0.0);
    }
    // One unknown more per station.
    EXPECT_EQ(a.adjustment.redundancy - b.adjustment.redundancy, 3);
}

TEST(DockPoseFit, RecoversAKnownPoseWithinItsCovariance)
{
    const std::vector<Vec3> drawing = {Vec3(0, -8, 8), Vec3(12, -8, 8), Vec3(12, 8, 8), Vec3(0, 8, 8),
                                       Vec3(6, -8, 0), Vec3(6, 8, 0), Vec3(0, 0, 4)};
    const Pose truth{Vec3(80.012, -0.004, -10.493), 0.0011, -0.0004, 0.0017};
    const auto n = static_cast<Eigen::Index>(drawing.size());
    // Correlated point errors, as from an adjustment: σ 0.4–0.9 mm with a shared part.
    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(3 * n, 3 * n);
    for (Eigen::Index i = 0; i < n; ++i)
        C.block<3, 3>(3 * i, 3 * i) = Vec3(0.5e-3, 0.7e-3, 0.9e-3).cwiseAbs2().asDiagonal();
    C.diagonal().array() += 0.16e-6;
    C.array() += 0.04e-6; // 0.2 mm common to all coordinates
    const Eigen::LLT<Eigen::MatrixXd> root(C);
    std::mt19937_64 random(11);
    std::normal_distribution<double> normal(0.0, 1.0);
    const Pose start{Vec3(80, 0, -10.5), 0, 0, 0};
    double mahalanobis = 0.0;
    const int runs = 400;
    int within = 0;
    for (int run = 0; run < runs; ++run)
    {
        Eigen::VectorXd z(3 * n);
        for (Eigen::Index i = 0; i < 3 * n; ++i)
            z(i) = normal(random);
        const Eigen::VectorXd noise = root.matrixL() * z;
        std::vector<Vec3> measuredPoints;
        for (Eigen::Index i = 0; i < n; ++i)
            measuredPoints.push_back(toDock(truth, drawing[static_cast<std::size_t>(i)]) + noise.segment<3>(3 * i));
        const auto fit = fitPose(drawing, measuredPoints, C, start);
        ASSERT_TRUE(fit);
        Eigen::Matrix<double, 6, 1> e;
        e << fit->pose.offset - truth.offset, fit->pose.yaw - truth.yaw, fit->pose.pitch - truth.pitch,
            fit->pose.roll - truth.roll;
        const double d2 = e.dot(fit->covariance.ldlt().solve(e));
        mahalanobis += d2;
        within += d2 < chiSquareQuantile(6, 0.95) ? 1 : 0;
    }
    mahalanobis /= runs;
    std::cout << "pose fit: mean Mahalanobis² " << mahalanobis << " (6 expected), " << within << " of " << runs
              << " inside the 95 % region\n";
    EXPECT_NEAR(mahalanobis, 6.0, 4.0 * std::sqrt(12.0 / runs));
    EXPECT_NEAR(within / static_cast<double>(runs), 0.95, 4.0 * std::sqrt(0.95 * 0.05 / runs));
    // Noise-free points: the pose exactly, and zero deviations.
    std::vector<Vec3> exact;
    for (const Vec3& p : drawing)
        exact.push_back(toDock(truth, p));
    const auto fit = fitPose(drawing, exact, C, start);
    ASSERT_TRUE(fit);
    EXPECT_LT((fit->pose.offset - truth.offset).norm(), 1e-10);
    EXPECT_NEAR(fit->pose.yaw, truth.yaw, 1e-12);
    for (const Vec3& d : fit->deviations)
        EXPECT_LT(d.norm(), 1e-10);
    // Collinear points leave the roll about their line free.
    EXPECT_FALSE(fitPose({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0)},
                         {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0)}, Eigen::MatrixXd::Identity(9, 9) * 1e-6, {}));
}
