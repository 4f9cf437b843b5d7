// The figures and the 3D scene of a Dock run.
#include "dock/output_parts.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace verstak::dock::output {

namespace {

std::vector<double> scaled(const std::vector<double>& v, double factor = 1e3)
{
    std::vector<double> s;
    for (double x : v)
        s.push_back(x * factor);
    return s;
}

Figure heatMapFigure(const Study& study, const HeatMap& h)
{
    // A markers grid: the candidates (subsampled to ≤ 50 × 50) grouped into error bands,
    // one series per band, coloured from green (small) to red (large).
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
                const auto band =
                    static_cast<std::size_t>(std::upper_bound(edges.begin(), edges.end(), *e) - edges.begin());
                series[band].x.push_back(h.x[ix]);
                series[band].y.push_back(h.y[iy]);
            }
    for (auto& s : series)
        if (!s.x.empty())
            f.series.push_back(std::move(s));
    const Vec3 target = toDock(study.pose, study.points[h.point].drawing);
    f.series.push_back({"point " + study.points[h.point].name, {target.x()}, {target.y()}, "#000000", false, true});
    f.series.push_back({"best position", {h.best.x()}, {h.best.y()}, "#0000ff", false, true});
    return f;
}

/// |w| of every checked observation against the critical value: the blunder stands out.
Figure wTestFigure(const Adjustment& a)
{
    Figure f{"w_tests", "Data snooping: |w| of every observation (Baarda)", "observation", "|w|", {}, false, false};
    Series accepted{"accepted", {}, {}, "#1f77b4", false, true};
    Series rejected{"rejected", {}, {}, "#d62728", false, true};
    for (std::size_t i = 0; i < a.observations.size(); ++i)
        if (const auto& w = a.observations[i].w)
        {
            Series& s = std::abs(*w) > a.wCritical ? rejected : accepted;
            s.x.push_back(static_cast<double>(i + 1));
            s.y.push_back(std::abs(*w));
        }
    const double last = static_cast<double>(std::max<std::size_t>(1, a.observations.size()));
    f.series.push_back(std::move(accepted));
    if (!rejected.x.empty())
        f.series.push_back(std::move(rejected));
    f.series.push_back({"critical " + formatNumber(a.wCritical, 3), {1.0, last}, {a.wCritical, a.wCritical}, "#000000",
                        true, false});
    return f;
}

} // namespace

// The scene is drawn about a local origin when the coordinates are grid-sized, so that
// single-precision graphics keep the millimetres: a round point near the stations.
Vec3 sceneOrigin(const Study& study)
{
    Vec3 centre = Vec3::Zero();
    double extent = 0.0;
    for (std::size_t k = 0; k < study.stations.size(); ++k)
    {
        const Vec3 p = stationInDock(study, k);
        centre += p;
        extent = std::max(extent, p.head<2>().cwiseAbs().maxCoeff());
    }
    if (extent < 5000.0)
        return Vec3::Zero();
    centre /= static_cast<double>(study.stations.size());
    return Vec3(std::round(centre.x() / 100.0) * 100.0, std::round(centre.y() / 100.0) * 100.0, 0.0);
}

std::vector<Figure> figures(const Study& study, const Result& result)
{
    std::vector<Figure> out;
    {
        const AngleCurves& c = result.angles;
        Figure f{"error_vs_angle", "Horizontal intersection error vs intersection angle γ in plan", "γ, °", "m, mm",
                 {}, false, false};
        f.series.push_back({"S1 = S2 = " + formatNumber(c.distance, 4) + " m horizontal (propagation)", c.angleDeg,
                            scaled(c.fixedDistance), "#1f77b4", false, false});
        f.series.push_back({"textbook mβ·√(S1² + S2²)/(ρ″·sin γ)", c.angleDeg, scaled(c.textbook), "#ff7f0e", true, false});
        f.series.push_back({"fixed base b = " + formatNumber(c.base, 4) + " m", c.angleDeg, scaled(c.fixedBase),
                            "#2ca02c", false, false});
        f.logY = true;
        out.push_back(std::move(f));
    }
    if (result.adjustment && std::any_of(result.adjustment->observations.begin(), result.adjustment->observations.end(),
                                         [](const auto& o) { return o.w.has_value(); }))
        out.push_back(wTestFigure(*result.adjustment));
    if (result.commonPoints)
    {
        const CommonPointCurve& c = *result.commonPoints;
        Figure f{"error_vs_common_points",
                 "Error of " + study.points[c.point].name + " vs number of common points (Helmert tie)",
                 "common points", "error, mm", {}, false, false};
        f.series.push_back({"√tr C (first order)", c.count, scaled(c.linear), "#1f77b4", false, true});
        f.series.push_back({"worst case max |Δ|", c.count, scaled(c.worst), "#d62728", true, true});
        out.push_back(std::move(f));
    }
    if (result.heatMap)
        out.push_back(heatMapFigure(study, *result.heatMap));
    return out;
}

Scene3D scene(const Study& study, const Result& result)
{
    const Vec3 origin = sceneOrigin(study);
    auto at = [&](const Vec3& p) {
        const Vec3 local = p - origin;
        return std::array<double, 3>{local(0), local(1), local(2)};
    };
    Scene3D scene;
    scene.id = "dock";
    scene.title = "Dock, blocks, stations and lines of sight";
    if (origin.isZero())
        scene.axisLabels = {"x, m", "y, m", "z, m"};
    else
        scene.axisLabels = {"x − " + formatNumber(origin.x(), 12) + ", m", "y − " + formatNumber(origin.y(), 12) + ", m",
                            "z, m"};
    if (study.hasDock)
    {
        const double L = study.dockLength, D = study.dockDepth, halfW = study.dockWidth / 2.0;
        auto corner = [&](double x, double y, double z) { return at(Vec3(x, y, z)); };
        scene.polylines.push_back({"dock floor",
                                   {corner(0, -halfW, -D), corner(L, -halfW, -D), corner(L, halfW, -D),
                                    corner(0, halfW, -D), corner(0, -halfW, -D)},
                                   "#607d8b", 2.0});
        scene.polylines.push_back(
            {"dock walls", {corner(0, -halfW, -D), corner(0, -halfW, 0), corner(L, -halfW, 0), corner(L, -halfW, -D)},
             "#455a64", 2.0});
        scene.polylines.push_back(
            {"", {corner(0, halfW, -D), corner(0, halfW, 0), corner(L, halfW, 0), corner(L, halfW, -D)}, "#455a64", 2.0});
        scene.polylines.push_back({"", {corner(0, -halfW, 0), corner(0, halfW, 0)}, "#455a64", 2.0});
        scene.polylines.push_back({"pre-dock area",
                                   {corner(study.predockXMin, study.predockYMin, study.predockZ),
                                    corner(study.predockXMax, study.predockYMin, study.predockZ),
                                    corner(study.predockXMax, study.predockYMax, study.predockZ),
                                    corner(study.predockXMin, study.predockYMax, study.predockZ),
                                    corner(study.predockXMin, study.predockYMin, study.predockZ)},
                                   "#9e9e9e", 1.0});
    }
    for (const auto& block : study.blocks)
    {
        if (block.size.isZero())
            continue; // a block given by its points only
        auto corner = [&](int i, int j, int k) {
            return at(toDock(study.pose, block.corner + Vec3(i * block.size(0), j * block.size(1), k * block.size(2))));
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
            scene.polylines.push_back({std::exchange(firstSight, false) ? "lines of sight" : "",
                                       {at(stationInDock(study, k)), at(p.measured ? p.intersection.point : p.nominal)},
                                       "#ffb300", 1.0});
    // The 95 % error ellipsoids, magnified: a priori (first order, every elementary error)
    // and, beside it, a posteriori from the adjustment (σ̂0² Q).
    bool firstPrior = true, firstPosterior = true;
    for (const auto& p : result.points)
    {
        auto ellipsoid = [&](const Mat3& covariance, const Vec3& centre, const char* color) {
            const Eigen::SelfAdjointEigenSolver<Mat3> eigen(covariance);
            Ellipsoid3D e;
            e.center = at(centre);
            for (int a = 0; a < 3; ++a)
            {
                const Vec3 axis = kEllipsoidScale95 * study.ellipsoidMagnification *
                                  std::sqrt(std::max(0.0, eigen.eigenvalues()(a))) * eigen.eigenvectors().col(a);
                e.semiAxes[static_cast<std::size_t>(a)] = {axis(0), axis(1), axis(2)};
            }
            e.color = color;
            e.opacity = 0.35;
            return e;
        };
        const Vec3 centre = p.measured ? p.intersection.point : p.nominal;
        Ellipsoid3D prior = ellipsoid(p.linear.covariance, centre, "#e53935");
        if (std::exchange(firstPrior, false))
            prior.name = "95 % ellipsoids a priori ×" + formatNumber(study.ellipsoidMagnification, 4);
        scene.ellipsoids.push_back(prior);
        if (p.adjusted)
        {
            Ellipsoid3D posterior = ellipsoid(result.adjustment->posteriorCovariance(*p.adjusted), centre, "#1e88e5");
            if (std::exchange(firstPosterior, false))
                posterior.name = "a posteriori (adjustment)";
            scene.ellipsoids.push_back(posterior);
        }
    }
    for (std::size_t k = 0; k < study.stations.size(); ++k)
        scene.glyphs.push_back({study.stations[k].name, at(stationInDock(study, k)), "tripod", "#283593"});
    // The points coloured by the size of their expected error √tr C (the heat map's
    // measure); a point nobody measured stands grey at its drawing position.
    ScalarPoints3D points3d;
    points3d.title = "point error √tr C, mm";
    for (const auto& p : result.points)
    {
        points3d.labels.push_back(p.measured ? p.name : p.name + " (" + kNotMeasured + ")");
        points3d.points.push_back(at(p.measured ? p.intersection.point : p.nominal));
        points3d.values.push_back(p.measured ? std::sqrt(std::max(0.0, p.linear.covariance.trace())) * 1e3
                                             : std::numeric_limits<double>::quiet_NaN());
    }
    scene.scalarPoints.push_back(std::move(points3d));
    for (const auto& c : study.commonPoints)
        scene.markers.push_back({"common " + c.name, at(c.position)});
    if (result.heatMap)
    {
        // On the pre-dock ground, under the stations it is about.
        const HeatMap& h = *result.heatMap;
        ScalarGrid3D grid;
        grid.title = study.points[h.point].name + " error with " + study.stations[h.station].name + " here, mm";
        for (const double x : h.x)
            grid.x.push_back(x - origin.x());
        for (const double y : h.y)
            grid.y.push_back(y - origin.y());
        grid.z = study.predockZ - origin.z();
        for (const auto& e : h.error)
            grid.values.push_back(e ? *e * 1e3 : std::numeric_limits<double>::quiet_NaN());
        scene.grids.push_back(std::move(grid));
    }
    return scene;
}

} // namespace verstak::dock::output
