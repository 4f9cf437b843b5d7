// Dock domain: frames, setting-out/intersection round trip, the three error analyses
// against each other, the textbook intersection geometry, the Helmert tie, bad input with
// field-named errors, thread-count independence of the Monte Carlo, the shipped studies.
#include "dock_synthetic.h"

#include "common/error.h"
#include "dock/analysis.h"
#include "dock/geometry.h"
#include "dock/run.h"
#include "dock/study.h"
#include "io/json.h"

#include <gtest/gtest.h>

#include "scratch_folder.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <string>

#include <unistd.h>

using namespace verstak;
using namespace verstak::dock;

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

std::string studyPath(const std::string& name)
{
    return std::string(VERSTAK_SOURCE_DIR) + "/resources/studies/dock/" + name;
}

Json studyJson(const std::string& name)
{
    return loadJsonFile(studyPath(name));
}

Study loadStudy(const std::string& name)
{
    return parseStudy(studyJson(name), studyPath(name));
}

/// The InputError message of parsing `json`, or "" if it parsed.
std::string parseError(const Json& json)
{
    try
    {
        parseStudy(json, "test.json");
    }
    catch (const InputError& error)
    {
        return error.what();
    }
    return {};
}

bool contains(const std::string& text, const std::string& part)
{
    return text.find(part) != std::string::npos;
}

} // namespace

TEST(DockGeometry, RotationIsTheSpecMatrixAndOrthonormal)
{
    const double psi = 0.3, theta = -0.2, gamma = 0.1;
    const Mat3 R = rotation(psi, theta, gamma);
    const Mat3 expected = Eigen::AngleAxisd(psi, Vec3::UnitZ()).toRotationMatrix() *
                          Eigen::AngleAxisd(theta, Vec3::UnitY()).toRotationMatrix() *
                          Eigen::AngleAxisd(gamma, Vec3::UnitX()).toRotationMatrix();
    EXPECT_LT((R - expected).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_LT((R * R.transpose() - Mat3::Identity()).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_NEAR(R(2, 0), -std::sin(theta), 1e-15); // n1 = −sin ϑ
    Pose pose{Vec3(80, 1, -10), psi, theta, gamma};
    const Vec3 p1(3, -4, 5);
    EXPECT_LT((toShip(pose, toDock(pose, p1)) - p1).norm(), 1e-12);
}

TEST(DockGeometry, SettingOutAnglesRecoverTheDrawingPoints)
{
    for (const char* name : {"network.json", "isolated.json"})
    {
        const Study study = loadStudy(name);
        for (std::size_t i = 0; i < study.points.size(); ++i)
        {
            const CharacteristicPoint& point = study.points[i];
            const Vec3 target = toDock(study.pose, point.drawing);
            std::vector<Ray> rays;
            for (const std::size_t k : point.stations)
                rays.push_back({study.stations[k].position,
                                sightDirection(sightAngles(study.stations[k].position, target))});
            const auto hit = intersect(rays);
            ASSERT_TRUE(hit);
            EXPECT_LT((toShip(study.pose, hit->point) - point.drawing).cwiseAbs().maxCoeff(), 1e-9) << point.name;
            EXPECT_LT(hit->miss, 1e-9);
            // The full chain with every error zero measures the drawing point exactly.
            const MeasurementChain chain(study, i);
            const std::vector<double> zero(chain.sources().size(), 0.0);
            EXPECT_LT(chain.evaluate(zero.data()).cwiseAbs().maxCoeff(), 1e-9) << name << " " << point.name;
        }
    }
}

TEST(DockGeometry, MissDistanceOfSkewLinesIsTheCommonPerpendicular)
{
    const std::vector<Ray> rays = {{Vec3(0, 0, 0), Vec3(1, 0, 0)}, {Vec3(0, 0, 0.25), Vec3(0, 1, 0)}};
    const auto hit = intersect(rays);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->miss, 0.25, 1e-15);
    EXPECT_NEAR(hit->point.z(), 0.125, 1e-15);
}

TEST(DockErrors, ArticleIncrementsMatchTheChainJacobian)
{
    // Only angle and station errors: the closed form of the article's ΔA, Δφ increments.
    Json json = studyJson("network.json");
    json.erase("pose_error");
    json.erase("drawing_error");
    const Study study = parseStudy(json, "network.json");
    for (std::size_t i = 0; i < study.points.size(); ++i)
    {
        const MeasurementChain chain(study, i);
        const LinearPropagation linear = propagate(chain.jacobian(), chain.sources());
        std::vector<Vec3> stations;
        for (const std::size_t k : study.points[i].stations)
            stations.push_back(study.stations[k].position);
        Vec3 stationVariance;
        for (int a = 0; a < 3; ++a)
            stationVariance(a) = study.errors.station(a) * study.errors.station(a) / 3.0;
        const Mat3 closed = intersectionCovariance(stations, chain.nominal(),
                                                   study.errors.angle * study.errors.angle / 3.0, stationVariance);
        EXPECT_LT((linear.covariance - closed).cwiseAbs().maxCoeff(), 1e-6 * closed.cwiseAbs().maxCoeff());
    }
}

TEST(DockErrors, MonteCarloAgreesWithLinearAndLiesInsideTheWorstCase)
{
    const Study study = loadStudy("network.json");
    for (std::size_t i = 0; i < study.points.size(); ++i)
    {
        const MeasurementChain chain(study, i);
        const auto J = chain.jacobian();
        const LinearPropagation linear = propagate(J, chain.sources());
        const WorstCase worst = worstCase(J, chain.sources());
        const MonteCarloResult mc = monteCarlo(chain, study.monteCarlo, i);
        EXPECT_TRUE(mc.converged);
        EXPECT_TRUE(worst.enumerated);
        for (int a = 0; a < 3; ++a)
        {
            const double sigma = std::sqrt(linear.covariance(a, a));
            EXPECT_NEAR(mc.std(a) / sigma, 1.0, 0.05) << study.points[i].name << " axis " << a;
            EXPECT_LE(worst.min(a), mc.low(a));
            EXPECT_GE(worst.max(a), mc.high(a));
            EXPECT_LT(mc.low(a), mc.high(a));
        }
    }
}

TEST(DockErrors, WorstCaseEnumerationEqualsTheAbsoluteSum)
{
    const Study study = loadStudy("network.json");
    const MeasurementChain chain(study, 2);
    const auto J = chain.jacobian();
    const WorstCase worst = worstCase(J, chain.sources());
    ASSERT_TRUE(worst.enumerated);
    Vec3 range = Vec3::Zero();
    for (std::size_t i = 0; i < chain.sources().size(); ++i)
        range += J.col(static_cast<Eigen::Index>(i)).cwiseAbs() * chain.sources()[i].limit;
    EXPECT_LT((worst.max - range).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((worst.min + range).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(DockErrors, MonteCarloDoesNotDependOnTheThreadCount)
{
    const Study study = loadStudy("isolated.json");
    MonteCarloSettings settings = study.monteCarlo;
    settings.maxTrials = 20'000;
    const std::size_t point = 2; // P3, measured by base 1 and tied through the common points
    const MeasurementChain chain(study, point);
    settings.threads = 1;
    const MonteCarloResult one = monteCarlo(chain, settings, 7);
    settings.threads = 2;
    const MonteCarloResult two = monteCarlo(chain, settings, 7);
    EXPECT_EQ(one.trials, two.trials);
    for (int a = 0; a < 3; ++a)
    {
        EXPECT_EQ(one.mean(a), two.mean(a));
        EXPECT_EQ(one.std(a), two.std(a));
        EXPECT_EQ(one.low(a), two.low(a));
        EXPECT_EQ(one.high(a), two.high(a));
    }
    settings.seed += 1;
    EXPECT_NE(monteCarlo(chain, settings, 7).mean(0), one.mean(0));
}

TEST(DockIntersection, TextbookFormulaAndOptimalAngles)
{
    const double mBeta = 5.0 / 206264.80624709636; // 5″
    const double S = 40.0;
    double best = 1e9, bestAngle = 0.0;
    for (int tenth = 100; tenth <= 1700; ++tenth)
    {
        const double gamma = tenth * 0.1 * kDegree;
        const double m = planeIntersectionError(S, 0.7 * S, gamma, mBeta);
        // m = m_β √(S1² + S2²) / (ρ″ sin γ): grows as 1/sin γ at fixed distances.
        EXPECT_NEAR(m, mBeta * std::sqrt(S * S + 0.49 * S * S) / std::sin(gamma), 1e-9 * m);
        if (m < best)
        {
            best = m;
            bestAngle = tenth * 0.1;
        }
    }
    EXPECT_NEAR(bestAngle, 90.0, 1e-9);
    // Fixed base b: S1 = S2 = b / (2 sin(γ/2)); the optimum is at cos γ = −1/3, 109.47°.
    const double base = 50.0;
    best = 1e9;
    for (int tenth = 100; tenth <= 1700; ++tenth)
    {
        const double gamma = tenth * 0.1 * kDegree;
        const double distance = base / (2.0 * std::sin(gamma / 2.0));
        const double m = planeIntersectionError(distance, distance, gamma, mBeta);
        if (m < best)
        {
            best = m;
            bestAngle = tenth * 0.1;
        }
    }
    EXPECT_NEAR(bestAngle, 109.47, 0.1);
}

/// The network example with its heat map on an nx × ny grid.
static Study networkWithHeatMap(int nx, int ny)
{
    Json json = studyJson("network.json");
    json["heat_map"]["nx"] = nx;
    json["heat_map"]["ny"] = ny;
    return parseStudy(json, "network.json");
}

TEST(DockIntersection, HeatMapIsFiniteWithItsMinimumReported)
{
    const Study study = networkWithHeatMap(60, 40);
    const HeatMap map = heatMap(study, *study.heatMap, 2);
    EXPECT_EQ(map.error.size(), 60u * 40u);
    std::size_t valid = 0;
    for (std::size_t i = 0; i < map.error.size(); ++i)
        if (map.error[i])
        {
            ++valid;
            EXPECT_TRUE(std::isfinite(*map.error[i]));
            EXPECT_GE(*map.error[i], map.bestError);
        }
    EXPECT_GT(valid, map.error.size() / 2);
    EXPECT_GT(map.bestError, 0.0);
}

TEST(DockIntersection, HeatMapIdenticalForAnyNumberOfThreads)
{
    // Each candidate is evaluated with the moving station at that candidate alone (the
    // threads once shared the station list, so a cell could get another thread's position).
    const Study study = networkWithHeatMap(80, 60);
    const HeatMap one = heatMap(study, *study.heatMap, 1);
    for (const int threads : {2, 3, 4})
    {
        const HeatMap many = heatMap(study, *study.heatMap, threads);
        ASSERT_EQ(many.error.size(), one.error.size());
        for (std::size_t i = 0; i < one.error.size(); ++i)
        {
            ASSERT_EQ(many.error[i].has_value(), one.error[i].has_value()) << threads << " threads, cell " << i;
            if (one.error[i])
            {
                ASSERT_EQ(*many.error[i], *one.error[i]) << threads << " threads, cell " << i;
            }
            ASSERT_EQ(many.angle[i], one.angle[i]) << threads << " threads, cell " << i;
        }
        EXPECT_EQ(many.bestError, one.bestError);
        EXPECT_EQ(many.best, one.best);
    }
}

TEST(DockHelmert, ExactCommonPointsRecoverTheTransform)
{
    Similarity truth;
    truth.scale = 1.0003;
    truth.rotation = rotation(0.4, -0.05, 0.02);
    truth.translation = Vec3(12.5, -3.0, 0.7);
    const std::vector<Vec3> local = {Vec3(0, 0, 0), Vec3(20, 1, -2), Vec3(5, 15, 3), Vec3(-7, 4, 9), Vec3(11, -6, 1)};
    for (std::size_t n = 3; n <= local.size(); ++n)
    {
        std::vector<Vec3> from(local.begin(), local.begin() + static_cast<long>(n)), to;
        for (const Vec3& p : from)
            to.push_back(truth.apply(p));
        const auto fit = fitSimilarity(from, to);
        ASSERT_TRUE(fit);
        EXPECT_NEAR(fit->scale, truth.scale, 1e-12);
        EXPECT_LT((fit->rotation - truth.rotation).cwiseAbs().maxCoeff(), 1e-12);
        EXPECT_LT((fit->translation - truth.translation).cwiseAbs().maxCoeff(), 1e-10);
    }
    EXPECT_FALSE(fitSimilarity({Vec3(0, 0, 0), Vec3(1, 1, 1), Vec3(2, 2, 2)}, {Vec3(0, 0, 0), Vec3(1, 1, 1), Vec3(2, 2, 2)}));
}

TEST(DockHelmert, TieErrorFallsAsCommonPointsAreAdded)
{
    const Study study = loadStudy("isolated.json");
    const std::size_t point = 2; // P3 in base 1
    ASSERT_EQ(study.points[point].base, 1);
    std::vector<double> errors, tieErrors;
    for (std::size_t n = 3; n <= study.commonPoints.size(); ++n)
    {
        const MeasurementChain chain(study, point, n);
        const auto J = chain.jacobian();
        errors.push_back(std::sqrt(propagate(J, chain.sources()).covariance.trace()));
        // The tie's own share: the angle errors of the common-point sightings (after the
        // 9 pose/drawing terms and the 4 angles of the point itself).
        const std::vector<ErrorSource> tieSources(chain.sources().begin() + 13, chain.sources().end());
        tieErrors.push_back(std::sqrt(propagate(J.rightCols(J.cols() - 13), tieSources).covariance.trace()));
    }
    ASSERT_GE(errors.size(), 4u);
    for (std::size_t i = 1; i < errors.size(); ++i)
    {
        EXPECT_LE(errors[i], errors[i - 1] * 1.0001) << "with " << i + 3 << " common points";
        EXPECT_LE(tieErrors[i], tieErrors[i - 1] * 1.0001) << "with " << i + 3 << " common points";
    }
    EXPECT_LT(errors.back(), errors.front());
    EXPECT_LT(tieErrors.back(), 0.8 * tieErrors.front());
    std::cout << "tie error sqrt(tr C), mm, 3.." << study.commonPoints.size() << " common points:";
    for (const double e : tieErrors)
        std::cout << " " << e * 1e3;
    std::cout << "; total:";
    for (const double e : errors)
        std::cout << " " << e * 1e3;
    std::cout << "\n";
    // A point in the reference base is not tied at all.
    const MeasurementChain untied(study, 0);
    EXPECT_EQ(untied.sources().size(), 9u + 4u);
}

TEST(DockInput, BadInputNamesTheField)
{
    const Json base = studyJson("network.json");
    {
        Json json = base;
        json["stations"].erase(1);
        const std::string message = parseError(json);
        EXPECT_TRUE(contains(message, "stations")) << message;
        EXPECT_TRUE(contains(message, "at least 2")) << message;
    }
    {
        // Station on top of P1: same horizontal position as the point in the dock.
        Json json = base;
        const Study study = parseStudy(base, "network.json");
        const Vec3 p = toDock(study.pose, study.points[0].drawing);
        json["stations"][0]["position_m"] = {p.x(), p.y(), 1.5};
        const std::string message = parseError(json);
        EXPECT_TRUE(contains(message, "blocks[0].points[0]")) << message;
        EXPECT_TRUE(contains(message, "on top of")) << message;
    }
    {
        // T2 on the line from P1 through T1, farther out: parallel lines of sight.
        Json json = base;
        const Study study = parseStudy(base, "network.json");
        const Vec3 p = toDock(study.pose, study.points[0].drawing);
        const Vec3 far = p + 2.0 * (study.stations[0].position - p);
        json["stations"][1]["position_m"] = {far.x(), far.y(), far.z()};
        json.erase("measured_angles");
        json.erase("heat_map");
        const std::string message = parseError(json);
        EXPECT_TRUE(contains(message, "blocks[0].points[0]")) << message;
        EXPECT_TRUE(contains(message, "parallel")) << message;
    }
    {
        Json json = base;
        json["measured_angles"]["csv"] = "point,station,A_deg,phi_deg\nP1,T1,12.5,-3.1\nP1,T2,abc,-2.0\n";
        const std::string message = parseError(json);
        EXPECT_TRUE(contains(message, ":3")) << message;
        EXPECT_TRUE(contains(message, "A_deg")) << message;
    }
    {
        Json json = base;
        json["measured_angles"]["csv"] = "P1,T1,12.5\n";
        const std::string message = parseError(json);
        EXPECT_TRUE(contains(message, ":1")) << message;
        EXPECT_TRUE(contains(message, "4 columns")) << message;
    }
    {
        Json json = base;
        json["measured_angles"]["csv"] = "P1,T9,12.5,1.0\n";
        const std::string message = parseError(json);
        EXPECT_TRUE(contains(message, "measured_angles.csv:1")) << message;
        EXPECT_TRUE(contains(message, "T9")) << message;
    }
    {
        Json json = base;
        json["instrument"]["delta_T"] = 5; // units belong in the key
        EXPECT_TRUE(contains(parseError(json), "instrument.delta_T")) << parseError(json);
    }
    {
        Json json = base;
        json["instrument"]["delta_T_arcsec"] = -1;
        EXPECT_TRUE(contains(parseError(json), "instrument.delta_T_arcsec")) << parseError(json);
    }
    {
        Json json = studyJson("isolated.json");
        json["station_error"] = {{"limit_mm", {1, 1, 1}}};
        EXPECT_TRUE(contains(parseError(json), "station_error")) << parseError(json);
    }
    {
        Json json = base;
        json["measured_angles"] = {{"csv_file", "no_such_file.csv"}};
        EXPECT_TRUE(contains(parseError(json), "measured_angles.csv_file")) << parseError(json);
    }
    {
        Json json = studyJson("isolated.json");
        json["common_points"] = Json::array({json["common_points"][0], json["common_points"][1]});
        EXPECT_TRUE(contains(parseError(json), "common_points")) << parseError(json);
    }
}

TEST(DockRun, StudiesProduceTheResultFields)
{
    const Domain d = domain();
    ASSERT_EQ(d.id, "dock");
    for (const char* name : {"network.json", "isolated.json"})
    {
        Json json = studyJson(name);
        json["monte_carlo"]["max_trials"] = 200000;
        d.validate(json, name);
        CommandInput input{studyPath(name), json, {}};
        Progress progress;
        const RunOutput out = findCommand(d, "run")->run(input, progress);
        const Json& points = out.result["points"];
        ASSERT_EQ(points.size(), 6u);
        for (const auto& p : points)
        {
            EXPECT_EQ(p["setting_out"].size(), 2u);
            EXPECT_TRUE(p["intersection"].contains("miss_mm"));
            EXPECT_TRUE(p["intersection"]["from_measured_angles"].get<bool>());
            EXPECT_LT(p["deviation"]["norm_mm"].get<double>(), 10.0);
            EXPECT_EQ(p["covariance"]["matrix_mm2"].size(), 3u);
            EXPECT_GE(p["monte_carlo"]["trials"].get<long long>(), 20000);
        }
        if (std::string(name) == "isolated.json")
        {
            // Base 1 in fact stands (20, −15, 5) mm off its given coordinates; the measured
            // Helmert tie over the 8 common points takes that out of its points.
            ASSERT_EQ(out.result["ties"].size(), 1u);
            const Json& tie = out.result["ties"][0];
            EXPECT_EQ(tie["common_points"].size(), 8u);
            EXPECT_NEAR(tie["translation_mm"][0].get<double>(), 20.0, 3.0);
            EXPECT_NEAR(tie["translation_mm"][1].get<double>(), -15.0, 3.0);
            EXPECT_NEAR(tie["translation_mm"][2].get<double>(), 5.0, 3.0);
            EXPECT_LT(tie["rms_residual_mm"].get<double>(), 2.0);
        }
        EXPECT_TRUE(out.result.contains("heat_map"));
        EXPECT_EQ(out.result["heat_map"]["error_mm"].size(), 200u);
        EXPECT_EQ(out.result.dump().find("NaN"), std::string::npos);
        EXPECT_EQ(out.scenes.size(), 1u);
        EXPECT_GE(out.figures.size(), 2u);
        for (const auto& figure : out.figures)
            for (const auto& series : figure.series)
                for (std::size_t i = 0; i < series.y.size(); ++i)
                    EXPECT_TRUE(std::isfinite(series.x[i]) && std::isfinite(series.y[i])) << figure.id;
    }
}

TEST(DockInput, MeasuredAnglesFromACsvFileNextToTheStudy)
{
    const auto dir = verstak::test::scratchFolder() / "angles_csv";
    std::filesystem::create_directories(dir);
    Json json = studyJson("network.json");
    const std::string csv = json["measured_angles"]["csv"].get<std::string>();
    std::ofstream(dir / "angles.csv") << csv;
    json["measured_angles"] = {{"csv_file", "angles.csv"}};
    const Study fromFile = parseStudy(json, (dir / "study.json").string());
    const Study inline_ = loadStudy("network.json");
    ASSERT_EQ(fromFile.measured.size(), inline_.measured.size());
    for (std::size_t i = 0; i < inline_.measured.size(); ++i)
        EXPECT_EQ(fromFile.measured[i].angles.azimuth, inline_.measured[i].angles.azimuth);
    // A bad row names the file and its line.
    std::ofstream(dir / "angles.csv") << csv << "P1,T1,1.0,95\n";
    try
    {
        parseStudy(json, (dir / "study.json").string());
        ADD_FAILURE() << "expected an InputError";
    }
    catch (const InputError& error)
    {
        const std::string text = error.what();
        EXPECT_TRUE(contains(text, "angles.csv:" + std::to_string(std::count(csv.begin(), csv.end(), '\n') + 1))) << text;
        EXPECT_TRUE(contains(text, "phi_deg")) << text;
    }
    std::filesystem::remove_all(dir);
}

using dock_test::csvError;

TEST(DockInput, MeasuredAnglesCsvDialects)
{
    // The same two rows written with ',', ';' + decimal comma, tab + decimal comma, with a
    // BOM, a header in other case, comments, blank lines and an explicit '+' sign.
    const std::vector<std::string> dialects = {
        "point,station,A_deg,phi_deg\nP1,T1,41.94760301,-8.48139571\nP1,T2,-73.59952635,+6.5\n",
        "# measured 2026-12-13\n\nPOINT;Station;a_deg;PHI_DEG\nP1;T1;41,94760301;-8,48139571\r\nP1;T2;-73,59952635;6,5\n",
        "\xEF\xBB\xBFP1\tT1\t41,94760301\t-8.48139571\n# second instrument\nP1\tT2\t-73.59952635\t6,5\n",
    };
    for (const auto& text : dialects)
    {
        const auto rows = parseMeasuredAnglesCsv(text, "angles.csv");
        ASSERT_EQ(rows.size(), 2u) << text;
        EXPECT_EQ(rows[0].point, "P1");
        EXPECT_EQ(rows[0].station, "T1");
        EXPECT_EQ(rows[1].station, "T2");
        EXPECT_NEAR(rows[0].angles.azimuth, 41.94760301 * kDegree, 1e-15);
        EXPECT_NEAR(rows[0].angles.elevation, -8.48139571 * kDegree, 1e-15);
        EXPECT_NEAR(rows[1].angles.azimuth, -73.59952635 * kDegree, 1e-15);
        EXPECT_NEAR(rows[1].angles.elevation, 6.5 * kDegree, 1e-15);
    }
}

TEST(DockInput, MalformedMeasuredAnglesCsvNamesLineAndColumn)
{
    struct Case
    {
        std::string text;
        std::vector<std::string> expected; ///< parts of the message
    };
    const std::vector<Case> cases = {
        // line 3 is the bad one: the header and a comment come first
        {"point,station,A_deg,phi_deg\n# x\nP1,T1,12.5x,-3.1\n", {"angles.csv:3", "A_deg", "12.5x"}},
        {"P1;T1;12,5;\n", {"angles.csv:1", "phi_deg", "''"}},
        {"P1,T1,12,5,-3,1\n", {"angles.csv:1", "found 6", "';' or tab"}},
        {"P1;T1;12.5\n", {"angles.csv:1", "4 columns", "';'"}},
        {"P1,T1,12.5,-3.1\nP2;T1;12.5;-3.1\n", {"angles.csv:2", "found 1"}}, // the first row fixed the delimiter
        {"point,station,azimut,phi_deg\nP1,T1,1,2\n", {"angles.csv:1", "header column 3", "azimut", "A/azimuth/hz"}},
        {"P1,,12.5,-3.1\n", {"angles.csv:1", "station: empty name"}},
        {"P1,T1,12.5,-91\n", {"angles.csv:1", "phi_deg", "±90°"}},
        {"P1,T1,nan,1\n", {"angles.csv:1", "A_deg", "nan"}},
        {"P1,T1,1e999,1\n", {"angles.csv:1", "A_deg"}},
    };
    for (const auto& c : cases)
    {
        const std::string message = csvError(c.text);
        for (const auto& part : c.expected)
            EXPECT_TRUE(contains(message, part)) << "'" << part << "' not in: " << message;
    }
    // Only comments and a header: no rows, and no error.
    EXPECT_TRUE(parseMeasuredAnglesCsv("# nothing yet\npoint,station,A_deg,phi_deg\n", "angles.csv").empty());
}
