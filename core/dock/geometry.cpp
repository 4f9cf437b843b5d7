#include "dock/geometry.h"

#include <cmath>

namespace verstak::dock {

Mat3 rotation(double yaw, double pitch, double roll)
{
    const double cy = std::cos(yaw), sy = std::sin(yaw);
    const double cp = std::cos(pitch), sp = std::sin(pitch);
    const double cr = std::cos(roll), sr = std::sin(roll);
    Mat3 R;
    // The spec's matrix, ψ → ϑ → γ; its columns are the article's (l, m, n) cosines.
    R << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr, //
        sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,  //
        -sp, cp * sr, cp * cr;
    return R;
}

Mat3 rotation(const Pose& pose)
{
    return rotation(pose.yaw, pose.pitch, pose.roll);
}

Vec3 toDock(const Pose& pose, const Vec3& drawing)
{
    return rotation(pose) * drawing + pose.offset;
}

Vec3 toShip(const Pose& pose, const Vec3& dock)
{
    return rotation(pose).transpose() * (dock - pose.offset);
}

SightAngles sightAngles(const Vec3& station, const Vec3& point)
{
    const Vec3 d = point - station;
    return {std::atan2(d.y(), d.x()), std::atan2(d.z(), std::hypot(d.x(), d.y()))};
}

Vec3 sightDirection(const SightAngles& angles)
{
    const double cp = std::cos(angles.elevation);
    return {cp * std::cos(angles.azimuth), cp * std::sin(angles.azimuth), std::sin(angles.elevation)};
}

std::optional<Intersection> intersect(const std::vector<Ray>& rays)
{
    return intersect(rays, std::vector<double>(rays.size(), 1.0));
}

std::optional<Intersection> intersect(const std::vector<Ray>& rays, const std::vector<double>& weights)
{
    if (rays.size() < 2 || weights.size() != rays.size())
        return std::nullopt;
    double meanWeight = 0.0;
    for (const double w : weights)
        meanWeight += w / static_cast<double>(weights.size());
    if (!(meanWeight > 0.0))
        return std::nullopt;
    Mat3 normal = Mat3::Zero();
    Vec3 rhs = Vec3::Zero();
    for (std::size_t i = 0; i < rays.size(); ++i)
    {
        const Ray& ray = rays[i];
        const Mat3 projector = (weights[i] / meanWeight) * (Mat3::Identity() - ray.direction * ray.direction.transpose());
        normal += projector;
        rhs += projector * ray.origin;
    }
    // For two lines det Σ(I − uuᵀ) = 2 sin²γ; below 10⁻¹² (γ < 0.15″) they are parallel.
    if (!(normal.determinant() > 1e-12))
        return std::nullopt;
    Intersection result;
    result.point = normal.ldlt().solve(rhs);
    double sumSquares = 0.0;
    for (const Ray& ray : rays)
    {
        const Vec3 offset = result.point - ray.origin;
        sumSquares += (offset - ray.direction * ray.direction.dot(offset)).squaredNorm();
    }
    result.miss = 2.0 * std::sqrt(sumSquares / static_cast<double>(rays.size()));
    return result;
}

double intersectionAngle(const Vec3& stationA, const Vec3& stationB, const Vec3& point)
{
    const Vec3 a = (stationA - point).normalized();
    const Vec3 b = (stationB - point).normalized();
    return std::atan2(a.cross(b).norm(), a.dot(b));
}

std::optional<Similarity> fitSimilarity(const std::vector<Vec3>& from, const std::vector<Vec3>& to)
{
    const std::size_t n = from.size();
    if (n < 3 || to.size() != n)
        return std::nullopt;
    Vec3 meanFrom = Vec3::Zero(), meanTo = Vec3::Zero();
    for (std::size_t i = 0; i < n; ++i)
    {
        meanFrom += from[i];
        meanTo += to[i];
    }
    meanFrom /= static_cast<double>(n);
    meanTo /= static_cast<double>(n);
    Mat3 cross = Mat3::Zero();
    double spreadFrom = 0.0;
    for (std::size_t i = 0; i < n; ++i)
    {
        const Vec3 f = from[i] - meanFrom;
        cross += (to[i] - meanTo) * f.transpose();
        spreadFrom += f.squaredNorm();
    }
    cross /= static_cast<double>(n);
    spreadFrom /= static_cast<double>(n);
    const Eigen::JacobiSVD<Mat3> svd(cross, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Vec3 singular = svd.singularValues();
    // Collinear points leave the rotation about their line undetermined.
    if (!(spreadFrom > 0.0) || !(singular(1) > 1e-10 * singular(0)))
        return std::nullopt;
    Mat3 reflection = Mat3::Identity();
    if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0)
        reflection(2, 2) = -1.0;
    Similarity s;
    s.rotation = svd.matrixU() * reflection * svd.matrixV().transpose();
    s.scale = (singular.asDiagonal() * reflection).trace() / spreadFrom;
    s.translation = meanTo - s.scale * s.rotation * meanFrom;
    return s;
}

} // namespace verstak::dock
