// Dock study: the dock, the ship pose, blocks with characteristic points in drawing
// coordinates, theodolite stations (on a geodetic network, or grouped into isolated bases
// tied through common points), the instruments' passport errors, measured angles and the
// analysis settings. parseStudy() validates everything with field-named errors.
#pragma once

#include "dock/geometry.h"
#include "io/json.h"

#include <optional>
#include <string>
#include <vector>

namespace verstak::dock {

enum class Approach
{
    Network,  ///< stations on network points of known coordinates, with station errors
    Isolated, ///< bases in their own frames, tied to base 0 by a Helmert transform over common points
};

/// How an elementary error is spread within its passport limit (JCGM 101 §6.4).
enum class Distribution
{
    Uniform, ///< rectangular on [−limit, limit]
    Normal,  ///< Gaussian, σ = limit / 3
};

struct Station
{
    std::string name;
    Vec3 position = Vec3::Zero(); ///< dock frame, m
    int base = 0;                 ///< isolated approach: the base it belongs to (0 = tied to the dock)
};

struct CharacteristicPoint
{
    std::string name;
    std::string block;
    Vec3 drawing = Vec3::Zero();         ///< ship frame, m
    std::vector<std::size_t> stations;   ///< indices into Study::stations that sight it
    int base = 0;                        ///< isolated approach: the measuring base
};

struct Block
{
    std::string name;
    Vec3 corner = Vec3::Zero(); ///< drawing frame, m (box from corner to corner + size)
    Vec3 size = Vec3::Zero();
};

struct CommonPoint
{
    std::string name;
    Vec3 position = Vec3::Zero(); ///< dock frame, m (a mark seen by the bases it ties)
};

/// One measured-angle record: point (characteristic or common), station, A, φ (radians).
struct MeasuredAngle
{
    std::string point;
    std::string station;
    SightAngles angles;
    int line = 0; ///< line in the CSV text (for messages)
};

struct ErrorLimits
{
    double angle = 0.0;                   ///< δT, rad (for A and φ of every sighting)
    Distribution angleDistribution = Distribution::Uniform;
    Vec3 station = Vec3::Zero();          ///< Δx0, Δy0, Δz0 limits, m (network approach)
    Distribution stationDistribution = Distribution::Uniform;
    Vec3 offset = Vec3::Zero();           ///< Δa, Δb, Δc limits, m
    Vec3 attitude = Vec3::Zero();         ///< Δψ, Δϑ, Δγ limits, rad
    Distribution poseDistribution = Distribution::Uniform;
    Vec3 drawing = Vec3::Zero();          ///< Δx1, Δy1, Δz1 limits, m
    Distribution drawingDistribution = Distribution::Uniform;
};

struct MonteCarloSettings
{
    unsigned long long seed = 1;
    double coverage = 0.95;
    int significantDigits = 2;            ///< JCGM 101 §7.9.2 ndig, used when no tolerance is given
    std::optional<double> tolerance;      ///< numerical tolerance δ, m
    long long maxTrials = 2'000'000;
    int threads = 0;                      ///< 0 = all cores
};

struct HeatMapSettings
{
    std::size_t point = 0;                ///< index into Study::points
    std::size_t movingStation = 1;        ///< the station whose position is varied
    int nx = 200;
    int ny = 200;
};

struct Study
{
    std::string name;
    std::string description;
    double dockLength = 0, dockWidth = 0, dockDepth = 0; ///< m; the dock floor is at z = −depth
    double predockXMin = 0, predockXMax = 0, predockYMin = 0, predockYMax = 0, predockZ = 0;
    Pose pose;
    Approach approach = Approach::Network;
    std::vector<Station> stations;
    std::vector<Block> blocks;
    std::vector<CharacteristicPoint> points;
    std::vector<CommonPoint> commonPoints;
    ErrorLimits errors;
    std::vector<MeasuredAngle> measured;
    MonteCarloSettings monteCarlo;
    std::optional<HeatMapSettings> heatMap;
    std::size_t analysisPoint = 0;        ///< the point of the figures (error vs angle, vs common points)
    int bases = 1;                        ///< number of bases (isolated approach)
    double ellipsoidMagnification = 1000; ///< 3D view: the 95 % error ellipsoids drawn this many times larger
};

/// Validate and read a study; InputError names the field ("stations[1].position_m: …").
/// `source` is the file (measured_angles.csv_file is relative to its folder).
Study parseStudy(const Json& study, const std::string& source);

/// More rows than any block needs (points × stations); bounds the memory of a wrong file.
inline constexpr std::size_t kMaxMeasuredAngles = 100000;

/// Read measured angles: rows "point, station, A_deg, phi_deg" separated by ',', ';' or tab
/// (the first row decides; with ';' or tab a decimal comma is accepted), an optional
/// header row naming those four columns, '#' comments and blank lines skipped, a UTF-8
/// BOM ignored. Angles in degrees, A from the x axis towards y, φ up from the horizon.
/// InputError names "<source>:<line>" and the column; at most kMaxMeasuredAngles rows.
std::vector<MeasuredAngle> parseMeasuredAnglesCsv(const std::string& text, const std::string& source);

std::string distributionId(Distribution distribution);

} // namespace verstak::dock
