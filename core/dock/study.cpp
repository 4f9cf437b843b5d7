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
/// coordinate and size within a dock site, every error limit below what any instrument
/// or survey gets wrong.
constexpr double kMaxCoordinate_m = 1e5;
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

std::string trim(const std::string& text)
{
    const auto first = text.find_first_not_of(" \t\r");
    if (first == std::string::npos)
        return {};
    const auto last = text.find_last_not_of(" \t\r");
    return text.substr(first, last - first + 1);
}

std::string lowercase(std::string text)
{
    std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return text;
}

std::size_t findStation(const std::vector<Station>& stations, const std::string& name, const JsonField& field)
{
    for (std::size_t k = 0; k < stations.size(); ++k)
        if (stations[k].name == name)
            return k;
    field.fail("unknown station '" + name + "'");
}

} // namespace

std::string distributionId(Distribution distribution)
{
    return distribution == Distribution::Normal ? "normal" : "uniform";
}

std::vector<MeasuredAngle> parseMeasuredAnglesCsv(const std::string& text, const std::string& source)
{
    static const char* const columns[] = {"point", "station", "A_deg", "phi_deg"};
    std::vector<MeasuredAngle> rows;
    std::istringstream in(text);
    std::string line;
    int lineNumber = 0;
    char delimiter = 0;     // fixed by the first row: ';', tab or ','
    bool firstRow = true;
    while (std::getline(in, line))
    {
        ++lineNumber;
        if (lineNumber == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0)
            line.erase(0, 3); // UTF-8 byte order mark
        const std::string where = source + ":" + std::to_string(lineNumber);
        const std::string content = trim(line);
        if (content.empty() || content[0] == '#')
            continue;
        requireUtf8(content, where);
        if (!delimiter)
            delimiter = content.find(';') != std::string::npos    ? ';'
                        : content.find('\t') != std::string::npos ? '\t'
                                                                  : ',';
        std::vector<std::string> cells;
        std::size_t from = 0;
        // Count before splitting: a long line of separators must not become millions of cells.
        const auto separators = static_cast<std::size_t>(std::count(content.begin(), content.end(), delimiter));
        while (separators == 3)
        {
            const std::size_t at = content.find(delimiter, from);
            cells.push_back(trim(content.substr(from, at == std::string::npos ? std::string::npos : at - from)));
            if (at == std::string::npos)
                break;
            from = at + 1;
        }
        const bool header = firstRow && !cells.empty() && lowercase(cells[0]) == "point";
        firstRow = false;
        const std::string separator = delimiter == '\t' ? "tab" : std::string(1, delimiter);
        if (separators != 3)
            throw InputError(where, "expected 4 columns (point, station, A_deg, phi_deg) separated by " +
                                        (delimiter == '\t' ? separator : "'" + separator + "'") + ", found " +
                                        std::to_string(separators + 1) +
                                        (delimiter == ',' && separators > 3
                                             ? " (with decimal commas, separate the columns by ';' or tab)"
                                             : ""));
        if (header)
        {
            for (std::size_t c = 0; c < 4; ++c)
                if (lowercase(cells[c]) != lowercase(columns[c]))
                    throw InputError(where, "header column " + std::to_string(c + 1) + ": expected '" + columns[c] +
                                                "', found '" + clipForMessage(cells[c]) + "'");
            continue;
        }
        MeasuredAngle row;
        row.line = lineNumber;
        row.point = cells[0];
        row.station = cells[1];
        if (row.point.empty() || row.station.empty())
            throw InputError(where, std::string(row.point.empty() ? "point" : "station") + ": empty name");
        double values[2] = {0, 0};
        for (std::size_t c = 0; c < 2; ++c)
        {
            std::string number = cells[2 + c];
            // A decimal comma is unambiguous once the columns are not comma-separated.
            if (delimiter != ',')
                std::replace(number.begin(), number.end(), ',', '.');
            const char* begin = number.data() + (number.size() > 1 && number[0] == '+' ? 1 : 0);
            const char* end = number.data() + number.size();
            double value = 0.0;
            const auto [stop, error] = std::from_chars(begin, end, value);
            if (number.empty() || error != std::errc() || stop != end || !std::isfinite(value))
                throw InputError(where, std::string(columns[2 + c]) + ": expected a number in degrees, found '" +
                                            clipForMessage(cells[2 + c]) + "'");
            values[c] = value;
        }
        if (std::abs(values[0]) > 360.0)
            throw InputError(where, "A_deg: a horizontal angle must be within ±360°, found " + formatNumber(values[0]));
        if (std::abs(values[1]) > 90.0)
            throw InputError(where, "phi_deg: elevation must be within ±90°, found " + formatNumber(values[1]));
        row.angles = {values[0] * kDegree, values[1] * kDegree};
        if (rows.size() >= kMaxMeasuredAngles)
            throw InputError(where, "more than " + std::to_string(kMaxMeasuredAngles) + " measured angles");
        rows.push_back(std::move(row));
    }
    return rows;
}

Study parseStudy(const Json& json, const std::string& source)
{
    checkStudyHeader(json, source, "dock");
    const JsonField root = JsonField::root(json, source);
    rejectUnknownFields(root, {"verstak", "domain", "name", "description", "dock", "pose", "approach", "stations",
                               "blocks", "common_points", "instrument", "station_error", "pose_error",
                               "drawing_error", "measured_angles", "monte_carlo", "heat_map", "analysis_point",
                               "ellipsoid_magnification"});
    Study study;
    study.name = root.stringOr("name", "dock study");
    study.description = root.stringOr("description", "");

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

    const JsonField pose = root["pose"];
    rejectUnknownFields(pose, {"a_m", "b_m", "c_m", "psi_deg", "theta_deg", "gamma_deg"});
    study.pose.offset = {pose["a_m"].numberIn(-kMaxCoordinate_m, kMaxCoordinate_m),
                         pose["b_m"].numberIn(-kMaxCoordinate_m, kMaxCoordinate_m),
                         pose["c_m"].numberIn(-kMaxCoordinate_m, kMaxCoordinate_m)};
    study.pose.yaw = pose.numberInOr("psi_deg", -360.0, 360.0, 0.0) * kDegree;
    study.pose.pitch = pose.numberInOr("theta_deg", -360.0, 360.0, 0.0) * kDegree;
    study.pose.roll = pose.numberInOr("gamma_deg", -360.0, 360.0, 0.0) * kDegree;
    if (std::abs(study.pose.pitch) >= 89.0 * kDegree)
        pose["theta_deg"].fail("pitch must be within ±89°");

    const std::string approach = root.stringOr("approach", "network");
    if (approach == "network")
        study.approach = Approach::Network;
    else if (approach == "isolated")
        study.approach = Approach::Isolated;
    else
        root["approach"].fail("unknown approach '" + approach + "' (use \"network\" or \"isolated\")");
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
        station.base = static_cast<int>(s.integerInOr("base", 0, static_cast<long long>(stations.size()) - 1, 0));
        if (!isolated && station.base != 0)
            s["base"].fail("bases belong to the isolated approach (set \"approach\": \"isolated\")");
        study.bases = std::max(study.bases, station.base + 1);
        study.stations.push_back(std::move(station));
    }
    for (int b = 0; b < study.bases; ++b)
    {
        int count = 0;
        for (const auto& s : study.stations)
            count += s.base == b ? 1 : 0;
        if (count < 2)
            stations.fail("base " + std::to_string(b) + " has " + std::to_string(count) +
                          " stations; a base needs at least 2 for a forward intersection");
    }

    const JsonField blocks = root["blocks"];
    if (blocks.size() == 0)
        blocks.fail("at least one block is needed");
    std::set<std::string> pointNames;
    std::vector<std::string> pointFields;
    for (std::size_t b = 0; b < blocks.size(); ++b)
    {
        const JsonField blockField = blocks[b];
        rejectUnknownFields(blockField, {"name", "corner_m", "size_m", "points"});
        Block block;
        block.name = blockField["name"].string();
        block.corner = readVec3(blockField["corner_m"]);
        block.size = nonNegativeVec3(blockField["size_m"], kMaxSize_m);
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
                    point.stations.push_back(index);
                }
                if (point.stations.size() < 2)
                    list.fail("at least 2 stations must sight the point, found " + std::to_string(names.size()));
            }
            else
                for (std::size_t k = 0; k < study.stations.size(); ++k)
                    if (!isolated || study.stations[k].base == point.base)
                        point.stations.push_back(k);
            pointFields.push_back(p.path());
            study.points.push_back(std::move(point));
        }
        study.blocks.push_back(std::move(block));
    }

    // Geometry every sighting needs: the point off the station's vertical, and lines of
    // sight that meet at an angle (a parallel pair gives no intersection).
    auto checkSightings = [&](const Vec3& target, const std::vector<std::size_t>& seen, const std::string& where,
                              const std::string& what) {
        std::vector<Ray> rays;
        for (const std::size_t k : seen)
        {
            const Vec3 d = target - study.stations[k].position;
            if (std::hypot(d.x(), d.y()) < kMinimumHorizontalDistance)
                throw InputError(where, "station '" + study.stations[k].name + "' stands on top of " + what +
                                            " (horizontal distance " + formatNumber(std::hypot(d.x(), d.y()) * 1e3, 3) +
                                            " mm): its azimuth is undefined");
            rays.push_back({study.stations[k].position, sightDirection(sightAngles(study.stations[k].position, target))});
        }
        if (!intersect(rays))
            throw InputError(where, "the lines of sight to " + what + " are parallel (stations " +
                                        study.stations[seen[0]].name + " and " + study.stations[seen[1]].name +
                                        "): no intersection");
    };
    for (std::size_t i = 0; i < study.points.size(); ++i)
        checkSightings(toDock(study.pose, study.points[i].drawing), study.points[i].stations,
                       source + ": " + pointFields[i], "point '" + study.points[i].name + "'");

    if (root.has("common_points"))
    {
        const JsonField common = root["common_points"];
        std::set<std::string> names;
        for (std::size_t i = 0; i < common.size(); ++i)
        {
            const JsonField c = common[i];
            rejectUnknownFields(c, {"name", "position_m"});
            CommonPoint point{c["name"].string(), readVec3(c["position_m"])};
            if (!names.insert(point.name).second)
                c["name"].fail("duplicate common point name '" + point.name + "'");
            for (int b = 0; b < study.bases; ++b)
            {
                std::vector<std::size_t> seen;
                for (std::size_t k = 0; k < study.stations.size(); ++k)
                    if (study.stations[k].base == b)
                        seen.push_back(k);
                checkSightings(point.position, seen, source + ": " + c.path(), "common point '" + point.name + "'");
            }
            study.commonPoints.push_back(std::move(point));
        }
    }
    if (isolated && study.bases > 1)
    {
        std::vector<Vec3> positions;
        for (const auto& c : study.commonPoints)
            positions.push_back(c.position);
        if (positions.size() < 3 || !fitSimilarity(positions, positions))
            throw InputError(source + ": common_points",
                             "the isolated approach ties bases by a Helmert transform: at least 3 non-collinear "
                             "common points are needed, found " + std::to_string(positions.size()));
    }

    const JsonField instrument = root["instrument"];
    rejectUnknownFields(instrument, {"delta_T_arcsec", "distribution"});
    study.errors.angle = nonNegative(instrument["delta_T_arcsec"], kMaxErrorLimit_arcsec) * kArcSecond;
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

    if (root.has("measured_angles"))
    {
        const JsonField f = root["measured_angles"];
        rejectUnknownFields(f, {"csv", "csv_file"});
        if (f.has("csv") == f.has("csv_file"))
            f.fail("give exactly one of csv (the text) and csv_file (a path relative to the study)");
        // Rows are named "<csv source>:<line>" in every message, as the CSV parser names them.
        std::string csvSource = source + ": " + (f.has("csv") ? f["csv"].path() : f["csv_file"].path());
        if (f.has("csv"))
            study.measured = parseMeasuredAnglesCsv(f["csv"].string(), csvSource);
        else
        {
            std::filesystem::path path = f["csv_file"].string();
            if (path.is_relative())
                path = std::filesystem::path(source).parent_path() / path;
            const std::string text = readInputFile(path.string(), kMaxStudyBytes, "measured angles file");
            csvSource = toValidUtf8(path.string());
            study.measured = parseMeasuredAnglesCsv(text, csvSource);
        }
        if (study.measured.empty())
            throw InputError(csvSource, "no measured angles: expected rows point, station, A_deg, phi_deg");
        std::set<std::pair<std::string, std::string>> seen;
        for (const auto& row : study.measured)
        {
            const std::string where = csvSource + ":" + std::to_string(row.line);
            const CharacteristicPoint* point = nullptr;
            for (const auto& p : study.points)
                if (p.name == row.point)
                    point = &p;
            const bool common = std::any_of(study.commonPoints.begin(), study.commonPoints.end(),
                                            [&](const CommonPoint& c) { return c.name == row.point; });
            if (!point && !common)
                throw InputError(where, "point: unknown point '" + row.point + "'");
            bool sights = false;
            if (point)
                for (const std::size_t k : point->stations)
                    sights = sights || study.stations[k].name == row.station;
            else // every base sights every common point
                for (const auto& station : study.stations)
                    sights = sights || station.name == row.station;
            if (!sights)
                throw InputError(where, "station: '" + row.station + "' does not sight point '" + row.point + "'");
            if (!seen.insert({row.point, row.station}).second)
                throw InputError(where, "a second measurement of " + row.point + " from " + row.station);
        }
    }

    auto findPoint = [&](const JsonField& field) {
        const std::string name = field.string();
        for (std::size_t i = 0; i < study.points.size(); ++i)
            if (study.points[i].name == name)
                return i;
        field.fail("unknown point '" + name + "'");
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
    return study;
}

} // namespace verstak::dock
