// From measured rows to lines of sight, and the two direct answers of a forward
// intersection: the point closest to the lines of sight (optionally weighted 1/d or 1/d²)
// and the classic plane intersection of the horizontal angles with trigonometric heights.
// Also the stations' orientation from their backsights (circle readings) and the measured
// Helmert tie of isolated bases: the preliminary solution the adjustment starts from.
#pragma once

#include "dock/study.h"

#include <optional>
#include <string>
#include <vector>

namespace verstak::dock {

/// A measured line of sight in its station's base frame.
struct Sighting
{
    std::size_t station = 0;
    std::size_t row = 0;  ///< index into Study::measured
    SightAngles angles;   ///< A oriented, φ as read (before any refraction correction)
};

/// A point the measurements determine (characteristic or, for isolated bases, common) with
/// its used sightings, and the rows of it that are not used.
struct MeasuredTarget
{
    std::string name;
    bool common = false;
    std::size_t index = 0;              ///< into Study::points or Study::commonPoints
    std::vector<Sighting> sightings;    ///< used: stations of its subset (any base for a common point)
    std::vector<std::size_t> excluded;  ///< rows of stations outside the point's subset
};

/// Orientation ω (A = ω − Hz) of every station read by its horizontal circle, from its
/// backsights to stations and (network) common points: the circular mean of A_known + Hz.
/// Empty for stations that read oriented angles.
std::vector<std::optional<double>> circleOrientations(const Study& study);

/// The oriented angles of a row (needs the station's orientation for a circle reading).
SightAngles orientedAngles(const MeasuredAngle& row, const std::optional<double>& orientation);

/// What a backsight row sights: a station or, in the network approach, a common point.
/// Empty for a row to a measured point.
std::optional<Vec3> backsightTarget(const Study& study, const MeasuredAngle& row);

/// Every characteristic point and (isolated approach) common point with its sightings.
std::vector<MeasuredTarget> measuredTargets(const Study& study, const std::vector<std::optional<double>>& orientations);

struct PointSolution
{
    Vec3 point = Vec3::Zero();  ///< in the stations' frame
    /// Minimum distance: twice the RMS distance to the lines of sight (two lines: the
    /// common perpendicular). Plane intersection: the same in plan.
    double miss = 0.0;
    double heightSpread = 0.0;  ///< plane intersection: largest − smallest single trigonometric height
};

/// The point closest to the lines of sight, the lines weighted as asked (the distances
/// from a first unweighted solution); vertical angles corrected for curvature and
/// refraction when enabled. All sightings from stations of one frame. Empty when the lines
/// are parallel or fewer than 2.
std::optional<PointSolution> minimumDistancePoint(const Study& study, const std::vector<Sighting>& sightings,
                                                  RayWeighting weighting);

/// The classic answer: the least-squares intersection of the horizontal lines of sight in
/// plan, then the height from each station z0 + ρ tan φ (+ (1 − k)ρ²/2R), averaged with
/// weights 1/ρ² (a height's error grows with ρ).
std::optional<PointSolution> planeTrigPoint(const Study& study, const std::vector<Sighting>& sightings);

/// The measured tie of an isolated base j ≥ 1 to base 0: the Helmert transform fitted to
/// the common points intersected by both bases.
struct BaseTie
{
    int base = 0;
    std::vector<std::string> commonPoints;         ///< names of the points used
    Similarity transform;                          ///< base j frame → base 0 (dock) frame
    double rmsResidual = 0.0;                      ///< m, over the common points
};

/// The ties of every base j ≥ 1 whose common points are measured from both bases
/// (minimum-distance intersections); a base without enough of them gets a warning.
std::vector<BaseTie> measuredTies(const Study& study, const std::vector<MeasuredTarget>& targets,
                                  std::vector<std::string>& warnings);

} // namespace verstak::dock
