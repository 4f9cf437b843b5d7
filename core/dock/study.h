// Dock study: the dock, the ship pose, blocks with characteristic points in drawing
// coordinates, theodolite stations (on a geodetic network, or grouped into isolated bases
// tied through common points), the instruments' passport errors, measured angles and the
// analysis settings. parseStudy() validates everything with field-named errors.
#pragma once

#include "dock/angles.h"
#include "dock/geometry.h"
#include "io/json.h"

#include <optional>
#include <string>
#include <vector>

namespace verstak::dock {

/// "No such index" of the find functions.
inline constexpr std::size_t kNone = static_cast<std::size_t>(-1);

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
    Vec3 position = Vec3::Zero(); ///< m, in its base's frame (the dock frame for the network and base 0)
    int base = 0;                 ///< isolated approach: the base it belongs to (0 = tied to the dock)
};

struct CharacteristicPoint
{
    std::string name;
    std::string block;
    Vec3 drawing = Vec3::Zero();         ///< ship frame, m
    /// Indices into Study::stations whose sightings of it are used (its station subset;
    /// rows of other stations in the measured angles are kept but not used).
    std::vector<std::size_t> stations;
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

/// Which of the three usual answers the deviations, the pose fit and the 3D view use.
enum class SolutionMethod
{
    Adjustment,  ///< rigorous least squares in angle space (Gauss–Markov)
    MinDistance, ///< the point closest to the lines of sight
    PlaneTrig,   ///< 2D intersection of the horizontal angles + trigonometric heights
};

/// Weights of the lines of sight in the minimum-distance solution.
enum class RayWeighting
{
    Equal,
    InverseDistance,        ///< 1/d
    InverseDistanceSquared, ///< 1/d²: to first order the angle-space solution
};

/// Earth curvature and refraction of vertical angles: a sighting over the horizontal
/// distance ρ reads φ with tan φ = (Δz − (1 − k) ρ² / 2R) / ρ.
struct Refraction
{
    bool enabled = false;
    double k = 0.13;
    double earthRadius = 6'371'000.0; ///< m
    /// (1 − k) / 2R, 1/m; 0 when disabled.
    double coefficient() const { return enabled ? (1.0 - k) / (2.0 * earthRadius) : 0.0; }
};

struct SolutionSettings
{
    SolutionMethod method = SolutionMethod::Adjustment;
    RayWeighting rayWeighting = RayWeighting::Equal;
    double globalTestAlpha = 0.05;   ///< two-sided χ² test of σ0²
    double snoopingAlpha = 0.001;    ///< Baarda's w-test per observation (3.29)
    Refraction refraction;
};

struct Study
{
    std::string name;
    std::string description;
    bool hasDock = true;          ///< false: a plain intersection study, no dock outline or heat map
    double dockLength = 0, dockWidth = 0, dockDepth = 0; ///< m; the dock floor is at z = −depth
    double predockXMin = 0, predockXMax = 0, predockYMin = 0, predockYMax = 0, predockZ = 0;
    Pose pose;
    Approach approach = Approach::Network;
    std::vector<Station> stations;
    std::vector<Block> blocks;
    std::vector<CharacteristicPoint> points;
    std::vector<CommonPoint> commonPoints;
    ErrorLimits errors;
    /// Base j's frame → dock frame (identity for base 0): as given a priori in
    /// "base_frames", replaced by the measured Helmert tie once the common points are measured.
    std::vector<Similarity> baseFrames;
    std::vector<MeasuredAngle> measured;
    AngleFormat measuredFormat;           ///< how a CSV without a header is read
    std::string measuredSource;           ///< "<file>" or "<study>: measured_angles.csv", for messages
    SolutionSettings solution;
    MonteCarloSettings monteCarlo;
    std::optional<HeatMapSettings> heatMap;
    std::size_t analysisPoint = 0;        ///< the point of the figures (error vs angle, vs common points)
    int bases = 1;                        ///< number of bases (isolated approach)
    double ellipsoidMagnification = 1000; ///< 3D view: the 95 % error ellipsoids drawn this many times larger
};

/// Validate and read a study; InputError names the field ("stations[1].position_m: …").
/// `source` is the file (measured_angles.csv_file is relative to its folder).
Study parseStudy(const Json& study, const std::string& source);

/// Station k's position in the dock frame (its base's frame carried by baseFrames).
Vec3 stationInDock(const Study& study, std::size_t k);
/// The indices of the stations of a base.
std::vector<std::size_t> baseStations(const Study& study, int base);
/// Index of a characteristic point by name, or npos.
std::size_t findPointIndex(const Study& study, const std::string& name);
std::size_t findStationIndex(const Study& study, const std::string& name);

std::string distributionId(Distribution distribution);
std::string solutionMethodId(SolutionMethod method);

} // namespace verstak::dock
