// Dock field conventions and the run around them: the same angles written as A/φ,
// surveying azimuth/zenith, DMS in both notations and gon give the same point; curvature
// and refraction; a turned and shifted isolated base; grid coordinates; points never
// measured; the station subset; the plausibility check naming the likely cause; the CSV
// messages.
#include "dock_synthetic.h"

#include "common/error.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>

using namespace dock_test;

namespace {

bool contains(const std::string& text, const std::string& part)
{
    return text.find(part) != std::string::npos;
}

std::string studyError(const Json& json)
{
    try
    {
        parseStudy(json, "test.json");
    }
    catch (const InputError& error)
    {
        return error.what();
    }
    return "(no error)";
}

std::string dmsSpaced(double degrees)
{
    const double a = std::abs(degrees);
    const int d = static_cast<int>(a);
    const int m = static_cast<int>((a - d) * 60.0);
    const double s = (a - d - m / 60.0) * 3600.0;
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%s%d %d %.9f", degrees < 0 ? "-" : "", d, m, s);
    return buffer;
}

std::string dmsMarked(double degrees)
{
    std::string text = dmsSpaced(degrees);
    const auto first = text.find(' ');
    text.replace(first, 1, "°");
    const auto second = text.find(' ');
    text.replace(second, 1, "'");
    return text + "\"";
}

Json runJson(const Json& json)
{
    Progress progress;
    const Study study = parseStudy(json, "test.json");
    return makeRunOutput(study, runStudy(study, progress)).result;
}

Json studyWith(const Json& json, const std::string& csvText)
{
    Json s = json;
    s["measured_angles"] = {{"csv", csvText}};
    return s;
}

} // namespace

TEST(DockConventions, AnglesParseInEveryNotation)
{
    const double pi = std::numbers::pi;
    EXPECT_NEAR(parseAngle("43°49'53.63\"", AngleUnit::Degree, false, "x", "A"), (43 + 49 / 60.0 + 53.63 / 3600) * kDegree, 1e-15);
    EXPECT_NEAR(parseAngle("43 49 53.63", AngleUnit::Degree, false, "x", "A"), (43 + 49 / 60.0 + 53.63 / 3600) * kDegree, 1e-15);
    EXPECT_NEAR(parseAngle("43°49′53,63″", AngleUnit::Degree, true, "x", "A"), (43 + 49 / 60.0 + 53.63 / 3600) * kDegree, 1e-15);
    EXPECT_NEAR(parseAngle("-0 30", AngleUnit::Degree, false, "x", "A"), -0.5 * kDegree, 1e-15);
    EXPECT_NEAR(parseAngle("100", AngleUnit::Gon, false, "x", "A"), pi / 2, 1e-15);
    EXPECT_NEAR(parseAngle("399,9999", AngleUnit::Gon, true, "x", "A"), 399.9999 * pi / 200, 1e-15);
    for (const char* bad : {"43 61 0", "43 10 60", "43.5 10", "43 -10 5", "1 2 3 4", "", "abc"})
        EXPECT_THROW(parseAngle(bad, AngleUnit::Degree, false, "x", "A"), InputError) << bad;
    EXPECT_THROW(parseAngle("43 10 5", AngleUnit::Gon, false, "x", "A"), InputError);
    EXPECT_EQ(formatDms((43 + 49 / 60.0 + 53.63 / 3600) * kDegree), "43°49′53.63″");
    EXPECT_EQ(formatDms(359.999999 * kDegree), "360°00′00.00″");
    EXPECT_EQ(formatDms(-(1 + 2 / 60.0 + 3.5 / 3600) * kDegree), "-1°02′03.50″");
    for (double A : {-3.0, -1.0, 0.0, 0.4, 2.0, 3.1})
    {
        EXPECT_NEAR(wrapAngle(toAzimuth(fromAzimuth(A, HorizontalKind::SurveyAzimuth), HorizontalKind::SurveyAzimuth) - A), 0, 1e-15);
        EXPECT_NEAR(wrapAngle(toAzimuth(fromAzimuth(A, HorizontalKind::Circle, 1.3), HorizontalKind::Circle, 1.3) - A), 0, 1e-15);
    }
}

TEST(DockConventions, EveryConventionGivesTheSamePoint)
{
    const Json base = network(3, 5, 5.0);
    std::mt19937_64 random(3);
    const Study truth = parseStudy(base, "test.json");
    const std::vector<TrueSighting> list = sightings(truth, &random);
    using Writer = std::function<std::string(const TrueSighting&)>;
    const double pi = std::numbers::pi;
    auto survey = [&](double A) { return fromAzimuth(A, HorizontalKind::SurveyAzimuth) / kDegree; };
    struct Variant
    {
        std::string header;
        Writer row;
        Json format;
    };
    const std::vector<Variant> variants = {
        {"point,station,A_deg,phi_deg", [](const TrueSighting& s) { return number(s.azimuth / kDegree) + "," + number(s.elevation / kDegree); }, {}},
        {"station;point;zenith_deg;azimuth_deg",
         [&](const TrueSighting& s) { return number(90.0 - s.elevation / kDegree) + ";" + number(survey(s.azimuth)); }, {}},
        {"point,station,azimuth_dms,zenith_dms",
         [&](const TrueSighting& s) { return dmsMarked(survey(s.azimuth)) + "," + dmsMarked(90.0 - s.elevation / kDegree); }, {}},
        {"point\tstation\tA\tphi", [](const TrueSighting& s) { return dmsSpaced(s.azimuth / kDegree) + "\t" + dmsSpaced(s.elevation / kDegree); }, {}},
        {"point;station;azimuth_gon;v_gon",
         [&](const TrueSighting& s) { return number(survey(s.azimuth) / 0.9) + ";" + number((pi / 2 - s.elevation) / pi * 200); }, {}},
        // No header: the study says how to read the columns.
        {"", [&](const TrueSighting& s) { return number(survey(s.azimuth) / 0.9) + "," + number((pi / 2 - s.elevation) / pi * 200); },
         {{"horizontal", "azimuth"}, {"vertical", "zenith"}, {"horizontal_unit", "gon"}, {"vertical_unit", "gon"}}},
    };
    std::vector<std::vector<Vec3>> answers;
    for (const auto& v : variants)
    {
        const char separator = v.header.find(';') != std::string::npos ? ';' : v.header.find('\t') != std::string::npos ? '\t' : ',';
        std::string text = v.header.empty() ? "" : v.header + "\n";
        for (const auto& s : list)
        {
            const bool stationFirst = v.header.rfind("station", 0) == 0;
            text += (stationFirst ? s.station : s.point) + separator + (stationFirst ? s.point : s.station) + separator +
                    v.row(s) + "\n";
        }
        Json json = studyWith(base, text);
        for (const auto& [key, value] : v.format.items())
            json["measured_angles"][key] = value;
        const Study study = parseStudy(json, "test.json");
        const Solved s = solve(study);
        std::vector<Vec3> points;
        for (const auto& t : s.targets)
            points.push_back(minimumDistancePoint(study, t.sightings, RayWeighting::Equal)->point);
        for (const auto& p : s.adjustment.points)
            points.push_back(p.position);
        answers.push_back(points);
    }
    for (std::size_t v = 1; v < answers.size(); ++v)
        for (std::size_t i = 0; i < answers[0].size(); ++i)
            EXPECT_LT((answers[v][i] - answers[0][i]).norm(), 1e-9) << variants[v].header << " point " << i;
}

TEST(DockConventions, CurvatureAndRefractionCorrection)
{
    // Long sights (300–700 m) read with refraction k = 0.13: corrected, the intersection is
    // the true point; uncorrected, it is low by about (1 − k)ρ²/2R.
    Json json = network(3, 1, 1.0);
    for (auto& s : json["stations"])
        for (int a = 0; a < 2; ++a)
            s["position_m"][a] = s["position_m"][a].get<double>() * 8.0;
    Study study = parseStudy(json, "test.json");
    const double c = (1.0 - 0.13) / (2.0 * 6'371'000.0);
    std::vector<TrueSighting> list = sightings(study, nullptr);
    for (auto& s : list)
    {
        const Vec3 d = study.points[0].drawing - study.stations[findStationIndex(study, s.station)].position;
        const double rho = std::hypot(d.x(), d.y());
        s.elevation = std::atan2(d.z() - c * rho * rho, rho);
    }
    json["solution"] = {{"refraction", {{"enabled", true}, {"k", 0.13}}}};
    json["measured_angles"] = {{"csv", csv(list)}};
    const Study corrected = parseStudy(json, "test.json");
    const Solved s = solve(corrected);
    EXPECT_LT((s.adjustment.points[0].position - corrected.points[0].drawing).norm(), 1e-9);
    EXPECT_LT((minimumDistancePoint(corrected, s.targets[0].sightings, RayWeighting::InverseDistanceSquared)->point -
               corrected.points[0].drawing).norm(), 1e-9);
    EXPECT_LT((planeTrigPoint(corrected, s.targets[0].sightings)->point - corrected.points[0].drawing).norm(), 1e-9);
    json["solution"]["refraction"]["enabled"] = false;
    const Study plain = parseStudy(json, "test.json");
    const double low = solve(plain).adjustment.points[0].position.z() - plain.points[0].drawing.z();
    EXPECT_LT(low, -0.5 * c * 480.0 * 480.0);
    EXPECT_GT(low, -1.5 * c * 480.0 * 480.0);
}

TEST(DockConventions, TurnedAndShiftedIsolatedBase)
{
    // The equivalent network: four stations in the dock frame.
    const Json net = network(4, 6, 5.0);
    const Study network4 = parseStudy(net, "test.json");
    // Base 1 (T3, T4) in its own frame, turned by 7.5° (and 0.4° of roll) and 35 m away.
    Similarity frame;
    frame.rotation = rotation(7.5 * kDegree, 0.0, 0.4 * kDegree);
    frame.translation = Vec3(35.0, -22.0, 1.2);
    Json iso = net;
    iso["approach"] = "isolated";
    for (std::size_t k = 0; k < 4; ++k)
    {
        const Vec3 dock(net["stations"][k]["position_m"][0].get<double>(), net["stations"][k]["position_m"][1].get<double>(),
                        net["stations"][k]["position_m"][2].get<double>());
        const int base = k < 2 ? 0 : 1;
        const Vec3 local = base == 0 ? dock : frame.applyInverse(dock);
        iso["stations"][k] = {{"name", net["stations"][k]["name"]}, {"position_m", {local.x(), local.y(), local.z()}}, {"base", base}};
    }
    for (std::size_t i = 0; i < 6; ++i)
        iso["blocks"][0]["points"][i]["base"] = i % 2;
    iso["common_points"] = Json::array();
    const Vec3 marks[] = {Vec3(-20, 0, -3), Vec3(20, 5, -3), Vec3(0, -15, 4), Vec3(5, 15, 2), Vec3(-5, 3, 6)};
    for (int m = 0; m < 5; ++m)
        iso["common_points"].push_back({{"name", "C" + std::to_string(m + 1)}, {"position_m", {marks[m].x(), marks[m].y(), marks[m].z()}}});
    // Exact readings: base 0 in the dock frame, base 1 in its own.
    std::string text = "point,station,A_deg,phi_deg\n";
    std::string netText = text;
    auto read = [&](const std::string& point, std::size_t k, const Vec3& target, bool own) {
        const Vec3 station = own ? Vec3(iso["stations"][k]["position_m"][0].get<double>(), iso["stations"][k]["position_m"][1].get<double>(),
                                        iso["stations"][k]["position_m"][2].get<double>())
                                 : network4.stations[k].position;
        const Vec3 seen = own && k >= 2 ? frame.applyInverse(target) : target;
        const SightAngles a = sightAngles(station, seen);
        return point + "," + network4.stations[k].name + "," + number(a.azimuth / kDegree) + "," + number(a.elevation / kDegree) + "\n";
    };
    for (std::size_t i = 0; i < 6; ++i)
        for (std::size_t k = 0; k < 4; ++k)
        {
            const Vec3 p = network4.points[i].drawing;
            netText += read(network4.points[i].name, k, p, false);
            if (static_cast<int>(k / 2) == static_cast<int>(i % 2))
                text += read(network4.points[i].name, k, p, true);
        }
    for (int m = 0; m < 5; ++m)
        for (std::size_t k = 0; k < 4; ++k)
            text += read("C" + std::to_string(m + 1), k, marks[m], true);
    iso["measured_angles"] = {{"csv", text}};
    const Json netRun = runJson(studyWith(net, netText));
    const Json isoRun = runJson(iso);
    for (std::size_t i = 0; i < 6; ++i)
    {
        const Json& a = netRun["points"][i];
        const Json& b = isoRun["points"][i];
        ASSERT_TRUE(b["measured"].get<bool>());
        for (const char* axis : {"x_m", "y_m", "z_m"})
            EXPECT_NEAR(b["intersection"][axis].get<double>(), a["intersection"][axis].get<double>(), 1e-9)
                << b["name"] << " " << axis;
        // Setting-out: a station of base 1 sets the angles of the point as its frame sees it.
        for (std::size_t s = 0; s < b["setting_out"].size(); ++s)
        {
            const std::string station = b["setting_out"][s]["station"];
            const std::size_t k = findStationIndex(network4, station);
            const Vec3 p = network4.points[i].drawing;
            const Vec3 local(iso["stations"][k]["position_m"][0].get<double>(), iso["stations"][k]["position_m"][1].get<double>(),
                             iso["stations"][k]["position_m"][2].get<double>());
            const SightAngles expected = sightAngles(local, k >= 2 ? frame.applyInverse(p) : p);
            EXPECT_NEAR(b["setting_out"][s]["A_deg"].get<double>(), expected.azimuth / kDegree, 1e-9) << station;
            EXPECT_NEAR(b["setting_out"][s]["phi_deg"].get<double>(), expected.elevation / kDegree, 1e-9) << station;
            if (k >= 2) // and not the dock-frame azimuth (the defect): they differ by about the turn
            {
                EXPECT_GT(std::abs(expected.azimuth - sightAngles(network4.stations[k].position, p).azimuth), 5 * kDegree);
            }
        }
    }
    ASSERT_EQ(isoRun["ties"].size(), 1u);
    EXPECT_NEAR(isoRun["ties"][0]["translation_mm"][0].get<double>(), 35000.0, 1e-5);
    EXPECT_NEAR(isoRun["ties"][0]["rotation_arcsec"].get<double>(), Eigen::AngleAxisd(frame.rotation).angle() / kArcSecond, 1e-5);
}

TEST(DockConventions, GridCoordinatesKeepTheTenthOfAMillimetre)
{
    Json json = network(3, 4, 5.0);
    const Vec3 shift(150'000.0, 6'200'000.0, 12.0);
    for (auto& s : json["stations"])
        for (int a = 0; a < 3; ++a)
            s["position_m"][a] = s["position_m"][a].get<double>() + shift(a);
    json["pose"] = {{"a_m", shift.x()}, {"b_m", shift.y()}, {"c_m", shift.z()}};
    Study study = parseStudy(json, "test.json");
    std::vector<TrueSighting> list = sightings(study, nullptr);
    json["measured_angles"] = {{"csv", csv(list)}};
    study = parseStudy(json, "test.json");
    Progress progress;
    const RunOutput out = makeRunOutput(study, runStudy(study, progress));
    const Json& p = out.result["points"][0];
    const Vec3 truth = toDock(study.pose, study.points[0].drawing);
    EXPECT_NEAR(p["intersection"]["x_m"].get<double>(), truth.x(), 1e-7);
    EXPECT_NEAR(p["intersection"]["y_m"].get<double>(), truth.y(), 1e-7);
    EXPECT_LT(p["deviation"]["norm_mm"].get<double>(), 1e-4);
    // The table keeps four decimals of the metre.
    const auto results = std::find_if(out.tables.begin(), out.tables.end(), [](const Table& t) { return t.id == "results"; });
    ASSERT_NE(results, out.tables.end());
    char expected[64];
    std::snprintf(expected, sizeof expected, "%.4f", truth.y());
    EXPECT_EQ(results->rows[0][2], expected);
    // The 3D scene is drawn about a local origin: no coordinate of it is grid-sized.
    const Vec3 origin(out.result["scene_origin_m"][0].get<double>(), out.result["scene_origin_m"][1].get<double>(), 0.0);
    EXPECT_NEAR(origin.x(), 150'000.0, 100.0);
    EXPECT_NEAR(origin.y(), 6'200'000.0, 100.0);
    for (const auto& set : out.scenes[0].scalarPoints)
        for (const auto& q : set.points)
            EXPECT_LT(std::abs(q[0]) + std::abs(q[1]), 1000.0);
    EXPECT_NE(out.scenes[0].axisLabels[0].find("150000"), std::string::npos) << out.scenes[0].axisLabels[0];
}

TEST(DockConventions, PointsNeverMeasuredAreNotMeasured)
{
    Json json = loadJsonFile(std::string(VERSTAK_SOURCE_DIR) + "/resources/studies/dock/network.json");
    json["monte_carlo"]["max_trials"] = 20000;
    // P2 only from T1, P3 not at all.
    std::string text;
    for (const char* line : {"point,station,A_deg,phi_deg", "P1,T1,41.94760301,-8.48139571",
                                    "P1,T2,-73.59952635,-6.45598504", "P2,T1,29.34873226,-6.24008898"})
        text += std::string(line) + "\n";
    json["measured_angles"] = {{"csv", text}};
    const Study study = parseStudy(json, "network.json");
    Progress progress;
    const RunOutput out = makeRunOutput(study, runStudy(study, progress));
    const Json& points = out.result["points"];
    EXPECT_TRUE(points[0]["measured"].get<bool>());
    for (std::size_t i = 1; i < points.size(); ++i)
    {
        EXPECT_FALSE(points[i]["measured"].get<bool>());
        EXPECT_EQ(points[i]["deviation"]["status"], "not measured");
        EXPECT_FALSE(points[i]["deviation"].contains("d_mm"));
        EXPECT_FALSE(points[i]["intersection"].contains("x_m"));
    }
    EXPECT_EQ(points[1]["sightings"].get<int>(), 1);
    const auto results = std::find_if(out.tables.begin(), out.tables.end(), [](const Table& t) { return t.id == "results"; });
    ASSERT_NE(results, out.tables.end());
    const auto deviations = std::find_if(out.tables.begin(), out.tables.end(), [](const Table& t) { return t.id == "deviations"; });
    ASSERT_NE(deviations, out.tables.end());
    for (std::size_t i = 1; i < results->rows.size(); ++i)
    {
        EXPECT_EQ(results->rows[i][1], "not measured");
        EXPECT_EQ(results->rows[i][8], "not measured"); // |d|
        EXPECT_EQ(deviations->rows[i][1], "not measured");
    }
    // In the 3D view: grey (no value) and labelled so.
    const auto& set = out.scenes[0].scalarPoints[0];
    EXPECT_TRUE(std::isfinite(set.values[0]));
    EXPECT_FALSE(std::isfinite(set.values[2]));
    EXPECT_EQ(set.labels[2], "P3 (not measured)");
    EXPECT_NE(out.result["warnings"].dump().find("P2: measured from 1 station only"), std::string::npos);
}

TEST(DockConventions, StationSubsetLeavesTheOtherRowsUnused)
{
    Json json = network(4, 3, 5.0);
    Study study = parseStudy(json, "test.json");
    std::mt19937_64 random(9);
    const std::string text = csv(sightings(study, &random));
    json["blocks"][0]["points"][1]["stations"] = {"T1", "T3", "T4"};
    json["measured_angles"] = {{"csv", text}};
    study = parseStudy(json, "test.json"); // the T2 row of P2 is no error
    const Solved s = solve(study);
    EXPECT_EQ(s.targets[1].sightings.size(), 3u);
    ASSERT_EQ(s.targets[1].excluded.size(), 1u);
    EXPECT_EQ(study.measured[s.targets[1].excluded[0]].station, "T2");
    EXPECT_EQ(s.targets[0].sightings.size(), 4u);
    EXPECT_EQ(s.adjustment.observations.size(), 2u * (4 + 3 + 4));
}

TEST(DockConventions, PlausibilityNamesTheLikelyCause)
{
    const Json base = loadJsonFile(std::string(VERSTAK_SOURCE_DIR) + "/resources/studies/dock/network.json");
    const Study study = parseStudy(base, "network.json");
    auto issuesOf = [](const Json& json) { return checkPlausibility(parseStudy(json, "network.json")); };
    EXPECT_TRUE(issuesOf(base).empty());
    // The file's angles pasted as surveying azimuths and zenith angles, read as A and φ.
    auto rewrite = [&](const std::function<std::pair<double, double>(const MeasuredAngle&)>& f) {
        std::string text = "point,station,A_deg,phi_deg\n";
        for (const auto& row : study.measured)
        {
            const auto [h, v] = f(row);
            text += row.point + "," + row.station + "," + number(h / kDegree) + "," + number(v / kDegree) + "\n";
        }
        return studyWith(base, text);
    };
    const auto azimuths = issuesOf(rewrite([](const MeasuredAngle& r) {
        return std::pair{fromAzimuth(r.angles.azimuth, HorizontalKind::SurveyAzimuth), r.angles.elevation};
    }));
    ASSERT_FALSE(azimuths.empty());
    EXPECT_TRUE(contains(azimuths[0].cause, "surveying azimuths")) << azimuths[0].problem << " / " << azimuths[0].cause;
    // Zenith angles read as elevations: looking down they cannot be, and the message says why.
    try
    {
        parseStudy(rewrite([](const MeasuredAngle& r) {
                       return std::pair{r.angles.azimuth, std::numbers::pi / 2 - r.angles.elevation};
                   }),
                   "network.json");
        ADD_FAILURE() << "zenith angles of 95–108° read as elevations";
    }
    catch (const InputError& e)
    {
        EXPECT_TRUE(contains(e.what(), "a zenith angle? read the column as zenith")) << e.what();
    }
    // Looking up (points above the stations) they can: the plausibility check finds them.
    {
        Json up = network(3, 6, 5.0);
        for (auto& s : up["stations"])
            s["position_m"][2] = -12.0;
        const Study upStudy = parseStudy(up, "up.json");
        std::string text = "point,station,A_deg,phi_deg\n";
        for (const auto& s : sightings(upStudy, nullptr))
            text += s.point + "," + s.station + "," + number(s.azimuth / kDegree) + "," +
                    number(90.0 - s.elevation / kDegree) + "\n";
        const auto zeniths = checkPlausibility(parseStudy(studyWith(up, text), "up.json"));
        ASSERT_FALSE(zeniths.empty());
        EXPECT_TRUE(contains(zeniths[0].cause, "zenith angles")) << zeniths[0].problem << " / " << zeniths[0].cause;
    }
    // Two rows swapped: P3 and P4 from T2.
    const auto& rows = study.measured;
    std::size_t p3 = 0, p4 = 0;
    for (std::size_t r = 0; r < rows.size(); ++r)
    {
        p3 = rows[r].point == "P3" && rows[r].station == "T2" ? r : p3;
        p4 = rows[r].point == "P4" && rows[r].station == "T2" ? r : p4;
    }
    const auto swapped = issuesOf(rewrite([&](const MeasuredAngle& r) {
        const MeasuredAngle& use = &r == &study.measured[p3] ? study.measured[p4] : &r == &study.measured[p4] ? study.measured[p3] : r;
        return std::pair{use.angles.azimuth, use.angles.elevation};
    }));
    ASSERT_FALSE(swapped.empty());
    bool named = false;
    for (const auto& issue : swapped)
        named = named || (contains(issue.cause, "swapped") && contains(issue.cause, "P3") && contains(issue.cause, "P4"));
    EXPECT_TRUE(named) << swapped[0].subject << ": " << swapped[0].problem << " / " << swapped[0].cause;
    // A run says so in its warnings.
    Json run = rewrite([](const MeasuredAngle& r) {
        return std::pair{fromAzimuth(r.angles.azimuth, HorizontalKind::SurveyAzimuth), r.angles.elevation};
    });
    run["monte_carlo"]["max_trials"] = 10000;
    run.erase("heat_map");
    const Json result = runJson(run);
    EXPECT_NE(result["warnings"].dump().find("IMPLAUSIBLE"), std::string::npos);
    ASSERT_FALSE(result["plausibility"].empty());
}

TEST(DockConventions, CsvMessages)
{
    const Json base = loadJsonFile(std::string(VERSTAK_SOURCE_DIR) + "/resources/studies/dock/network.json");
    {
        const std::string message = studyError(studyWith(base, "P1,S9,12.5,1.0\n"));
        EXPECT_TRUE(contains(message, "no station 'S9'")) << message;
        EXPECT_TRUE(contains(message, "measured_angles.csv:1")) << message;
    }
    {
        const std::string message = studyError(studyWith(base, "P9,T1,12.5,1.0\n"));
        EXPECT_TRUE(contains(message, "no point 'P9'")) << message;
    }
    {
        // A trailing delimiter is not a decimal comma.
        const std::string message = csvError("P1,T1,12.5,-3.1,\n");
        EXPECT_TRUE(contains(message, "trailing ','")) << message;
        EXPECT_FALSE(contains(message, "decimal")) << message;
    }
    {
        const std::string message = csvError("P1;T1;12,5;-3,1;;\n");
        EXPECT_TRUE(contains(message, "trailing ';'")) << message;
    }
    {
        // A header with its columns swapped is a header, and read by its names.
        const auto rows = parseMeasuredAnglesCsv("station,point,phi_deg,A_deg\nT1,P1,-3.5,12.25\n", "angles.csv");
        ASSERT_EQ(rows.size(), 1u);
        EXPECT_EQ(rows[0].point, "P1");
        EXPECT_EQ(rows[0].station, "T1");
        EXPECT_NEAR(rows[0].angles.azimuth, 12.25 * kDegree, 1e-15);
        EXPECT_NEAR(rows[0].angles.elevation, -3.5 * kDegree, 1e-15);
    }
    {
        const std::string message = csvError("point,station,A_deg,azimut\nP1,T1,1,2\n");
        EXPECT_TRUE(contains(message, "header column 4")) << message;
        EXPECT_TRUE(contains(message, "azimut")) << message;
    }
    {
        const std::string message = csvError("point,station,A_deg,A_gon\n");
        EXPECT_TRUE(contains(message, "second horizontal")) << message;
    }
    {
        const std::string message = csvError("point,station,hz_gon,zenith_gon\nP1,T1,100,210\n");
        EXPECT_TRUE(contains(message, "zenith")) << message;
        EXPECT_TRUE(contains(message, "200 gon")) << message;
    }
    {
        // Circle readings need a backsight.
        const std::string message = studyError(studyWith(base, "point,station,hz_deg,phi_deg\nP1,T1,10,-8\nP1,T2,20,-6\n"));
        EXPECT_TRUE(contains(message, "backsight")) << message;
    }
}
