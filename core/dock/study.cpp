#include "dock/study.h"

#include "common/error.h"
#include "common/output.h"
#include "common/text.h"
#include "io/files.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

namespace verstak::dock {

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
constexpr double kArcSecond = kDegree / 3600.0;
constexpr double kMillimetre = 1e-3;
/// Closer than this (horizontally) the azimuth of a sighting is undefined.
constexpr double kMinimumHorizontalDistance = 0.01; // m

/// Ranges (issue 13: 1e308 passed and overflowed into a 51 m deviation or NaN): every
/// coordinate within grid coordinates (UTM northings reach 10⁷ m), every size within a
/// dock site, every error limit below what any instrument or survey gets wrong.
constexpr double kMaxCoordinate_m = 1e7;
constexpr double kMaxSize_m = 1e4;
constexpr double kMaxErrorLimit_mm = 1000.0;
constexpr double kMaxErrorLimit_arcsec = 3600.0;

Vec3 readVec3(const JsonField& field, double lo = -kMaxCoordinate_m, double hi = kMaxCoordinate_m)
{
    const std::vector<double> values = field.numbers();
    if (values.size() != 3)
        field.fail("expected 3 numbers [x, y, z], found " + std::to_string(values.size()));
    for (std::size_t i = 0; i < 3; ++i)
        field[i].numberIn(lo, hi);
    return {values[0], values[1], values[2]};
}

double nonNegative(const JsonField& field, double max)
{
    const double value = field.number();
    if (value < 0.0)
        field.fail("must not be negative, found " + formatNumber(value));
    return field.numberIn(0.0, max);
}

Vec3 nonNegativeVec3(const JsonField& field, double max)
{
    return readVec3(field, 0.0, max);
}

double positive(const JsonField& field, double max)
{
    const double value = field.numberIn(0.0, max);
    if (!(value > 0.0))
        field.fail("must be positive");
    return value;
}

Distribution readDistribution(const JsonField& object)
{
    if (!object.has("distribution"))
        return Distribution::Uniform;
    const JsonField field = object["distribution"];
    const std::string id = field.string();
    if (id == "uniform")
        return Distribution::Uniform;
    if (id == "normal")
        return Distribution::Normal;
    field.fail("unknown distribution '" + id + "' (use \"uniform\" or \"normal\" with σ = limit/3)");
}

std::size_t findStation(const std::vector<Station>& stations, const std::string& name, const JsonField& field)
{
    for (std::size_t k = 0; k < stations.size(); ++k)
        if (stations[k].name == name)
            return k;
    field.fail("no station '" + name + "'");
}

double numberWithin(const JsonField& field, double lo, double hi)
{
    return field.numberIn(lo, hi);
}

HorizontalKind readHorizontalKind(const JsonField& field)
{
    const std::string id = field.string();
    if (id == "A")
        return HorizontalKind::Azimuth;
    if (id == "azimuth")
        return HorizontalKind::SurveyAzimuth;
    if (id == "hz")
        return HorizontalKind::Circle;
    field.fail("unknown horizontal angle '" + id +
               "' (use \"A\" from +x towards +y, \"azimuth\" from north clockwise or \"hz\" circle readings)");
}

VerticalKind readVerticalKind(const JsonField& field)
{
    const std::string id = field.string();
    if (id == "phi")
        return VerticalKind::Elevation;
    if (id == "zenith")
        return VerticalKind::Zenith;
    field.fail("unknown vertical angle '" + id + "' (use \"phi\" elevation or \"zenith\")");
}

AngleUnit readUnit(const JsonField& field)
{
    const std::string id = field.string();
    if (id == "deg")
        return AngleUnit::Degree;
    if (id == "gon")
        return AngleUnit::Gon;
    field.fail("unknown angle unit '" + id + "' (use \"deg\" for decimal degrees or D M S, or \"gon\")");
}

} // namespace

std::string distributionId(Distribution distribution)
{
    return distribution == Distribution::Normal ? "normal" : "uniform";
}

namespace {

void parseDock(const JsonField& root, Study& study)
{
    study.hasDock = root.has("dock");
    if (!study.hasDock)
        return;
    const JsonField dock = root["dock"];
    rejectUnknownFields(dock, {"length_m", "width_m", "depth_m", "predock"});
    study.dockLength = positive(dock["length_m"], kMaxSize_m);
    study.dockWidth = positive(dock["width_m"], kMaxSize_m);
    study.dockDepth = positive(dock["depth_m"], kMaxSize_m);
    const JsonField predock = dock["predock"];
    rejectUnknownFields(predock, {"x_min_m", "x_max_m", "y_min_m", "y_max_m", "z_m"});
    study.predockXMin = predock["x_min_m"].numberIn(-kMaxCoordinate_m, kMaxCoordinate_m);
    study.predockXMax = predock["x_max_m"].numberIn(-kMaxCoordinate_m, kMaxCoordinate_m);
    study.predockYMin = predock["y_min_m"].numberIn(-kMaxCoordinate_m, kMaxCoordinate_m);
    study.predockYMax = predock["y_max_m"].numberIn(-kMaxCoordinate_m, kMaxCoordinate_m);
    study.predockZ = predock["z_m"].numberIn(-kMaxCoordinate_m, kMaxCoordinate_m);
    if (!(study.predockXMax > study.predockXMin))
        predock["x_max_m"].fail("must be greater than x_min_m");
    if (!(study.predockYMax > study.predockYMin))
        predock["y_max_m"].fail("must be greater than y_min_m");
}

Pose readPose(const JsonField& pose, bool offsetRequired)
{
    Pose result;
    const auto coordinate = [&](const char* key) {
        return offsetRequired ? pose[key].numberIn(-kMaxCoordinate_m, kMaxCoordinate_m)
                              : pose.numberInOr(key, -kMaxCoordinate_m, kMaxCoordinate_m, 0.0);
    };
    result.offset = Vec3(coordinate("a_m"), coordinate("b_m"), coordinate("c_m"));
    result.yaw = pose.numberInOr("psi_deg", -360.0, 360.0, 0.0) * kDegree;
    result.pitch = pose.numberInOr("theta_deg", -360.0, 360.0, 0.0) * kDegree;
    result.roll = pose.numberInOr("gamma_deg", -360.0, 360.0, 0.0) * kDegree;
    if (std::abs(result.pitch) >= 89.0 * kDegree)
        pose["theta_deg"].fail("pitch must be within ±89°");
    return result;
}

void parseStations(const JsonField& root, Study& study)
{
    const bool isolated = study.approach == Approach::Isolated;
    const JsonField stations = root["stations"];
    if (stations.size() < 2)
        stations.fail("at least 2 stations are needed for a forward intersection, found " +
                      std::to_string(stations.size()));
    std::set<std::string> stationNames;
    for (std::size_t k = 0; k < stations.size(); ++k)
    {
        const JsonField s = stations[k];
        rejectUnknownFields(s, {"name", "position_m", "base"});
        Station station;
        station.name = s["name"].string();
        if (station.name.empty() || !stationNames.insert(station.name).second)
            s["name"].fail(station.name.empty() ? "empty name" : "duplicate station name '" + station.name + "'");
        station.position = readVec3(s["position_m"]);
        station.base = static_cast<int>(s.integerInOr("base", 0, 64, 0));
        if (!isolated && station.base != 0)
            s["base"].fail("bases belong to the isolated approach (set \"approach\": \"isolated\")");
        study.bases = std::max(study.bases, station.base + 1);
        study.stations.push_back(std::move(station));
    }
    for (int b = 0; b < study.bases; ++b)
    {
        const std::size_t count = baseStations(study, b).size();
        if (count < 2)
            stations.fail("base " + std::to_string(b) + " has " + std::to_string(count) +
                          " stations; a base needs at least 2 for a forward intersection");
    }
    // Base j's frame in the dock frame, a priori (the measured tie replaces it in a run).
    study.baseFrames.assign(static_cast<std::size_t>(study.bases), Similarity{});
    if (root.has("base_frames"))
    {
        const JsonField frames = root["base_frames"];
        if (!isolated)
            frames.fail("base frames belong to the isolated approach");
        for (std::size_t i = 0; i < frames.size(); ++i)
        {
            const JsonField f = frames[i];
            rejectUnknownFields(f, {"base", "origin_m", "psi_deg", "theta_deg", "gamma_deg"});
            const int base = f["base"].integer();
            if (base < 1 || base >= study.bases)
                f["base"].fail("no base " + std::to_string(base) + " to place (bases 1.." +
                               std::to_string(study.bases - 1) + "; base 0 is the dock frame)");
            Pose pose;
            pose.offset = readVec3(f["origin_m"]);
            pose.yaw = f.numberInOr("psi_deg", -360.0, 360.0, 0.0) * kDegree;
            pose.pitch = f.numberInOr("theta_deg", -360.0, 360.0, 0.0) * kDegree;
            pose.roll = f.numberInOr("gamma_deg", -360.0, 360.0, 0.0) * kDegree;
            study.baseFrames[static_cast<std::size_t>(base)].rotation = rotation(pose);
            study.baseFrames[static_cast<std::size_t>(base)].translation = pose.offset;
        }
    }
}

void parseBlocks(const JsonField& root, Study& study, std::vector<std::string>& pointFields)
{
    const bool isolated = study.approach == Approach::Isolated;
    const JsonField blocks = root["blocks"];
    if (blocks.size() == 0)
        blocks.fail("at least one block is needed");
    std::set<std::string> pointNames;
    for (std::size_t b = 0; b < blocks.size(); ++b)
    {
        const JsonField blockField = blocks[b];
        rejectUnknownFields(blockField, {"name", "corner_m", "size_m", "points"});
        Block block;
        block.name = blockField["name"].string();
        block.corner = blockField.has("corner_m") ? readVec3(blockField["corner_m"]) : Vec3::Zero();
        // Optional (a plain intersection study draws no block); when given, a real box.
        block.size = blockField.has("size_m") ? nonNegativeVec3(blockField["size_m"], kMaxSize_m) : Vec3::Zero();
        if (blockField.has("size_m"))
            for (std::size_t i = 0; i < 3; ++i)
                if (!(block.size(static_cast<Eigen::Index>(i)) > 0.0))
                    blockField["size_m"][i].fail("a block has a positive size, found 0");
        const JsonField points = blockField["points"];
        if (points.size() == 0)
            points.fail("a block needs at least one characteristic point");
        for (std::size_t i = 0; i < points.size(); ++i)
        {
            const JsonField p = points[i];
            rejectUnknownFields(p, {"name", "drawing_m", "stations", "base"});
            CharacteristicPoint point;
            point.name = p["name"].string();
            if (point.name.empty() || !pointNames.insert(point.name).second)
                p["name"].fail(point.name.empty() ? "empty name" : "duplicate point name '" + point.name + "'");
            if (findStationIndex(study, point.name) != kNone)
                p["name"].fail("'" + point.name + "' is a station's name (a row naming it would be a backsight)");
            point.block = block.name;
            point.drawing = readVec3(p["drawing_m"]);
            point.base = p.integerOr("base", 0);
            if (point.base < 0 || point.base >= study.bases)
                p["base"].fail("no base " + std::to_string(point.base) + " (bases 0.." +
                               std::to_string(study.bases - 1) + ")");
            if (p.has("stations"))
            {
                const JsonField list = p["stations"];
                const std::vector<std::string> names = list.strings();
                for (std::size_t k = 0; k < names.size(); ++k)
                {
                    const std::size_t index = findStation(study.stations, names[k], list[k]);
                    if (isolated && study.stations[index].base != point.base)
                        list[k].fail("station '" + names[k] + "' is not in base " + std::to_string(point.base));
                    if (std::find(point.stations.begin(), point.stations.end(), index) != point.stations.end())
                        list[k].fail("station '" + names[k] + "' is listed twice");
                    point.stations.push_back(index);
                }
                if (point.stations.size() < 2)
                    list.fail("at least 2 stations must sight the point, found " + std::to_string(names.size()));
            }
            else
                point.stations = baseStations(study, isolated ? point.base : 0);
            pointFields.push_back(p.path());
            study.points.push_back(std::move(point));
        }
        study.blocks.push_back(std::move(block));
    }
}

/// Geometry every sighting needs: the point off the station's vertical, and lines of
/// sight that meet at an angle (a parallel pair gives no intersection). `target` is in the
/// dock frame; the stations sight it in their base's frame.
void checkSightings(const Study& study, const Vec3& target, const std::vector<std::size_t>& seen,
                    const std::string& where, const std::string& what)
{
    std::vector<Ray> rays;
    for (const std::size_t k : seen)
    {
        const Vec3 d = target - stationInDock(study, k);
        if (std::hypot(d.x(), d.y()) < kMinimumHorizontalDistance)
            throw InputError(where, "station '" + study.stations[k].name + "' stands on top of " + what +
                                        " (horizontal distance " + formatNumber(std::hypot(d.x(), d.y()) * 1e3, 3) +
                                        " mm): its azimuth is undefined");
        rays.push_back({stationInDock(study, k), d.normalized()});
    }
    if (!intersect(rays))
        throw InputError(where, "the lines of sight to " + what + " are parallel (stations " +
                                    study.stations[seen[0]].name + " and " + study.stations[seen[1]].name +
                                    "): no intersection");
}

void parseCommonPoints(const JsonField& root, Study& study, const std::string& source)
{
    if (root.has("common_points"))
    {
        const JsonField common = root["common_points"];
        std::set<std::string> names;
        for (std::size_t i = 0; i < common.size(); ++i)
        {
            const JsonField c = common[i];
            rejectUnknownFields(c, {"name", "position_m"});
            CommonPoint point{c["name"].string(), readVec3(c["position_m"])};
            if (point.name.empty() || !names.insert(point.name).second)
                c["name"].fail(point.name.empty() ? "empty name" : "duplicate common point name '" + point.name + "'");
            if (findStationIndex(study, point.name) != kNone || findPointIndex(study, point.name) != kNone)
                c["name"].fail("'" + point.name + "' is already the name of a station or a characteristic point");
            for (int b = 0; b < study.bases; ++b)
                checkSightings(study, point.position, baseStations(study, b), source + ": " + c.path(),
                               "common point '" + point.name + "'");
            study.commonPoints.push_back(std::move(point));
        }
    }
    if (study.approach == Approach::Isolated && study.bases > 1)
    {
        std::vector<Vec3> positions;
        for (const auto& c : study.commonPoints)
            positions.push_back(c.position);
        if (positions.size() < 3 || !fitSimilarity(positions, positions))
            root.fail("common_points: the isolated approach ties bases by a Helmert transform: at least 3 "
                      "non-collinear common points are needed, found " + std::to_string(positions.size()));
    }
}

void parseErrors(const JsonField& root, Study& study)
{
    const bool isolated = study.approach == Approach::Isolated;
    const JsonField instrument = root["instrument"];
    rejectUnknownFields(instrument, {"delta_T_arcsec", "distribution"});
    study.errors.angle = numberWithin(instrument["delta_T_arcsec"], 0.0, 3600.0) * kArcSecond;
    study.errors.angleDistribution = readDistribution(instrument);
    if (root.has("station_error"))
    {
        const JsonField f = root["station_error"];
        rejectUnknownFields(f, {"limit_mm", "distribution"});
        if (isolated)
            f.fail("isolated bases have no network station errors (remove station_error or use \"network\")");
        study.errors.station = nonNegativeVec3(f["limit_mm"], kMaxErrorLimit_mm) * kMillimetre;
        study.errors.stationDistribution = readDistribution(f);
    }
    if (root.has("pose_error"))
    {
        const JsonField f = root["pose_error"];
        rejectUnknownFields(f, {"a_mm", "b_mm", "c_mm", "psi_arcsec", "theta_arcsec", "gamma_arcsec", "distribution"});
        study.errors.offset = Vec3(nonNegative(f["a_mm"], kMaxErrorLimit_mm), nonNegative(f["b_mm"], kMaxErrorLimit_mm),
                                   nonNegative(f["c_mm"], kMaxErrorLimit_mm)) * kMillimetre;
        study.errors.attitude = Vec3(nonNegative(f["psi_arcsec"], kMaxErrorLimit_arcsec),
                                     nonNegative(f["theta_arcsec"], kMaxErrorLimit_arcsec),
                                     nonNegative(f["gamma_arcsec"], kMaxErrorLimit_arcsec)) * kArcSecond;
        study.errors.poseDistribution = readDistribution(f);
    }
    if (root.has("drawing_error"))
    {
        const JsonField f = root["drawing_error"];
        rejectUnknownFields(f, {"limit_mm", "distribution"});
        study.errors.drawing = nonNegativeVec3(f["limit_mm"], kMaxErrorLimit_mm) * kMillimetre;
        study.errors.drawingDistribution = readDistribution(f);
    }
}

void parseSolution(const JsonField& root, Study& study)
{
    if (!root.has("solution"))
        return;
    const JsonField f = root["solution"];
    rejectUnknownFields(f, {"method", "ray_weighting", "global_test_alpha", "snooping_alpha", "refraction"});
    SolutionSettings& s = study.solution;
    if (f.has("method"))
    {
        const std::string id = f["method"].string();
        if (id == "adjustment")
            s.method = SolutionMethod::Adjustment;
        else if (id == "min_distance")
            s.method = SolutionMethod::MinDistance;
        else if (id == "plane_trig")
            s.method = SolutionMethod::PlaneTrig;
        else
            f["method"].fail("unknown method '" + id +
                             "' (use \"adjustment\", \"min_distance\" or \"plane_trig\")");
    }
    if (f.has("ray_weighting"))
    {
        const std::string id = f["ray_weighting"].string();
        if (id == "equal")
            s.rayWeighting = RayWeighting::Equal;
        else if (id == "1/d")
            s.rayWeighting = RayWeighting::InverseDistance;
        else if (id == "1/d2")
            s.rayWeighting = RayWeighting::InverseDistanceSquared;
        else
            f["ray_weighting"].fail("unknown weighting '" + id + "' (use \"equal\", \"1/d\" or \"1/d2\")");
    }
    if (f.has("global_test_alpha"))
        s.globalTestAlpha = numberWithin(f["global_test_alpha"], 1e-6, 0.5);
    if (f.has("snooping_alpha"))
        s.snoopingAlpha = numberWithin(f["snooping_alpha"], 1e-9, 0.5);
    if (f.has("refraction"))
    {
        const JsonField r = f["refraction"];
        rejectUnknownFields(r, {"enabled", "k", "earth_radius_m"});
        s.refraction.enabled = r.booleanOr("enabled", true);
        if (r.has("k"))
            s.refraction.k = numberWithin(r["k"], -2.0, 2.0);
        if (r.has("earth_radius_m"))
            s.refraction.earthRadius = numberWithin(r["earth_radius_m"], 6.3e6, 6.4e6);
    }
}

/// The rows against the study: known points and stations, backsights to known points, one
/// row per (point, station), a backsight for every station read by its circle.
void checkMeasured(const Study& study)
{
    std::set<std::pair<std::string, std::string>> seen;
    std::set<std::string> circleStations, backsighted;
    for (const auto& row : study.measured)
    {
        const std::string where = study.measuredSource + ":" + std::to_string(row.line);
        const std::size_t station = findStationIndex(study, row.station);
        if (station == kNone)
        {
            std::string names;
            for (const auto& s : study.stations)
                names += (names.empty() ? "" : ", ") + s.name;
            throw InputError(where, "station: no station '" + row.station + "' (the study has " + names + ")");
        }
        const std::size_t point = findPointIndex(study, row.point);
        const bool common = std::any_of(study.commonPoints.begin(), study.commonPoints.end(),
                                        [&](const CommonPoint& c) { return c.name == row.point; });
        const std::size_t target = findStationIndex(study, row.point);
        if (point == kNone && !common && target == kNone)
            throw InputError(where, "point: no point '" + row.point + "' (neither a characteristic point, a common "
                                    "point nor a station to backsight)");
        if (target == station)
            throw InputError(where, "station " + row.station + " cannot sight itself");
        if (target != kNone && study.stations[target].base != study.stations[station].base)
            throw InputError(where, "backsight from " + row.station + " to " + row.point +
                                        ": the stations are in different bases (their frames differ)");
        if (point != kNone && study.approach == Approach::Isolated &&
            study.stations[station].base != study.points[point].base)
            throw InputError(where, "station " + row.station + " is in base " +
                                        std::to_string(study.stations[station].base) + ", point " + row.point +
                                        " is measured by base " + std::to_string(study.points[point].base));
        if (!seen.insert({row.point, row.station}).second)
            throw InputError(where, "a second measurement of " + row.point + " from " + row.station);
        if (row.horizontalKind == HorizontalKind::Circle)
            circleStations.insert(row.station);
        // A backsight: a station of its base, or (network) a common point of known position.
        if (target != kNone || (common && study.approach == Approach::Network))
            backsighted.insert(row.station);
    }
    for (const auto& name : circleStations)
        if (!backsighted.count(name))
            throw InputError(study.measuredSource,
                             "station " + name + ": horizontal circle readings need a backsight to a known point "
                             "(a row from " + name + " to another station" +
                                 (study.approach == Approach::Network ? " or a common point" : " of its base") +
                                 ") to solve its orientation");
}

void parseMeasured(const JsonField& root, Study& study, const std::string& source)
{
    if (!root.has("measured_angles"))
        return;
    const JsonField f = root["measured_angles"];
    rejectUnknownFields(f, {"csv", "csv_file", "horizontal", "vertical", "horizontal_unit", "vertical_unit"});
    if (f.has("csv") == f.has("csv_file"))
        f.fail("give exactly one of csv (the text) and csv_file (a path relative to the study)");
    if (f.has("horizontal"))
        study.measuredFormat.horizontal = readHorizontalKind(f["horizontal"]);
    if (f.has("vertical"))
        study.measuredFormat.vertical = readVerticalKind(f["vertical"]);
    if (f.has("horizontal_unit"))
        study.measuredFormat.horizontalUnit = readUnit(f["horizontal_unit"]);
    if (f.has("vertical_unit"))
        study.measuredFormat.verticalUnit = readUnit(f["vertical_unit"]);
    // Rows are named "<csv source>:<line>" in every message, as the CSV parser names them.
    study.measuredSource = source + ": " + (f.has("csv") ? f["csv"].path() : f["csv_file"].path());
    if (f.has("csv"))
        study.measured = parseMeasuredAnglesCsv(f["csv"].string(), study.measuredSource, study.measuredFormat);
    else
    {
        std::filesystem::path path = f["csv_file"].string();
        if (path.is_relative())
            path = std::filesystem::path(source).parent_path() / path;
        std::string text;
        try
        {
            text = readInputFile(path.string(), kMaxStudyBytes, "measured angles file");
        }
        catch (const InputError& e)
        {
            f["csv_file"].fail(e.what());
        }
        study.measuredSource = toValidUtf8(path.string());
        study.measured = parseMeasuredAnglesCsv(text, study.measuredSource, study.measuredFormat);
    }
    // An empty file is a wrong file, not a survey without observations (leave the field out).
    if (study.measured.empty())
        throw InputError(study.measuredSource, "no measured angles: expected rows of point, station and two angles");
    checkMeasured(study);
}

void parseSettings(const JsonField& root, Study& study)
{
    auto findPoint = [&](const JsonField& field) {
        const std::size_t index = findPointIndex(study, field.string());
        if (index == kNone)
            field.fail("no point '" + field.string() + "'");
        return index;
    };
    if (root.has("monte_carlo"))
    {
        const JsonField f = root["monte_carlo"];
        rejectUnknownFields(f, {"seed", "coverage", "significant_digits", "tolerance_mm", "max_trials", "threads"});
        const double seed = f.numberOr("seed", 1.0);
        if (seed < 0 || seed != std::floor(seed) || seed > 9e15)
            f["seed"].fail("expected a non-negative integer");
        study.monteCarlo.seed = static_cast<unsigned long long>(seed);
        study.monteCarlo.coverage = f.numberOr("coverage", 0.95);
        if (!(study.monteCarlo.coverage > 0.5 && study.monteCarlo.coverage < 1.0))
            f["coverage"].fail("must be in (0.5, 1)");
        study.monteCarlo.significantDigits = f.integerOr("significant_digits", 2);
        if (study.monteCarlo.significantDigits < 1 || study.monteCarlo.significantDigits > 4)
            f["significant_digits"].fail("must be 1..4");
        if (f.has("tolerance_mm"))
        {
            const double tolerance = f["tolerance_mm"].numberIn(0.0, kMaxErrorLimit_mm);
            if (!(tolerance > 0))
                f["tolerance_mm"].fail("must be positive");
            study.monteCarlo.tolerance = tolerance * kMillimetre;
        }
        const double maxTrials = f.numberOr("max_trials", 2e6);
        if (!(maxTrials >= 1e4 && maxTrials <= 1e8))
            f["max_trials"].fail("must be between 10^4 and 10^8");
        study.monteCarlo.maxTrials = static_cast<long long>(maxTrials);
        study.monteCarlo.threads = f.integerOr("threads", 0);
        if (study.monteCarlo.threads < 0 || study.monteCarlo.threads > 256)
            f["threads"].fail("must be 0 (all cores) .. 256");
    }
    if (root.has("ellipsoid_magnification"))
    {
        study.ellipsoidMagnification = root["ellipsoid_magnification"].numberIn(0.0, 1e6);
        if (!(study.ellipsoidMagnification > 0.0))
            root["ellipsoid_magnification"].fail("must be positive");
    }
    if (root.has("analysis_point"))
        study.analysisPoint = findPoint(root["analysis_point"]);
    if (root.has("heat_map"))
    {
        const JsonField f = root["heat_map"];
        rejectUnknownFields(f, {"point", "moving_station", "nx", "ny"});
        if (!study.hasDock)
            f.fail("the heat map covers the pre-dock area: it needs \"dock\" with its \"predock\"");
        HeatMapSettings heat;
        heat.point = findPoint(f["point"]);
        const std::size_t moving = findStation(study.stations, f["moving_station"].string(), f["moving_station"]);
        const auto& seenBy = study.points[heat.point].stations;
        if (std::find(seenBy.begin(), seenBy.end(), moving) == seenBy.end())
            f["moving_station"].fail("station '" + study.stations[moving].name + "' does not sight point '" +
                                     study.points[heat.point].name + "'");
        heat.movingStation = moving;
        heat.nx = f.integerOr("nx", 200);
        heat.ny = f.integerOr("ny", 200);
        if (heat.nx < 2 || heat.nx > 2000)
            f["nx"].fail("must be 2..2000");
        if (heat.ny < 2 || heat.ny > 2000)
            f["ny"].fail("must be 2..2000");
        study.heatMap = heat;
        if (!root.has("analysis_point"))
            study.analysisPoint = heat.point;
    }
}

} // namespace

Vec3 stationInDock(const Study& study, std::size_t k)
{
    const Station& station = study.stations[k];
    const auto base = static_cast<std::size_t>(station.base);
    return base == 0 || base >= study.baseFrames.size() ? station.position : study.baseFrames[base].apply(station.position);
}

std::vector<std::size_t> baseStations(const Study& study, int base)
{
    std::vector<std::size_t> list;
    for (std::size_t k = 0; k < study.stations.size(); ++k)
        if (study.stations[k].base == base)
            list.push_back(k);
    return list;
}

std::size_t findPointIndex(const Study& study, const std::string& name)
{
    for (std::size_t i = 0; i < study.points.size(); ++i)
        if (study.points[i].name == name)
            return i;
    return kNone;
}

std::size_t findStationIndex(const Study& study, const std::string& name)
{
    for (std::size_t k = 0; k < study.stations.size(); ++k)
        if (study.stations[k].name == name)
            return k;
    return kNone;
}

std::string solutionMethodId(SolutionMethod method)
{
    switch (method)
    {
    case SolutionMethod::Adjustment:
        return "adjustment";
    case SolutionMethod::MinDistance:
        return "min_distance";
    case SolutionMethod::PlaneTrig:
        return "plane_trig";
    }
    return "adjustment";
}

Study parseStudy(const Json& json, const std::string& source)
{
    checkStudyHeader(json, source, "dock");
    const JsonField root = JsonField::root(json, source);
    rejectUnknownFields(root, {"verstak", "domain", "name", "description", "dock", "pose", "approach", "stations",
                               "base_frames", "blocks", "common_points", "instrument", "station_error", "pose_error",
                               "drawing_error", "measured_angles", "solution", "monte_carlo", "heat_map",
                               "analysis_point", "ellipsoid_magnification"});
    Study study;
    study.name = root.stringOr("name", "dock study");
    study.description = root.stringOr("description", "");
    parseDock(root, study);
    if (root.has("pose"))
    {
        const JsonField pose = root["pose"];
        rejectUnknownFields(pose, {"a_m", "b_m", "c_m", "psi_deg", "theta_deg", "gamma_deg"});
        study.pose = readPose(pose, study.hasDock);
    }
    else if (study.hasDock)
        root["pose"].fail("missing (the ship's pose in the dock)");

    const std::string approach = root.stringOr("approach", "network");
    if (approach == "network")
        study.approach = Approach::Network;
    else if (approach == "isolated")
        study.approach = Approach::Isolated;
    else
        root["approach"].fail("unknown approach '" + approach + "' (use \"network\" or \"isolated\")");

    parseStations(root, study);
    std::vector<std::string> pointFields;
    parseBlocks(root, study, pointFields);
    for (std::size_t i = 0; i < study.points.size(); ++i)
        checkSightings(study, toDock(study.pose, study.points[i].drawing), study.points[i].stations,
                       source + ": " + pointFields[i], "point '" + study.points[i].name + "'");
    parseCommonPoints(root, study, source);
    parseErrors(root, study);
    parseSolution(root, study);
    parseMeasured(root, study, source);
    parseSettings(root, study);
    return study;
}

} // namespace verstak::dock
