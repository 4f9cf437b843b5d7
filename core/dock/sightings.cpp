#include "dock/sightings.h"

#include <cmath>

namespace verstak::dock {

std::optional<Vec3> backsightTarget(const Study& study, const MeasuredAngle& row)
{
    if (const std::size_t k = findStationIndex(study, row.point); k != kNone)
        return study.stations[k].position; // same base: checked by the parser
    if (study.approach == Approach::Network)
        for (const auto& c : study.commonPoints)
            if (c.name == row.point)
                return c.position;
    return std::nullopt;
}

std::vector<std::optional<double>> circleOrientations(const Study& study)
{
    std::vector<double> sumSin(study.stations.size(), 0.0), sumCos(study.stations.size(), 0.0);
    std::vector<bool> circle(study.stations.size(), false);
    for (const auto& row : study.measured)
    {
        if (row.horizontalKind != HorizontalKind::Circle)
            continue;
        const std::size_t k = findStationIndex(study, row.station);
        circle[k] = true;
        if (const auto target = backsightTarget(study, row))
        {
            const double known = sightAngles(study.stations[k].position, *target).azimuth;
            sumSin[k] += std::sin(known + row.horizontal);
            sumCos[k] += std::cos(known + row.horizontal);
        }
    }
    std::vector<std::optional<double>> orientations(study.stations.size());
    for (std::size_t k = 0; k < study.stations.size(); ++k)
        if (circle[k] && (sumSin[k] != 0.0 || sumCos[k] != 0.0))
            orientations[k] = std::atan2(sumSin[k], sumCos[k]);
    return orientations;
}

SightAngles orientedAngles(const MeasuredAngle& row, const std::optional<double>& orientation)
{
    SightAngles angles = row.angles;
    if (row.horizontalKind == HorizontalKind::Circle)
        angles.azimuth = toAzimuth(row.horizontal, HorizontalKind::Circle, orientation.value_or(0.0));
    return angles;
}

std::vector<MeasuredTarget> measuredTargets(const Study& study, const std::vector<std::optional<double>>& orientations)
{
    std::vector<MeasuredTarget> targets;
    auto collect = [&](MeasuredTarget target, const std::vector<std::size_t>* subset) {
        for (std::size_t r = 0; r < study.measured.size(); ++r)
        {
            const MeasuredAngle& row = study.measured[r];
            if (row.point != target.name)
                continue;
            const std::size_t k = findStationIndex(study, row.station);
            if (subset && std::find(subset->begin(), subset->end(), k) == subset->end())
                target.excluded.push_back(r);
            else
                target.sightings.push_back({k, r, orientedAngles(row, orientations[k])});
        }
        targets.push_back(std::move(target));
    };
    for (std::size_t i = 0; i < study.points.size(); ++i)
        collect({study.points[i].name, false, i, {}, {}}, &study.points[i].stations);
    if (study.approach == Approach::Isolated)
        for (std::size_t i = 0; i < study.commonPoints.size(); ++i)
            collect({study.commonPoints[i].name, true, i, {}, {}}, nullptr);
    return targets;
}

namespace {

/// Elevation of a line of sight in the flat frame: tan φ' = tan φ + (1 − k)ρ/2R.
double flatElevation(double elevation, double horizontalDistance, double refraction)
{
    return refraction == 0.0 ? elevation : std::atan(std::tan(elevation) + refraction * horizontalDistance);
}

} // namespace

std::optional<PointSolution> minimumDistancePoint(const Study& study, const std::vector<Sighting>& sightings,
                                                  RayWeighting weighting)
{
    if (sightings.size() < 2)
        return std::nullopt;
    const double refraction = study.solution.refraction.coefficient();
    std::vector<Ray> rays;
    std::vector<double> weights(sightings.size(), 1.0);
    for (const auto& s : sightings)
        rays.push_back({study.stations[s.station].position, sightDirection(s.angles)});
    auto hit = intersect(rays, weights);
    // The weights and the refraction correction need the distances: refine twice (the
    // distances change by parts in 10⁶ between the passes).
    const bool refine = weighting != RayWeighting::Equal || refraction != 0.0;
    for (int pass = 0; refine && hit && pass < 3; ++pass)
        for (std::size_t i = 0; i < sightings.size(); ++i)
        {
            const Vec3 d = hit->point - rays[i].origin;
            const double distance = d.norm();
            SightAngles angles = sightings[i].angles;
            angles.elevation = flatElevation(angles.elevation, std::hypot(d.x(), d.y()), refraction);
            rays[i].direction = sightDirection(angles);
            weights[i] = weighting == RayWeighting::InverseDistance        ? 1.0 / distance
                         : weighting == RayWeighting::InverseDistanceSquared ? 1.0 / (distance * distance)
                                                                             : 1.0;
            if (i + 1 == sightings.size())
                hit = intersect(rays, weights);
        }
    if (!hit)
        return std::nullopt;
    PointSolution solution;
    solution.point = hit->point;
    solution.miss = hit->miss;
    return solution;
}

std::optional<PointSolution> planeTrigPoint(const Study& study, const std::vector<Sighting>& sightings)
{
    if (sightings.size() < 2)
        return std::nullopt;
    // Plan: Σ n nᵀ X = Σ n nᵀ T with n the normal of each horizontal line of sight.
    Eigen::Matrix2d normal = Eigen::Matrix2d::Zero();
    Eigen::Vector2d rhs = Eigen::Vector2d::Zero();
    for (const auto& s : sightings)
    {
        const Eigen::Vector2d n(-std::sin(s.angles.azimuth), std::cos(s.angles.azimuth));
        const Eigen::Vector2d T = study.stations[s.station].position.head<2>();
        normal += n * n.transpose();
        rhs += n * n.dot(T);
    }
    // As for the 3D lines: det = Σ sin² of the pairs' angles; below 10⁻¹² they are parallel.
    if (!(normal.determinant() > 1e-12 * static_cast<double>(sightings.size() * sightings.size())))
        return std::nullopt;
    const Eigen::Vector2d plan = normal.ldlt().solve(rhs);
    const double refraction = study.solution.refraction.coefficient();
    double sumWeights = 0.0, sumHeights = 0.0, squares = 0.0, low = 0.0, high = 0.0;
    for (std::size_t i = 0; i < sightings.size(); ++i)
    {
        const Vec3& T = study.stations[sightings[i].station].position;
        const Eigen::Vector2d offset = plan - T.head<2>();
        const double rho = offset.norm();
        const double height = T.z() + rho * std::tan(sightings[i].angles.elevation) + refraction * rho * rho;
        sumWeights += 1.0 / (rho * rho);
        sumHeights += height / (rho * rho);
        low = i == 0 ? height : std::min(low, height);
        high = i == 0 ? height : std::max(high, height);
        const Eigen::Vector2d n(-std::sin(sightings[i].angles.azimuth), std::cos(sightings[i].angles.azimuth));
        squares += std::pow(n.dot(offset), 2);
    }
    PointSolution solution;
    solution.point = Vec3(plan.x(), plan.y(), sumHeights / sumWeights);
    solution.miss = 2.0 * std::sqrt(squares / static_cast<double>(sightings.size()));
    solution.heightSpread = high - low;
    return solution;
}

std::vector<BaseTie> measuredTies(const Study& study, const std::vector<MeasuredTarget>& targets,
                                  std::vector<std::string>& warnings)
{
    std::vector<BaseTie> ties;
    if (study.approach != Approach::Isolated)
        return ties;
    for (int base = 1; base < study.bases; ++base)
    {
        BaseTie tie;
        tie.base = base;
        std::vector<Vec3> local, dock;
        for (const auto& target : targets)
        {
            if (!target.common)
                continue;
            std::vector<Sighting> fromReference, fromBase;
            for (const auto& s : target.sightings)
                (study.stations[s.station].base == 0 ? fromReference : fromBase).push_back(s);
            std::erase_if(fromBase, [&](const Sighting& s) { return study.stations[s.station].base != base; });
            const auto inReference = minimumDistancePoint(study, fromReference, study.solution.rayWeighting);
            const auto inBase = minimumDistancePoint(study, fromBase, study.solution.rayWeighting);
            if (inReference && inBase)
            {
                dock.push_back(inReference->point);
                local.push_back(inBase->point);
                tie.commonPoints.push_back(target.name);
            }
        }
        const auto fit = fitSimilarity(local, dock);
        if (!fit)
        {
            if (!study.measured.empty())
                warnings.push_back("base " + std::to_string(base) + ": " + std::to_string(local.size()) +
                                   " common points measured from both bases (3 non-collinear needed); its points "
                                   "are placed by the a-priori base frame");
            continue;
        }
        tie.transform = *fit;
        double squares = 0.0;
        for (std::size_t i = 0; i < local.size(); ++i)
            squares += (fit->apply(local[i]) - dock[i]).squaredNorm();
        tie.rmsResidual = std::sqrt(squares / static_cast<double>(local.size()));
        ties.push_back(std::move(tie));
    }
    return ties;
}

} // namespace verstak::dock
