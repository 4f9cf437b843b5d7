#include "dock/run.h"

#include "common/error.h"
#include "common/limits.h"
#include "common/threads.h"

#include <algorithm>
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
constexpr double kEllipsoidScale95 = 2.7954834829151074; // √χ²₃(0.95): the 95 % ellipsoid in 1σ units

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

/// The pair of lines of sight whose angle is closest to 90° (largest sine).
double bestIntersectionAngle(const std::vector<Vec3>& stations, const Vec3& point)
{
    double best = 0.0, bestSine = -1.0;
    for (std::size_t i = 0; i < stations.size(); ++i)
        for (std::size_t k = i + 1; k < stations.size(); ++k)
        {
            const double angle = intersectionAngle(stations[i], stations[k], point);
            if (std::sin(angle) > bestSine)
            {
                bestSine = std::sin(angle);
                best = angle;
            }
        }
    return best;
}

/// Intersection of the measured lines of sight to `name` from `stations`; empty unless
/// every one of them has a measurement.
std::optional<Vec3> measuredIntersection(const Study& study, const std::string& name,
                                         const std::vector<std::size_t>& stations)
{
    std::vector<Ray> rays;
    for (const std::size_t k : stations)
        for (const auto& row : study.measured)
            if (row.point == name && row.station == study.stations[k].name)
                rays.push_back({study.stations[k].position, sightDirection(row.angles)});
    if (rays.size() != stations.size())
        return std::nullopt;
    const auto hit = intersect(rays);
    return hit ? std::optional<Vec3>(hit->point) : std::nullopt;
}

std::vector<BaseTie> measuredTies(const Study& study, std::vector<std::string>& warnings)
{
    std::vector<BaseTie> ties;
    if (study.approach != Approach::Isolated || study.measured.empty())
        return ties;
    auto baseStations = [&](int base) {
        std::vector<std::size_t> list;
        for (std::size_t k = 0; k < study.stations.size(); ++k)
            if (study.stations[k].base == base)
                list.push_back(k);
        return list;
    };
    const std::vector<std::size_t> reference = baseStations(0);
    for (int base = 1; base < study.bases; ++base)
    {
        const std::vector<std::size_t> own = baseStations(base);
        BaseTie tie;
        tie.base = base;
        std::vector<Vec3> local, dock;
        for (const auto& c : study.commonPoints)
        {
            const auto inReference = measuredIntersection(study, c.name, reference);
            const auto inBase = measuredIntersection(study, c.name, own);
            if (inReference && inBase)
            {
                dock.push_back(*inReference);
                local.push_back(*inBase);
                tie.commonPoints.push_back(c.name);
            }
        }
        const auto fit = fitSimilarity(local, dock);
        if (!fit)
        {
            warnings.push_back("base " + std::to_string(base) + ": " + std::to_string(local.size()) +
                               " common points measured from both bases (3 non-collinear needed); its measurements "
                               "are taken as given in the dock frame");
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

PointResult analysePoint(const Study& study, std::size_t index, const std::vector<BaseTie>& ties,
                         std::vector<std::string>& warnings)
{
    const CharacteristicPoint& point = study.points[index];
    PointResult out;
    out.name = point.name;
    out.block = point.block;
    out.drawing = point.drawing;
    out.nominal = toDock(study.pose, point.drawing);
    out.stations = point.stations;

    std::vector<Ray> rays;
    std::vector<Vec3> positions;
    std::size_t measuredCount = 0;
    std::vector<SightAngles> measuredAngles;
    for (const std::size_t k : point.stations)
    {
        const Vec3& T = study.stations[k].position;
        positions.push_back(T);
        out.settingOut.push_back(sightAngles(T, out.nominal));
        SightAngles used = out.settingOut.back();
        for (const auto& row : study.measured)
            if (row.point == point.name && row.station == study.stations[k].name)
            {
                used = row.angles;
                ++measuredCount;
            }
        measuredAngles.push_back(used);
    }
    out.measured = measuredCount == point.stations.size();
    if (measuredCount > 0 && !out.measured)
        warnings.push_back("point " + point.name + ": measured from " + std::to_string(measuredCount) + " of " +
                           std::to_string(point.stations.size()) +
                           " stations; the intersection uses the setting-out angles");
    for (std::size_t s = 0; s < point.stations.size(); ++s)
        rays.push_back({positions[s], sightDirection(out.measured ? measuredAngles[s] : out.settingOut[s])});
    const auto hit = intersect(rays);
    if (!hit)
        throw InputError("measured_angles", "point " + point.name + ": the measured lines of sight are parallel");
    out.intersection = *hit;
    // A point measured by an isolated base is in that base's frame: carry it into the dock
    // frame by the base's measured Helmert tie.
    if (out.measured && study.approach == Approach::Isolated && point.base != 0)
        for (const auto& tie : ties)
            if (tie.base == point.base)
                out.intersection.point = tie.transform.apply(out.intersection.point);
    out.deviation = toShip(study.pose, out.intersection.point) - point.drawing;
    out.intersectionAngle = bestIntersectionAngle(positions, out.nominal);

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
    const Vec3& T1 = study.stations[point.stations[0]].position;
    const Vec3& T2 = study.stations[point.stations[1]].position;
    AngleCurves c;
    c.distance = 0.5 * ((T1 - target).norm() + (T2 - target).norm());
    c.base = (T1 - T2).norm();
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

Json vec(const Vec3& v, double scale = 1.0)
{
    return Json::array({v(0) * scale, v(1) * scale, v(2) * scale});
}

Json mat(const Mat3& m, double scale = 1.0)
{
    Json rows = Json::array();
    for (int i = 0; i < 3; ++i)
        rows.push_back(Json::array({m(i, 0) * scale, m(i, 1) * scale, m(i, 2) * scale}));
    return rows;
}

std::string mm(double metres, int digits = 4)
{
    return formatNumber(metres * 1e3, digits);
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
    const double height = study.stations[settings.movingStation].position.z();
    for (int i = 0; i < settings.nx; ++i)
        map.x.push_back(study.predockXMin + (study.predockXMax - study.predockXMin) * i / (settings.nx - 1));
    for (int i = 0; i < settings.ny; ++i)
        map.y.push_back(study.predockYMin + (study.predockYMax - study.predockYMin) * i / (settings.ny - 1));
    map.error.assign(map.x.size() * map.y.size(), std::nullopt);
    map.angle.assign(map.error.size(), 0.0);
    const double angleVar = angleVariance(study);
    const Vec3 stationVar = stationVariance(study);
    std::size_t movingSlot = 0;
    std::vector<Vec3> fixedStations;
    for (std::size_t s = 0; s < point.stations.size(); ++s)
    {
        if (point.stations[s] == settings.movingStation)
            movingSlot = s;
        fixedStations.push_back(study.stations[point.stations[s]].position);
    }
    auto rowJob = [&](std::size_t first, std::size_t step) {
        std::vector<Vec3> stations = fixedStations;
        for (std::size_t iy = first; iy < map.y.size(); iy += step)
            for (std::size_t ix = 0; ix < map.x.size(); ++ix)
            {
                stations[movingSlot] = Vec3(map.x[ix], map.y[iy], height);
                const Vec3 d = target - stations[movingSlot];
                if (std::hypot(d.x(), d.y()) < 0.01)
                    continue;
                const double angle = bestIntersectionAngle(stations, target);
                if (std::sin(angle) < 1e-3) // lines of sight (nearly) parallel
                    continue;
                const Mat3 C = intersectionCovariance(stations, target, angleVar, stationVar);
                const double e = std::sqrt(std::max(0.0, C.trace()));
                if (std::isfinite(e))
                {
                    map.error[iy * map.x.size() + ix] = e;
                    map.angle[iy * map.x.size() + ix] = angle;
                }
            }
    };
    const auto count = static_cast<std::size_t>(resolveThreadCount(threads));
    runOnThreads(static_cast<int>(count), [&](int t) { rowJob(static_cast<std::size_t>(t), count); });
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

Result runStudy(const Study& study, Progress& progress)
{
    Result result;
    result.ties = measuredTies(study, result.warnings);
    const double steps = static_cast<double>(study.points.size()) + 2.0;
    for (std::size_t i = 0; i < study.points.size(); ++i)
    {
        progress.report(static_cast<double>(i) / steps, "point " + study.points[i].name);
        PointResult point = analysePoint(study, i, result.ties, result.warnings);
        const MeasurementChain chain(study, i);
        point.monteCarlo = monteCarlo(chain, study.monteCarlo, i, &progress);
        if (!point.monteCarlo.converged)
            result.warnings.push_back("point " + point.name + ": Monte Carlo did not stabilise within " +
                                      std::to_string(point.monteCarlo.trials) + " trials (max_trials)");
        result.points.push_back(std::move(point));
    }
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

RunOutput makeRunOutput(const Study& study, const Result& result)
{
    RunOutput out;
    out.title = "Dock — " + study.name;
    const bool network = study.approach == Approach::Network;
    out.parameters = {
        {"approach", network ? "geodetic network" : "isolated bases (Helmert tie)"},
        {"pose a, b, c (m)", formatNumber(study.pose.offset(0)) + ", " + formatNumber(study.pose.offset(1)) + ", " +
                                 formatNumber(study.pose.offset(2))},
        {"pose ψ, ϑ, γ (°)", formatNumber(study.pose.yaw / kDegree) + ", " + formatNumber(study.pose.pitch / kDegree) +
                                 ", " + formatNumber(study.pose.roll / kDegree)},
        {"δT (″)", formatNumber(study.errors.angle / kArcSecond) + " " + distributionId(study.errors.angleDistribution)},
        {"stations", std::to_string(study.stations.size())},
        {"points", std::to_string(study.points.size())},
        {"Monte Carlo seed", std::to_string(study.monteCarlo.seed)},
    };
    if (network)
        out.parameters.push_back({"station error limits (mm)", mm(study.errors.station(0)) + ", " +
                                                                   mm(study.errors.station(1)) + ", " +
                                                                   mm(study.errors.station(2))});
    else
        out.parameters.push_back({"common points", std::to_string(study.commonPoints.size())});

    // ---- result.json ----
    Json points = Json::array();
    for (const auto& p : result.points)
    {
        Json settingOut = Json::array();
        for (std::size_t s = 0; s < p.stations.size(); ++s)
            settingOut.push_back({{"station", study.stations[p.stations[s]].name},
                                  {"A_deg", p.settingOut[s].azimuth / kDegree},
                                  {"phi_deg", p.settingOut[s].elevation / kDegree}});
        Json intervals = Json::array();
        for (int a = 0; a < 3; ++a)
            intervals.push_back(Json::array({p.monteCarlo.low(a) * 1e3, p.monteCarlo.high(a) * 1e3}));
        points.push_back({
            {"name", p.name},
            {"block", p.block},
            {"drawing_m", vec(p.drawing)},
            {"nominal_dock_m", vec(p.nominal)},
            {"setting_out", settingOut},
            {"intersection",
             {{"x_m", p.intersection.point(0)},
              {"y_m", p.intersection.point(1)},
              {"z_m", p.intersection.point(2)},
              {"miss_mm", p.intersection.miss * 1e3},
              {"angle_deg", p.intersectionAngle / kDegree},
              {"from_measured_angles", p.measured}}},
            {"deviation", {{"frame", "ship"}, {"d_mm", vec(p.deviation, 1e3)}, {"norm_mm", p.deviation.norm() * 1e3}}},
            {"worst_case",
             {{"frame", "dock"},
              {"min_mm", vec(p.worstCase.min, 1e3)},
              {"max_mm", vec(p.worstCase.max, 1e3)},
              {"terms", p.worstCase.terms},
              {"all_sign_combinations", p.worstCase.enumerated}}},
            {"covariance",
             {{"frame", "dock"},
              {"matrix_mm2", mat(p.linear.covariance, 1e6)},
              {"std_mm", vec(p.linear.covariance.diagonal().cwiseMax(0.0).cwiseSqrt(), 1e3)},
              {"ellipsoid_semi_axes_1sigma_mm", vec(p.linear.semiAxes, 1e3)},
              {"ellipsoid_axes_columns", mat(p.linear.axes)},
              {"ellipsoid_scale_95", kEllipsoidScale95}}},
            {"monte_carlo",
             {{"frame", "dock"},
              {"mean_mm", vec(p.monteCarlo.mean, 1e3)},
              {"std_mm", vec(p.monteCarlo.std, 1e3)},
              {"interval_95_mm", intervals},
              {"coverage", study.monteCarlo.coverage},
              {"trials", p.monteCarlo.trials},
              {"converged", p.monteCarlo.converged},
              {"tolerance_mm", vec(p.monteCarlo.tolerance, 1e3)},
              {"seconds", p.monteCarlo.seconds}}},
            {"error_sources", p.errorSources},
        });
    }
    out.result = {{"domain", "dock"}, {"study", study.name}, {"approach", network ? "network" : "isolated"},
                  {"points", points}};
    Json warnings = Json::array();
    for (const auto& w : result.warnings)
        warnings.push_back(w);
    out.result["warnings"] = warnings;
    Json ties = Json::array();
    for (const auto& tie : result.ties)
    {
        const Eigen::AngleAxisd turn(tie.transform.rotation);
        ties.push_back({{"base", tie.base},
                        {"common_points", tie.commonPoints},
                        {"scale_ppm", (tie.transform.scale - 1.0) * 1e6},
                        {"rotation_arcsec", turn.angle() / kArcSecond},
                        {"rotation_matrix", mat(tie.transform.rotation)},
                        {"translation_mm", vec(tie.transform.translation, 1e3)},
                        {"rms_residual_mm", tie.rmsResidual * 1e3}});
    }
    out.result["ties"] = ties;
    out.result["intersection_angle_curves"] = {{"angle_deg", result.angles.angleDeg},
                                               {"distance_m", result.angles.distance},
                                               {"base_m", result.angles.base}};
    {
        auto toMm = [](std::vector<double> v) {
            for (double& x : v)
                x *= 1e3;
            return v;
        };
        out.result["intersection_angle_curves"]["fixed_distance_mm"] = toMm(result.angles.fixedDistance);
        out.result["intersection_angle_curves"]["textbook_mm"] = toMm(result.angles.textbook);
        out.result["intersection_angle_curves"]["fixed_base_mm"] = toMm(result.angles.fixedBase);
        if (result.commonPoints)
            out.result["common_points_curve"] = {{"point", study.points[result.commonPoints->point].name},
                                                 {"count", result.commonPoints->count},
                                                 {"linear_mm", toMm(result.commonPoints->linear)},
                                                 {"worst_mm", toMm(result.commonPoints->worst)}};
    }
    if (result.heatMap)
    {
        const HeatMap& h = *result.heatMap;
        Json rows = Json::array();
        for (std::size_t iy = 0; iy < h.y.size(); ++iy)
        {
            Json row = Json::array();
            for (std::size_t ix = 0; ix < h.x.size(); ++ix)
            {
                const auto& e = h.error[iy * h.x.size() + ix];
                row.push_back(e ? Json(*e * 1e3) : Json(nullptr));
            }
            rows.push_back(std::move(row));
        }
        out.result["heat_map"] = {{"point", study.points[h.point].name},
                                  {"moving_station", study.stations[h.station].name},
                                  {"x_m", h.x},
                                  {"y_m", h.y},
                                  {"z_m", h.best(2)},
                                  {"error_mm", rows},
                                  {"note", "error_mm[iy][ix] = sqrt(trace C), first order; null where the candidate "
                                           "cannot sight the point"},
                                  {"best_m", vec(h.best)},
                                  {"best_error_mm", h.bestError * 1e3},
                                  {"seconds", h.seconds}};
    }

    // ---- figures ----
    {
        const AngleCurves& c = result.angles;
        Figure f{"error_vs_angle", "Horizontal intersection error vs intersection angle γ", "γ, °", "m, mm", {}, false,
                 false};
        auto scaled = [](const std::vector<double>& v) {
            std::vector<double> s;
            for (double x : v)
                s.push_back(x * 1e3);
            return s;
        };
        f.series.push_back({"S1 = S2 = " + formatNumber(c.distance, 4) + " m (propagation)", c.angleDeg,
                            scaled(c.fixedDistance), "#1f77b4", false, false});
        f.series.push_back({"textbook mβ·√(S1² + S2²)/(ρ″·sin γ)", c.angleDeg, scaled(c.textbook), "#ff7f0e", true, false});
        f.series.push_back({"fixed base b = " + formatNumber(c.base, 4) + " m", c.angleDeg, scaled(c.fixedBase),
                            "#2ca02c", false, false});
        f.logY = true;
        out.figures.push_back(std::move(f));
    }
    if (result.commonPoints)
    {
        const CommonPointCurve& c = *result.commonPoints;
        Figure f{"error_vs_common_points",
                 "Error of " + study.points[c.point].name + " vs number of common points (Helmert tie)",
                 "common points", "error, mm", {}, false, false};
        std::vector<double> linear, worst;
        for (std::size_t i = 0; i < c.count.size(); ++i)
        {
            linear.push_back(c.linear[i] * 1e3);
            worst.push_back(c.worst[i] * 1e3);
        }
        f.series.push_back({"√tr C (first order)", c.count, linear, "#1f77b4", false, true});
        f.series.push_back({"worst case max |Δ|", c.count, worst, "#d62728", true, true});
        out.figures.push_back(std::move(f));
    }
    if (result.heatMap)
    {
        // A markers grid: the candidates (subsampled to ≤ 50 × 50) grouped into error bands,
        // one series per band, coloured from green (small) to red (large).
        const HeatMap& h = *result.heatMap;
        std::vector<double> values;
        for (const auto& e : h.error)
            if (e)
                values.push_back(*e);
        std::sort(values.begin(), values.end());
        const int bands = 6;
        std::vector<double> edges; // quantile edges so every band is populated
        for (int b = 1; b < bands; ++b)
            edges.push_back(values[values.size() * static_cast<std::size_t>(b) / bands]);
        static const char* const colors[] = {"#1a9850", "#91cf60", "#d9ef8b", "#fee08b", "#fc8d59", "#d73027"};
        Figure f{"heat_map",
                 "Expected error of " + study.points[h.point].name + " vs position of station " +
                     study.stations[h.station].name + " (markers grid, error bands)",
                 "x, m", "y, m", {}, true, false};
        std::vector<Series> series(bands);
        for (int b = 0; b < bands; ++b)
        {
            const double lo = b == 0 ? values.front() : edges[static_cast<std::size_t>(b - 1)];
            const double hi = b == bands - 1 ? values.back() : edges[static_cast<std::size_t>(b)];
            series[static_cast<std::size_t>(b)] = {mm(lo, 3) + "–" + mm(hi, 3) + " mm", {}, {}, colors[b], false, true};
        }
        const std::size_t strideX = std::max<std::size_t>(1, (h.x.size() + 49) / 50);
        const std::size_t strideY = std::max<std::size_t>(1, (h.y.size() + 49) / 50);
        for (std::size_t iy = 0; iy < h.y.size(); iy += strideY)
            for (std::size_t ix = 0; ix < h.x.size(); ix += strideX)
                if (const auto& e = h.error[iy * h.x.size() + ix])
                {
                    const auto band = static_cast<std::size_t>(
                        std::upper_bound(edges.begin(), edges.end(), *e) - edges.begin());
                    series[band].x.push_back(h.x[ix]);
                    series[band].y.push_back(h.y[iy]);
                }
        for (auto& s : series)
            if (!s.x.empty())
                f.series.push_back(std::move(s));
        Series target{"point " + study.points[h.point].name, {toDock(study.pose, study.points[h.point].drawing).x()},
                      {toDock(study.pose, study.points[h.point].drawing).y()}, "#000000", false, true};
        f.series.push_back(std::move(target));
        Series best{"best position", {h.best.x()}, {h.best.y()}, "#0000ff", false, true};
        f.series.push_back(std::move(best));
        out.figures.push_back(std::move(f));
    }

    // ---- tables ----
    Table setting{"setting_out", "Setting-out angles", {"point", "station", "A, °", "φ, °"}, {}, true};
    Table results{"results",
                  "Intersection, deviation from the drawing (ship frame) and errors (dock frame)",
                  {"point", "x, m", "y, m", "z, m", "miss, mm", "γ, °", "dx1, mm", "dy1, mm", "dz1, mm",
                   "worst x, mm", "worst y, mm", "worst z, mm", "σ x/y/z lin, mm", "σ x/y/z MC, mm",
                   "MC 95% z, mm", "trials"},
                  {},
                  true};
    for (const auto& p : result.points)
    {
        for (std::size_t s = 0; s < p.stations.size(); ++s)
            setting.rows.push_back({p.name, study.stations[p.stations[s]].name,
                                    formatNumber(p.settingOut[s].azimuth / kDegree, 9),
                                    formatNumber(p.settingOut[s].elevation / kDegree, 9)});
        const Vec3 sigma = p.linear.covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
        auto range = [&](int a) { return "[" + mm(p.worstCase.min(a), 3) + ", " + mm(p.worstCase.max(a), 3) + "]"; };
        results.rows.push_back({p.name, formatNumber(p.intersection.point(0), 9), formatNumber(p.intersection.point(1), 9),
                                formatNumber(p.intersection.point(2), 9), mm(p.intersection.miss, 3),
                                formatNumber(p.intersectionAngle / kDegree, 4), mm(p.deviation(0), 3),
                                mm(p.deviation(1), 3), mm(p.deviation(2), 3), range(0), range(1), range(2),
                                mm(sigma(0), 3) + " / " + mm(sigma(1), 3) + " / " + mm(sigma(2), 3),
                                mm(p.monteCarlo.std(0), 3) + " / " + mm(p.monteCarlo.std(1), 3) + " / " +
                                    mm(p.monteCarlo.std(2), 3),
                                "[" + mm(p.monteCarlo.low(2), 3) + ", " + mm(p.monteCarlo.high(2), 3) + "]",
                                std::to_string(p.monteCarlo.trials)});
    }
    out.tables = {setting, results};
    if (result.heatMap)
    {
        const HeatMap& h = *result.heatMap;
        Table grid{"heat_map", "Placement heat map", {"x, m", "y, m", "error, mm", "γ, °"}, {}, false};
        for (std::size_t iy = 0; iy < h.y.size(); ++iy)
            for (std::size_t ix = 0; ix < h.x.size(); ++ix)
                if (const auto& e = h.error[iy * h.x.size() + ix])
                    grid.rows.push_back({formatNumber(h.x[ix]), formatNumber(h.y[iy]), mm(*e),
                                         formatNumber(h.angle[iy * h.x.size() + ix] / kDegree, 4)});
        out.tables.push_back(std::move(grid));
    }

    // ---- 3D scene ----
    Scene3D scene;
    scene.id = "dock";
    scene.title = "Dock, blocks, stations and lines of sight";
    scene.axisLabels = {"x, m", "y, m", "z, m"};
    const double L = study.dockLength, W = study.dockWidth, D = study.dockDepth;
    const double halfW = W / 2.0;
    scene.polylines.push_back({"dock floor", {{0, -halfW, -D}, {L, -halfW, -D}, {L, halfW, -D}, {0, halfW, -D}, {0, -halfW, -D}}, "#607d8b", 2.0});
    scene.polylines.push_back({"dock walls", {{0, -halfW, -D}, {0, -halfW, 0}, {L, -halfW, 0}, {L, -halfW, -D}}, "#455a64", 2.0});
    scene.polylines.push_back({"", {{0, halfW, -D}, {0, halfW, 0}, {L, halfW, 0}, {L, halfW, -D}}, "#455a64", 2.0});
    scene.polylines.push_back({"", {{0, -halfW, 0}, {0, halfW, 0}}, "#455a64", 2.0});
    scene.polylines.push_back({"pre-dock area",
                               {{study.predockXMin, study.predockYMin, study.predockZ},
                                {study.predockXMax, study.predockYMin, study.predockZ},
                                {study.predockXMax, study.predockYMax, study.predockZ},
                                {study.predockXMin, study.predockYMax, study.predockZ},
                                {study.predockXMin, study.predockYMin, study.predockZ}},
                               "#9e9e9e", 1.0});
    for (const auto& block : study.blocks)
    {
        auto corner = [&](int i, int j, int k) {
            const Vec3 p = toDock(study.pose, block.corner + Vec3(i * block.size(0), j * block.size(1), k * block.size(2)));
            return std::array<double, 3>{p(0), p(1), p(2)};
        };
        // Bottom and top faces as closed loops, then the four vertical edges.
        scene.polylines.push_back({"block " + block.name,
                                   {corner(0, 0, 0), corner(1, 0, 0), corner(1, 1, 0), corner(0, 1, 0), corner(0, 0, 0),
                                    corner(0, 0, 1), corner(1, 0, 1), corner(1, 1, 1), corner(0, 1, 1), corner(0, 0, 1)},
                                   "#8d6e63", 2.0});
        for (const auto& [i, j] : {std::pair{1, 0}, std::pair{1, 1}, std::pair{0, 1}})
            scene.polylines.push_back({"", {corner(i, j, 0), corner(i, j, 1)}, "#8d6e63", 2.0});
    }
    bool firstSight = true;
    for (const auto& p : result.points)
        for (const std::size_t k : p.stations)
        {
            const Vec3& T = study.stations[k].position;
            scene.polylines.push_back({std::exchange(firstSight, false) ? "lines of sight" : "",
                                       {{T(0), T(1), T(2)}, {p.nominal(0), p.nominal(1), p.nominal(2)}}, "#ffb300", 1.0});
        }
    // The 95 % error ellipsoid of each point (first order), magnified, at its intersection.
    for (const auto& p : result.points)
    {
        Ellipsoid3D ellipsoid;
        if (&p == &result.points.front()) // one legend entry for all
            ellipsoid.name = "95 % error ellipsoids ×" + formatNumber(study.ellipsoidMagnification, 4);
        ellipsoid.center = {p.intersection.point(0), p.intersection.point(1), p.intersection.point(2)};
        for (int a = 0; a < 3; ++a)
        {
            const Vec3 axis = kEllipsoidScale95 * study.ellipsoidMagnification * p.linear.semiAxes(a) * p.linear.axes.col(a);
            ellipsoid.semiAxes[static_cast<std::size_t>(a)] = {axis(0), axis(1), axis(2)};
        }
        ellipsoid.color = "#e53935";
        ellipsoid.opacity = 0.35;
        scene.ellipsoids.push_back(ellipsoid);
    }
    for (const auto& s : study.stations)
        scene.glyphs.push_back({s.name, {s.position(0), s.position(1), s.position(2)}, "tripod", "#283593"});
    // The points coloured by the size of their expected error √tr C (the heat map's measure).
    ScalarPoints3D points3d;
    points3d.title = "point error √tr C, mm";
    for (const auto& p : result.points)
    {
        points3d.labels.push_back(p.name);
        points3d.points.push_back({p.intersection.point(0), p.intersection.point(1), p.intersection.point(2)});
        points3d.values.push_back(std::sqrt(std::max(0.0, p.linear.covariance.trace())) * 1e3);
    }
    scene.scalarPoints.push_back(std::move(points3d));
    for (const auto& c : study.commonPoints)
        scene.markers.push_back({"common " + c.name, {c.position(0), c.position(1), c.position(2)}});
    if (result.heatMap)
    {
        // On the pre-dock ground, under the stations it is about.
        const HeatMap& h = *result.heatMap;
        ScalarGrid3D grid;
        grid.title = study.points[h.point].name + " error with " + study.stations[h.station].name + " here, mm";
        grid.x = h.x;
        grid.y = h.y;
        grid.z = study.predockZ;
        for (const auto& e : h.error)
            grid.values.push_back(e ? *e * 1e3 : std::numeric_limits<double>::quiet_NaN());
        scene.grids.push_back(std::move(grid));
    }
    out.scenes.push_back(std::move(scene));
    return out;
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
