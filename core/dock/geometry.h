// Dock geometry: the dock/ship frames and the theodolite's lines of sight.
//
//   dock frame xyz (x along the dock, y across, z up); ship frame x1y1z1 with origin O1 at
//   (a, b, c) and turned by yaw ψ (z), pitch ϑ (y), roll γ (x) in the order ψ → ϑ → γ:
//   p = R p1 + (a, b, c),  R = Rz(ψ) Ry(ϑ) Rx(γ)  (the article's l, m, n cosines).
#pragma once

#include <Eigen/Dense>

#include <optional>
#include <vector>

namespace verstak::dock {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

/// Pose of the ship frame in the dock frame; angles in radians, offset in metres.
struct Pose
{
    Vec3 offset = Vec3::Zero(); ///< (a, b, c)
    double yaw = 0.0;           ///< ψ about z
    double pitch = 0.0;         ///< ϑ about y
    double roll = 0.0;          ///< γ about x
};

/// R = Rz(ψ) Ry(ϑ) Rx(γ), columns = ship axes in the dock frame.
Mat3 rotation(double yaw, double pitch, double roll);
Mat3 rotation(const Pose& pose);
/// Drawing (ship-frame) coordinates → dock frame: p = R p1 + (a, b, c).
Vec3 toDock(const Pose& pose, const Vec3& drawing);
/// Dock frame → drawing coordinates: p1 = Rᵀ (p − (a, b, c)).
Vec3 toShip(const Pose& pose, const Vec3& dock);

/// Theodolite setting: azimuth A = atan2(Δy, Δx), elevation φ = atan2(Δz, ρ); radians.
struct SightAngles
{
    double azimuth = 0.0;
    double elevation = 0.0;
};

SightAngles sightAngles(const Vec3& station, const Vec3& point);
/// Unit direction of the line of sight set to (A, φ).
Vec3 sightDirection(const SightAngles& angles);

struct Ray
{
    Vec3 origin;
    Vec3 direction; ///< unit
};

struct Intersection
{
    Vec3 point = Vec3::Zero();
    /// Twice the RMS distance of the point to the lines of sight: for two lines this is the
    /// length of their common perpendicular (the classical miss distance).
    double miss = 0.0;
};

/// Least-squares forward intersection: the point closest to all lines of sight,
/// Σ (I − u uᵀ)(S − T) = 0; for two lines, the midpoint of the common perpendicular.
/// Empty when the lines are (numerically) parallel.
std::optional<Intersection> intersect(const std::vector<Ray>& rays);
/// The same with a weight per line: Σ w (I − u uᵀ)(S − T) = 0 (the miss stays unweighted).
std::optional<Intersection> intersect(const std::vector<Ray>& rays, const std::vector<double>& weights);

/// Angle between two lines of sight at the point they meet, radians in [0, π].
double intersectionAngle(const Vec3& stationA, const Vec3& stationB, const Vec3& point);

/// Least-squares similarity (Helmert, 7 parameters: scale, rotation, translation) that maps
/// `from` onto `to`: to ≈ scale · R · from + t (Umeyama's closed form via SVD).
struct Similarity
{
    double scale = 1.0;
    Mat3 rotation = Mat3::Identity();
    Vec3 translation = Vec3::Zero();
    Vec3 apply(const Vec3& p) const { return scale * rotation * p + translation; }
    Vec3 applyInverse(const Vec3& p) const { return rotation.transpose() * (p - translation) / scale; }
};

/// Empty when fewer than 3 points or the points are (nearly) collinear.
std::optional<Similarity> fitSimilarity(const std::vector<Vec3>& from, const std::vector<Vec3>& to);

} // namespace verstak::dock
