#include "dock/run.h"

#include "common/error.h"
#include "common/limits.h"
#include "common/threads.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <thread>
#include <utility>

namespace verstak::dock {

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
constexpr double kArcSecond = kDegree / 3600.0;

double angleVariance(const Study& study)
{
    return ErrorSource{"", study.errors.angle, study.errors.angleDistribution}.variance();
}

Vec3 stationVariance(const Study& study)
{
    if (study.approach != Approach::Network)
        return Vec3::Zero();
    Vec3 v;
    for (int a = 0; a < 3; ++a)
        v(a) = ErrorSource{"", study.errors.station(a), study.errors.stationDistribution}.variance();
    return v;
}

/// The pair of lines of sight whose angle is closest to 90° (largest sine): the stations'
/// indices, that sine and the angle (intersectionAngle() of the pair); sine −1 with fewer
/// than two stations.
struct BestPair
{
    std::size_t first = 0, second = 0;
    double sine = -1.0, angle = 0.0;
};

BestPair bestPair(const std::vector<Vec3>& stations, const Vec3& point)
{
    BestPair best;
    for (std::size_t i = 0; i < stations.size(); ++i)
        for (std::size_t k = i + 1; k < stations.size(); ++k)
        {
            const Vec3 a = stations[i] - point, b = stations[k] - point;
            const double cross = a.cross(b).norm();
            const double s = cross / (a.norm() * b.norm());
            if (s > best.sine)
                best = {i, k, s, std::atan2(cross, a.dot(b))};
        }
    return best;
}

/// The best pair's 3D angle and the angle of the same pair in plan.
std::pair<double, double> bestIntersectionAngles(const std::vector<Vec3>& stations, const Vec3& point)
{
    const BestPair best = bestPair(stations, point);
    if (best.sine < 0.0)
        return {0.0, 0.0};
    const Vec3 flat(1.0, 1.0, 0.0);
    return {best.angle, intersectionAngle(stations[best.first].cwiseProduct(flat),
                                          stations[best.second].cwiseProduct(flat), point.cwiseProduct(flat))};
}

/// A base-frame point in the dock frame.
Vec3 inDock(const Study& study, int base, const Vec3& p)
{
    return base == 0 ? p : study.baseFrames[static_cast<std::size_t>(base)].apply(p);
}

PointResult analysePoint(const Study& study, std::size_t index, const MeasuredTarget& target,
                         const std::optional<Adjustment>& adjustment)
{
    const CharacteristicPoint& point = study.points[index];
    PointResult out;
    out.name = point.name;
    out.block = point.block;
    out.drawing = point.drawing;
    out.nominal = toDock(study.pose, point.drawing);
    out.stations = point.stations;
    out.method = study.solution.method;

    // Setting-out: each station aims at the point as its own frame sees it.
    const Vec3 inBase = point.base == 0 ? out.nominal
                                        : study.baseFrames[static_cast<std::size_t>(point.base)].applyInverse(out.nominal);
    const double refraction = study.solution.refraction.coefficient();
    std::vector<Vec3> positions;
    for (const std::size_t k : point.stations)
    {
        const Vec3& T = study.stations[k].position;
        positions.push_back(stationInDock(study, k));
        SightAngles angles = sightAngles(T, inBase);
        // The instrument reads the refracted line: tan φ = (Δz − (1 − k)ρ²/2R)/ρ.
        if (refraction != 0.0)
        {
            const Vec3 d = inBase - T;
            const double rho = std::hypot(d.x(), d.y());
            angles.elevation = std::atan2(d.z() - refraction * rho * rho, rho);
        }
        out.settingOut.push_back(angles);
    }
    std::tie(out.intersectionAngle, out.horizontalAngle) = bestIntersectionAngles(positions, out.nominal);

    out.sightings = target.sightings.size();
    out.excludedRows = target.excluded;
    out.measured = out.sightings >= 2;
    if (out.measured)
    {
        if (auto md = minimumDistancePoint(study, target.sightings, study.solution.rayWeighting))
        {
            md->point = inDock(study, point.base, md->point);
            out.minDistance = md;
        }
        if (auto pt = planeTrigPoint(study, target.sightings))
        {
            pt->point = inDock(study, point.base, pt->point);
            out.planeTrig = pt;
        }
        if (adjustment)
            for (std::size_t a = 0; a < adjustment->points.size(); ++a)
                if (!adjustment->points[a].common && adjustment->points[a].index == index)
                    out.adjusted = a;
        if (!out.minDistance)
            throw InputError(study.measuredSource, "point " + point.name + ": the measured lines of sight are parallel");
        // The chosen answer; the minimum-distance one when the adjustment is not available.
        out.intersection = {out.minDistance->point, out.minDistance->miss};
        if (out.method == SolutionMethod::PlaneTrig && out.planeTrig)
            out.intersection.point = out.planeTrig->point;
        else if (out.method == SolutionMethod::Adjustment && out.adjusted)
            out.intersection.point = adjustment->points[*out.adjusted].position;
        else
            out.method = SolutionMethod::MinDistance;
        out.deviation = toShip(study.pose, out.intersection.point) - point.drawing;
    }

    const MeasurementChain chain(study, index);
    out.errorSources = chain.sources().size();
    const auto J = chain.jacobian();
    out.worstCase = worstCase(J, chain.sources());
    out.linear = propagate(J, chain.sources());
    return out;
}

AngleCurves angleCurves(const Study& study)
{
    const CharacteristicPoint& point = study.points[study.analysisPoint];
    const Vec3 target = toDock(study.pose, point.drawing);
    const Vec3 T1 = stationInDock(study, point.stations[0]);
    const Vec3 T2 = stationInDock(study, point.stations[1]);
    auto plan = [](const Vec3& v) { return std::hypot(v.x(), v.y()); };
    AngleCurves c;
    // The textbook's S and b are horizontal distances (its γ is the angle in plan).
    c.distance = 0.5 * (plan(T1 - target) + plan(T2 - target));
    c.slantDistance = 0.5 * ((T1 - target).norm() + (T2 - target).norm());
    c.base = plan(T1 - T2);
    c.sigmaAngle = std::sqrt(angleVariance(study));
    for (int degrees = 5; degrees <= 175; ++degrees)
    {
        const double gamma = degrees * kDegree;
        c.angleDeg.push_back(degrees);
        c.fixedDistance.push_back(planeIntersectionError(c.distance, c.distance, gamma, c.sigmaAngle));
        // Textbook: m = m_β √(S1² + S2²) / (ρ″ sin γ), m_β in arc-seconds.
        const double mBetaArcsec = c.sigmaAngle / kArcSecond;
        c.textbook.push_back(mBetaArcsec * std::sqrt(2.0) * c.distance / (206264.80624709636 * std::sin(gamma)));
        const double S = c.base / (2.0 * std::sin(gamma / 2.0));
        c.fixedBase.push_back(planeIntersectionError(S, S, gamma, c.sigmaAngle));
    }
    return c;
}

std::optional<CommonPointCurve> commonPointCurve(const Study& study, Progress& progress)
{
    if (study.approach != Approach::Isolated || study.bases < 2)
        return std::nullopt;
    std::size_t index = study.analysisPoint;
    if (study.points[index].base == 0)
    {
        const auto tied = std::find_if(study.points.begin(), study.points.end(), [](const auto& p) { return p.base != 0; });
        if (tied == study.points.end())
            return std::nullopt;
        index = static_cast<std::size_t>(tied - study.points.begin());
    }
    CommonPointCurve curve;
    curve.point = index;
    for (std::size_t n = 3; n <= study.commonPoints.size(); ++n)
    {
        progress.checkCancelled();
        const MeasurementChain chain(study, index, n);
        const auto J = chain.jacobian();
        const LinearPropagation linear = propagate(J, chain.sources());
        const WorstCase worst = worstCase(J, chain.sources());
        curve.count.push_back(static_cast<double>(n));
        curve.linear.push_back(std::sqrt(linear.covariance.trace()));
        curve.worst.push_back(std::max(worst.max.cwiseAbs().maxCoeff(), worst.min.cwiseAbs().maxCoeff()));
    }
    return curve;
}

/// The adjustment of the measured angles, from the minimum-distance points; empty (with
/// a warning) when it cannot be made.
std::optional<Adjustment> adjustMeasured(const Study& study, const std::vector<MeasuredTarget>& targets,
                                         const std::vector<std::optional<double>>& orientations,
                                         const std::vector<BaseTie>& ties, std::vector<std::string>& warnings)
{
    if (study.measured.empty())
        return std::nullopt;
    AdjustmentStart start;
    start.orientations = orientations;
    start.baseFrames = study.baseFrames;
    // A base without a measured tie cannot be placed by the adjustment: its sightings stay out.
    std::vector<bool> placed(static_cast<std::size_t>(study.bases), false);
    placed[0] = true;
    for (const auto& tie : ties)
        placed[static_cast<std::size_t>(tie.base)] = true;
    for (MeasuredTarget target : targets)
    {
        std::erase_if(target.sightings,
                      [&](const Sighting& s) { return !placed[static_cast<std::size_t>(study.stations[s.station].base)]; });
        std::optional<Vec3> point;
        // A start in the frame of the base with the most sightings, carried to the dock.
        for (int base = 0; base < study.bases && !point; ++base)
        {
            std::vector<Sighting> own;
            for (const auto& s : target.sightings)
                if (study.stations[s.station].base == base)
                    own.push_back(s);
            if (const auto md = minimumDistancePoint(study, own, RayWeighting::Equal))
                point = inDock(study, base, md->point);
        }
        start.points.push_back(point);
        start.targets.push_back(std::move(target));
    }
    if (std::none_of(start.points.begin(), start.points.end(), [](const auto& p) { return p.has_value(); }))
        return std::nullopt;
    try
    {
        return adjust(study, start);
    }
    catch (const NumericError& e)
    {
        warnings.push_back(std::string("adjustment not possible: ") + e.what() +
                           "; the points are the minimum-distance intersections");
    }
    catch (const InputError& e)
    {
        warnings.push_back(std::string("adjustment not possible: ") + e.what());
    }
    return std::nullopt;
}

/// The pose fit to the measured points: weights from the adjustment's cofactors (the
/// correlations through shared stations kept) and the drawing errors of the block.
void fitMeasuredPose(const Study& study, Result& result)
{
    if (!result.adjustment)
        return;
    std::vector<Vec3> drawing, measured;
    std::vector<std::size_t> adjusted;
    for (const auto& p : result.points)
        if (p.measured && p.adjusted)
        {
            drawing.push_back(p.drawing);
            measured.push_back(p.intersection.point);
            adjusted.push_back(*p.adjusted);
            result.poseFitPoints.push_back(p.name);
        }
    if (drawing.size() < 3)
    {
        result.poseFitPoints.clear();
        return;
    }
    const auto n = static_cast<Eigen::Index>(drawing.size());
    Eigen::MatrixXd C(3 * n, 3 * n);
    const Mat3 R = rotation(study.pose);
    Vec3 drawingVariance;
    for (int a = 0; a < 3; ++a)
        drawingVariance(a) = ErrorSource{"", study.errors.drawing(a), study.errors.drawingDistribution}.variance();
    const Mat3 drawingCovariance = R * drawingVariance.asDiagonal() * R.transpose();
    for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = 0; j < n; ++j)
        {
            Mat3 block = result.adjustment->cofactor(adjusted[static_cast<std::size_t>(i)],
                                                     adjusted[static_cast<std::size_t>(j)]);
            if (i == j)
                block += drawingCovariance;
            C.block<3, 3>(3 * i, 3 * j) = block;
        }
    result.poseFit = fitPose(drawing, measured, C, study.pose);
    if (!result.poseFit)
    {
        result.warnings.push_back("pose fit not possible: the measured points are (nearly) collinear");
        result.poseFitPoints.clear();
        return;
    }
    for (std::size_t i = 0, m = 0; i < result.points.size(); ++i)
        if (m < result.poseFitPoints.size() && result.points[i].name == result.poseFitPoints[m])
            result.points[i].deviationFitted = result.poseFit->deviations[m++];
}

} // namespace

HeatMap heatMap(const Study& study, const HeatMapSettings& settings, int threads)
{
    const auto started = std::chrono::steady_clock::now();
    HeatMap map;
    map.point = settings.point;
    map.station = settings.movingStation;
    const CharacteristicPoint& point = study.points[settings.point];
    const Vec3 target = toDock(study.pose, point.drawing);
    const double height = stationInDock(study, settings.movingStation).z();
    for (int i = 0; i < settings.nx; ++i)
        map.x.push_back(study.predockXMin + (study.predockXMax - study.predockXMin) * i / (settings.nx - 1));
    for (int i = 0; i < settings.ny; ++i)
        map.y.push_back(study.predockYMin + (study.predockYMax - study.predockYMin) * i / (settings.ny - 1));
    map.error.assign(map.x.size() * map.y.size(), std::nullopt);
    map.angle.assign(map.error.size(), 0.0);
    const double angleVar = angleVariance(study);
    const Vec3 stationVar = stationVariance(study);
    std::size_t movingSlot = 0;
    std::vector<Vec3> stations;
    IntersectionTerms fixedTerms; // the stations that stay where they are
    for (std::size_t s = 0; s < point.stations.size(); ++s)
    {
        const Vec3 position = stationInDock(study, point.stations[s]);
        if (point.stations[s] == settings.movingStation)
            movingSlot = s;
        else
            fixedTerms.add(position, target, angleVar, stationVar);
        stations.push_back(position);
    }
    // Rows are handed out a few at a time as threads ask for them (not dealt out in a
    // fixed pattern), so that a thread the system runs later or slower than the others
    // does not hold the map back. Each thread moves the station in its own copy of the
    // list (one copy shared by all threads was a race: a thread could evaluate another
    // thread's candidate, and the threads fought over the cache line on every cell).
    constexpr std::size_t kRowsPerTake = 4;
    std::atomic<std::size_t> nextRow{0};
    auto rowJob = [&] {
        std::vector<Vec3> sighting = stations;
        for (std::size_t first = nextRow.fetch_add(kRowsPerTake); first < map.y.size();
             first = nextRow.fetch_add(kRowsPerTake))
            for (std::size_t iy = first; iy < std::min(map.y.size(), first + kRowsPerTake); ++iy)
                for (std::size_t ix = 0; ix < map.x.size(); ++ix)
                {
                    const Vec3 moving(map.x[ix], map.y[iy], height);
                    const Vec3 d = target - moving;
                    if (d.x() * d.x() + d.y() * d.y() < 0.01 * 0.01)
                        continue;
                    sighting[movingSlot] = moving;
                    const BestPair best = bestPair(sighting, target);
                    if (best.sine < 1e-3) // lines of sight (nearly) parallel
                        continue;
                    IntersectionTerms terms = fixedTerms;
                    terms.add(moving, target, angleVar, stationVar);
                    const double e = std::sqrt(std::max(0.0, terms.covarianceTrace()));
                    if (std::isfinite(e))
                    {
                        map.error[iy * map.x.size() + ix] = e;
                        map.angle[iy * map.x.size() + ix] = best.angle;
                    }
                }
    };
    runOnThreads(resolveThreadCount(threads), [&](int) { rowJob(); });
    bool found = false;
    for (std::size_t iy = 0; iy < map.y.size(); ++iy)
        for (std::size_t ix = 0; ix < map.x.size(); ++ix)
            if (const auto& e = map.error[iy * map.x.size() + ix]; e && (!found || *e < map.bestError))
            {
                found = true;
                map.bestError = *e;
                map.best = Vec3(map.x[ix], map.y[iy], height);
            }
    if (!found)
        throw InputError("heat_map", "no candidate position on the pre-dock area can sight the point");
    map.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return map;
}

Result runStudy(const Study& input, Progress& progress)
{
    Result result;
    Study study = input;
    result.orientations = circleOrientations(study);
    const std::vector<MeasuredTarget> targets = measuredTargets(study, result.orientations);
    result.ties = measuredTies(study, targets, result.warnings);
    for (const auto& tie : result.ties)
        study.baseFrames[static_cast<std::size_t>(tie.base)] = tie.transform;
    result.baseFrames = study.baseFrames;
    result.adjustment = adjustMeasured(study, targets, result.orientations, result.ties, result.warnings);

    const double steps = static_cast<double>(study.points.size()) + 2.0;
    for (std::size_t i = 0; i < study.points.size(); ++i)
    {
        progress.report(static_cast<double>(i) / steps, "point " + study.points[i].name);
        PointResult point = analysePoint(study, i, targets[i], result.adjustment);
        if (point.sightings == 1)
            result.warnings.push_back("point " + point.name + ": measured from 1 station only; not measured");
        const MeasurementChain chain(study, i);
        point.monteCarlo = monteCarlo(chain, study.monteCarlo, i, &progress);
        if (!point.monteCarlo.converged)
            result.warnings.push_back("point " + point.name + ": Monte Carlo did not stabilise within " +
                                      std::to_string(point.monteCarlo.trials) + " trials (max_trials)");
        result.points.push_back(std::move(point));
    }
    fitMeasuredPose(study, result);
    result.plausibility = checkPlausibility(input);
    for (const auto& issue : result.plausibility)
        result.warnings.push_back("IMPLAUSIBLE " + (issue.subject.empty() ? std::string("measured angles") : issue.subject) +
                                  ": " + issue.problem + (issue.cause.empty() ? "" : "; likely cause: " + issue.cause));
    if (result.adjustment && result.adjustment->redundancy > 0 &&
        result.adjustment->sigma0Squared > kImplausibleResidualRatio * kImplausibleResidualRatio &&
        result.plausibility.empty())
        result.warnings.push_back("IMPLAUSIBLE adjustment: σ̂0 = " +
                                  formatNumber(std::sqrt(result.adjustment->sigma0Squared), 3) +
                                  ", the residuals are that many times what δT predicts");
    progress.report(static_cast<double>(study.points.size()) / steps, "tie error vs common points");
    result.commonPoints = commonPointCurve(study, progress);
    result.angles = angleCurves(study);
    if (study.heatMap)
    {
        progress.report((steps - 1.0) / steps, "placement heat map");
        result.heatMap = heatMap(study, *study.heatMap, study.monteCarlo.threads);
    }
    progress.report(1.0, "done");
    return result;
}

Domain domain()
{
    Command run;
    run.name = "run";
    run.usage = "STUDY.json";
    run.summary = "setting-out angles, forward intersection, deviations from the drawing and the error analysis "
                  "(worst case of (7), first-order covariance, JCGM 101 Monte Carlo), tie error vs common points, "
                  "placement heat map";
    run.inputIsStudy = true;
    run.run = [](const CommandInput& in, Progress& progress) {
        const Study study = parseStudy(in.study, in.path);
        // The Monte Carlo keeps every trial of a point (a 3-vector) until it is summarised.
        checkWork(static_cast<double>(study.monteCarlo.maxTrials) * sizeof(Vec3), kMemoryLimitBytes,
                  "monte_carlo.max_trials", "bytes of memory", in.allowLarge);
        return makeRunOutput(study, runStudy(study, progress));
    };
    Domain dock;
    dock.id = "dock";
    dock.title = "Dock — ship structure measurement with theodolites";
    dock.commands = {run};
    dock.validate = [](const Json& study, const std::string& source) { parseStudy(study, source); };
    return dock;
}

} // namespace verstak::dock
