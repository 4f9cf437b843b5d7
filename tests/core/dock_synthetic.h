// Synthetic Dock studies for the tests: a network of stations around a set of points,
// measured angles generated from the true geometry with chosen errors, written in any of
// the field conventions.
#pragma once

#include "common/error.h"
#include "dock/adjustment.h"
#include "dock/run.h"
#include "dock/sightings.h"
#include "dock/study.h"
#include "io/json.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace dock_test {

using namespace verstak;
using namespace verstak::dock;

inline constexpr double kDegree = std::numbers::pi / 180.0;
inline constexpr double kArcSecond = kDegree / 3600.0;

/// `stations` on a circle of radius 60 m around the origin at heights 1.5 m, `points` on
/// a 24 × 16 × 8 m block about the origin; every station sights every point. δT normal
/// (σ = limit/3), station errors normal with the given limits (mm).
inline Json network(int stations, int points, double deltaT = 6.0, Vec3 stationLimitMm = Vec3::Zero())
{
    Json s = {{"verstak", 1}, {"domain", "dock"}, {"name", "synthetic network"}};
    Json list = Json::array();
    for (int k = 0; k < stations; ++k)
    {
        const double angle = 2.0 * std::numbers::pi * (k + 0.25) / stations;
        list.push_back({{"name", "T" + std::to_string(k + 1)},
                        {"position_m", {60.0 * std::cos(angle), 60.0 * std::sin(angle), 1.5 + 0.3 * k}}});
    }
    s["stations"] = list;
    Json pts = Json::array();
    for (int i = 0; i < points; ++i)
    {
        // A spread of points over the block (a deterministic low-discrepancy pattern).
        const double u = std::fmod(0.618034 * (i + 1), 1.0), v = std::fmod(0.7548777 * (i + 1), 1.0),
                     w = std::fmod(0.5698403 * (i + 1), 1.0);
        pts.push_back({{"name", "P" + std::to_string(i + 1)},
                       {"drawing_m", {-12.0 + 24.0 * u, -8.0 + 16.0 * v, -4.0 + 8.0 * w}}});
    }
    s["blocks"] = Json::array({{{"name", "block"}, {"points", pts}}});
    s["instrument"] = {{"delta_T_arcsec", deltaT}, {"distribution", "normal"}};
    if (!stationLimitMm.isZero())
        s["station_error"] = {{"limit_mm", {stationLimitMm.x(), stationLimitMm.y(), stationLimitMm.z()}},
                              {"distribution", "normal"}};
    s["monte_carlo"] = {{"max_trials", 10000}};
    return s;
}

/// The InputError message of reading `text` as measured angles, or "(no error)".
inline std::string csvError(const std::string& text)
{
    try
    {
        parseMeasuredAnglesCsv(text, "angles.csv");
    }
    catch (const InputError& error)
    {
        return error.what();
    }
    return "(no error)";
}

inline std::string number(double value)
{
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.12f", value);
    return buffer;
}

/// One measured sighting before it is written: station, point (or backsight target), the
/// true A and φ (rad).
struct TrueSighting
{
    std::string point, station;
    double azimuth = 0.0, elevation = 0.0;
};

/// The true angles of every (point, station) of a parsed study, with station errors
/// (the instruments stand at T + ΔT while the study gives T) and angle errors drawn
/// from `random` (σ from the study), and optional backsights between consecutive stations.
inline std::vector<TrueSighting> sightings(const Study& study, std::mt19937_64* random, bool backsights = false)
{
    std::normal_distribution<double> normal(0.0, 1.0);
    const double sigma = study.errors.angle / 3.0;
    std::vector<Vec3> actual;
    for (const auto& s : study.stations)
    {
        Vec3 p = s.position;
        if (random)
            for (int a = 0; a < 3; ++a)
                p(a) += study.errors.station(a) / 3.0 * normal(*random);
        actual.push_back(p);
    }
    std::vector<TrueSighting> list;
    auto add = [&](const std::string& point, std::size_t k, const Vec3& target) {
        SightAngles a = sightAngles(actual[k], target);
        if (random)
        {
            a.azimuth += sigma * normal(*random);
            a.elevation += sigma * normal(*random);
        }
        list.push_back({point, study.stations[k].name, a.azimuth, a.elevation});
    };
    for (const auto& p : study.points)
        for (const std::size_t k : p.stations)
            add(p.name, k, toDock(study.pose, p.drawing));
    if (backsights)
        for (std::size_t k = 0; k < study.stations.size(); ++k)
        {
            const std::size_t next = (k + 1) % study.stations.size();
            add(study.stations[next].name, k, actual[next]);
        }
    return list;
}

/// Write sightings as CSV rows "point,station,A_deg,phi_deg" (header included).
inline std::string csv(const std::vector<TrueSighting>& list)
{
    std::string text = "point,station,A_deg,phi_deg\n";
    for (const auto& s : list)
        text += s.point + "," + s.station + "," + number(s.azimuth / kDegree) + "," + number(s.elevation / kDegree) + "\n";
    return text;
}

/// The points of a study as the run's preliminary steps and the adjustment see them.
struct Solved
{
    std::vector<MeasuredTarget> targets;
    std::vector<std::optional<double>> orientations;
    std::vector<BaseTie> ties;
    Study study; ///< with the measured base frames
    Adjustment adjustment;
};

inline Solved solve(const Study& input)
{
    Solved s;
    s.study = input;
    s.orientations = circleOrientations(s.study);
    s.targets = measuredTargets(s.study, s.orientations);
    std::vector<std::string> warnings;
    s.ties = measuredTies(s.study, s.targets, warnings);
    for (const auto& tie : s.ties)
        s.study.baseFrames[static_cast<std::size_t>(tie.base)] = tie.transform;
    AdjustmentStart start;
    start.orientations = s.orientations;
    start.baseFrames = s.study.baseFrames;
    start.targets = s.targets;
    for (const auto& t : s.targets)
    {
        std::optional<Vec3> point;
        std::vector<Sighting> own;
        int base = -1;
        for (const auto& sight : t.sightings)
        {
            const int b = s.study.stations[sight.station].base;
            if (base < 0)
                base = b;
            if (b == base)
                own.push_back(sight);
        }
        if (const auto md = minimumDistancePoint(s.study, own, RayWeighting::Equal))
            point = base == 0 ? md->point : s.study.baseFrames[static_cast<std::size_t>(base)].apply(md->point);
        start.points.push_back(point);
    }
    s.adjustment = adjust(s.study, start);
    return s;
}

} // namespace dock_test
