// The estimator family on models whose answers are known: the KF's NEES and NIS inside
// their χ² bounds over Monte Carlo runs of the linear Gaussian model; the AKF recovering
// a deliberately wrong Q or R; GMDH recovering the structure of a known polynomial; the
// divergence indicator firing on an injected model error and quiet on a clean run.
#include "common/progress.h"
#include "ins/earth.h"
#include "ins/engine.h"
#include "ins/estimators.h"
#include "ins/gmdh.h"
#include "ins/study.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

using namespace verstak;
using namespace verstak::ins;

namespace {

/// A channel-model study whose filter knows the truth exactly (linear Gaussian truth).
Json consistentChannelStudy(int runs, const std::vector<std::string>& estimators)
{
    return Json{{"verstak", 1},
                {"domain", "ins"},
                {"model", "channel"},
                {"duration_s", 300},
                {"step_s", 0.1},
                {"seed", 7},
                {"monte_carlo_runs", runs},
                {"truth",
                 {{"model", "linear"},
                  {"sensors",
                   {{"accel_bias_mg", 0.5},
                    {"accel_vrw_mps_rthr", 0.3},
                    {"gyro_arw_dprh", 0.05},
                    {"gyro_markov_sigma_dph", 5},
                    {"gyro_markov_tau_s", 120}}}}},
                {"initial_errors", "random"},
                {"gnss", {{"period_s", 1}, {"velocity_sigma_mps", 0.2}}},
                {"filter",
                 {{"discretisation", "exact"},
                  {"initial_sigma", {{"velocity_mps", 0.5}, {"tilt_arcmin", 5}}}}},
                {"estimators", estimators}};
}

const Json& estimatorResult(const Json& result, const std::string& id)
{
    for (const auto& e : result.at("estimators"))
        if (e.at("id") == id)
            return e;
    throw std::runtime_error("no estimator " + id);
}

} // namespace

TEST(InsFilters, KalmanNeesAndNisInsideChiSquareBoundsOverMonteCarlo)
{
    const Study study = parseStudy(consistentChannelStudy(40, {"kf"}), "consistent.json");
    Progress progress;
    const Json result = mergeRuns(study, {runRange(study, 0, 40, progress)});
    const Json& mc = result.at("monte_carlo");
    ASSERT_EQ(mc.at("nees_dof").get<int>(), 4);
    const double lo = mc.at("anees_bounds_95")[0], hi = mc.at("anees_bounds_95")[1];
    const auto& anees = mc.at("anees").at("kf");
    const auto& anis = mc.at("anis").at("kf");
    const double nlo = mc.at("anis_bounds_95")[0], nhi = mc.at("anis_bounds_95")[1];
    int inside = 0, nisInside = 0;
    double mean = 0.0, nisMean = 0.0;
    for (std::size_t i = 0; i < anees.size(); ++i)
    {
        inside += anees[i] >= lo && anees[i] <= hi;
        nisInside += anis[i] >= nlo && anis[i] <= nhi;
        mean += anees[i].get<double>() / static_cast<double>(anees.size());
        nisMean += anis[i].get<double>() / static_cast<double>(anis.size());
    }
    const double fraction = static_cast<double>(inside) / static_cast<double>(anees.size());
    const double nisFraction = static_cast<double>(nisInside) / static_cast<double>(anis.size());
    // 95 % bounds per epoch: about 95 % of the 300 epochs inside (correlated in time, so a margin).
    EXPECT_GT(fraction, 0.88) << "ANEES inside its bounds at " << fraction * 100 << " % of epochs";
    EXPECT_GT(nisFraction, 0.88) << "ANIS inside its bounds at " << nisFraction * 100 << " % of epochs";
    // Time-averaged ANEES ≈ its dof (4), ANIS ≈ 1.
    EXPECT_NEAR(mean, 4.0, 0.4);
    EXPECT_NEAR(nisMean, 1.0, 0.1);
}

TEST(InsFilters, KalmanNeesOfAnOverconfidentFilterIsOutside)
{
    // The same truth; the filter believes the GNSS noise is 5× smaller: NIS must leave the bounds.
    Json json = consistentChannelStudy(20, {"kf"});
    json["filter"]["gnss_velocity_sigma_mps"] = 0.04;
    const Study study = parseStudy(json, "overconfident.json");
    Progress progress;
    const Json result = mergeRuns(study, {runRange(study, 0, 20, progress)});
    const auto& anis = result.at("monte_carlo").at("anis").at("kf");
    double nisMean = 0.0;
    for (const auto& v : anis)
        nisMean += v.get<double>() / static_cast<double>(anis.size());
    EXPECT_GT(nisMean, 5.0);
}

namespace {

/// RMS velocity-estimate error of one estimator on the channel study (run 1).
double rmsVelocityError(Json json, const std::string& id)
{
    json["estimators"] = {id};
    json["monte_carlo_runs"] = 1;
    const Study study = parseStudy(json, "akf.json");
    Progress progress;
    const Json result = mergeRuns(study, {runRange(study, 0, 1, progress)});
    return estimatorResult(result, id).at("metrics").at("rms_velocity_error_mps").get<double>();
}

} // namespace

TEST(InsFilters, AdaptiveFilterRecoversAWrongProcessNoise)
{
    Json right = consistentChannelStudy(1, {"kf"});
    right["duration_s"] = 1200;
    right["initial_errors"] = {{"velocity_mps", 0.3}, {"tilt_arcmin", 2}};
    Json wrong = right;
    // The designer assumes a drift 50× quieter than the truth's.
    wrong["filter"]["sensors"] = right["truth"]["sensors"];
    wrong["filter"]["sensors"]["gyro_markov_sigma_dph"] = 0.1;
    wrong["filter"]["sensors"]["accel_vrw_mps_rthr"] = 0.006;
    wrong["adaptive"] = {{"window", 60}};
    const double optimal = rmsVelocityError(right, "kf");
    const double kfWrong = rmsVelocityError(wrong, "kf");
    const double akfWrong = rmsVelocityError(wrong, "akf");
    std::cout << "RMS δV error: KF right Q " << optimal << ", KF wrong Q " << kfWrong << ", AKF wrong Q " << akfWrong
              << " m/s\n";
    EXPECT_GT(kfWrong, 1.5 * optimal) << "the wrong Q must hurt the KF";
    EXPECT_LT(akfWrong, 0.5 * kfWrong) << "the AKF with innovation-based Q (17) must undo most of it";
    EXPECT_LT(akfWrong, 1.75 * optimal);
}

TEST(InsFilters, AdaptiveFilterRecoversAWrongMeasurementNoise)
{
    // Truth σ_v = 0.2 m/s; the filter is told 1 m/s and estimates R from its innovations.
    ChannelModel model;
    SimulationSpec spec;
    spec.duration = 1200.0;
    spec.step = 0.1;
    spec.truthModel = TruthModel::Linear;
    spec.truth = {0.0, 0.3 / 60.0, 0.0, 0.05 * kDegree / 60.0, 5.0 * kDegree / 3600.0, 120.0};
    spec.gnss.velocityNoise = 0.2;
    model.grade = spec.truth;
    const auto sim = simulate(model, spec, ChannelModel::State::Zero(), 3);
    EstimatorSpec e;
    e.kind = EstimatorKind::Akf;
    e.adaptive.adaptR = true;
    e.adaptive.window = 200;
    ChannelModel::State sigma;
    sigma << 0.5, 5.0 * kDegree / 60.0, 5.0 * kDegree / 3600.0, 1e-4;
    Filter<ChannelModel> filter(model, e, Discretisation::Exact, ChannelModel::State::Zero(),
                                sigma.cwiseAbs2().asDiagonal(), Eigen::Matrix<double, 1, 1>::Constant(1.0), 1.0);
    std::size_t next = 0;
    for (std::size_t k = 0; k < sim.truth.size(); ++k)
    {
        if (k > 0)
            filter.predict(sim.context[k - 1], spec.step, static_cast<double>(k) * spec.step);
        if (next < sim.measurements.size() && sim.measurements[next].step == k)
            filter.update(sim.measurements[next++].z, static_cast<double>(k) * spec.step);
    }
    EXPECT_NEAR(std::sqrt(filter.R()(0, 0)), 0.2, 0.03);
}

TEST(InsGmdh, RecoversTheStructureOfAKnownPolynomial)
{
    // y = 1 + 2 x1 − 0.5 x1 x2 + noise; x3 is a distractor. Five independent samples.
    for (std::uint64_t seed = 11; seed < 16; ++seed)
    {
        std::mt19937_64 random(seed);
        std::uniform_real_distribution<double> uniform(-1.0, 1.0);
        std::normal_distribution<double> noise(0.0, 0.01);
        const int n = 200;
        Eigen::MatrixXd X(n, 3);
        Eigen::VectorXd y(n);
        for (int i = 0; i < n; ++i)
        {
            for (int j = 0; j < 3; ++j)
                X(i, j) = uniform(random);
            y(i) = 1.0 + 2.0 * X(i, 0) - 0.5 * X(i, 0) * X(i, 1) + noise(random);
        }
        const GmdhModel model = buildGmdh(X, y);
        const auto& terms = model.polynomial.terms();
        ASSERT_EQ(terms.size(), 3u) << "seed " << seed << ": " << model.polynomial.text({"x1", "x2", "x3"})
                                    << ", criterion " << model.criterion;
        EXPECT_NEAR(terms.at({0, 0, 0}), 1.0, 0.01);
        EXPECT_NEAR(terms.at({1, 0, 0}), 2.0, 0.01);
        EXPECT_NEAR(terms.at({1, 1, 0}), -0.5, 0.01);
        EXPECT_LT(model.criterion, 1e-3);
    }
}

TEST(InsGmdh, FindsNothingInWhiteNoise)
{
    std::mt19937_64 random(5);
    std::normal_distribution<double> normal(0.0, 1.0);
    const int n = 30;
    Eigen::MatrixXd X(n, 2);
    Eigen::VectorXd y(n);
    for (int i = 0; i < n; ++i)
    {
        X(i, 0) = 2.0 * i / (n - 1) - 1.0;
        X(i, 1) = normal(random);
        y(i) = normal(random);
    }
    const GmdhModel model = buildGmdh(X, y);
    // Anything it keeps explains little of the check sample: less than the 30 % the filter
    // asks of a model before it uses it.
    EXPECT_GT(model.criterion, 0.7);
}

TEST(InsFilters, DivergenceIndicatorQuietOnACleanRunAndFiresOnModelError)
{
    Json clean = consistentChannelStudy(1, {"kf", "nkf", "gmdh_nkf"});
    clean["duration_s"] = 600;
    clean["initial_errors"] = {{"velocity_mps", 0.3}, {"tilt_arcmin", 2}};
    Progress progress;
    {
        const Study study = parseStudy(clean, "clean.json");
        const Json result = mergeRuns(study, {runRange(study, 0, 1, progress)});
        for (const char* id : {"kf", "nkf", "gmdh_nkf"})
        {
            EXPECT_EQ(estimatorResult(result, id).at("metrics").at("divergence_events").get<int>(), 0) << id;
            EXPECT_TRUE(estimatorResult(result, id).at("switches").empty()) << id;
        }
    }
    // Injected model error: the truth's gyro drift is 30× the filter's and much faster.
    Json broken = clean;
    broken["truth"]["model"] = "nonlinear";
    broken["truth"]["sensors"]["gyro_markov_sigma_dph"] = 150;
    broken["truth"]["sensors"]["gyro_markov_tau_s"] = 60;
    broken["filter"]["sensors"] = clean["truth"]["sensors"];
    const Study study = parseStudy(broken, "broken.json");
    const Json result = mergeRuns(study, {runRange(study, 0, 1, progress)});
    EXPECT_GE(estimatorResult(result, "kf").at("metrics").at("divergence_events").get<int>(), 1);
    EXPECT_GE(estimatorResult(result, "nkf").at("metrics").at("divergence_events").get<int>(), 1);
    const Json& gmdh = estimatorResult(result, "gmdh_nkf");
    ASSERT_FALSE(gmdh.at("switches").empty()) << "the GMDH-NKF must switch to its GMDH-corrected model";
    EXPECT_EQ(gmdh.at("switches")[0].at("mode").get<int>(), 1);
    EXPECT_GT(gmdh.at("metrics").at("model_rebuilds").get<int>(), 100);
}
