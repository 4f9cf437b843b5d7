// result.json of a Dock run.
#include "dock/output_parts.h"

#include <cmath>

namespace verstak::dock::output {

namespace {

Json covarianceJson(const Mat3& covariance)
{
    const Eigen::SelfAdjointEigenSolver<Mat3> eigen(covariance);
    return {{"matrix_mm2", mat(covariance, 1e6)},
            {"std_mm", vec(covariance.diagonal().cwiseMax(0.0).cwiseSqrt(), 1e3)},
            {"ellipsoid_semi_axes_1sigma_mm", vec(eigen.eigenvalues().cwiseMax(0.0).cwiseSqrt(), 1e3)},
            {"ellipsoid_axes_columns", mat(eigen.eigenvectors())}};
}

Json solutionJson(const PointSolution& s, const std::optional<Vec3>& reference)
{
    Json j = {{"x_m", s.point(0)}, {"y_m", s.point(1)}, {"z_m", s.point(2)}, {"miss_mm", s.miss * 1e3}};
    if (reference)
        j["minus_adjustment_mm"] = vec(s.point - *reference, 1e3);
    return j;
}

Json pointJson(const Study& study, const Result& result, const PointResult& p)
{
    Json settingOut = Json::array();
    for (std::size_t s = 0; s < p.stations.size(); ++s)
    {
        const SightAngles& a = p.settingOut[s];
        Json row = {{"station", study.stations[p.stations[s]].name},
                    {"A_deg", a.azimuth / kDegree},
                    {"phi_deg", a.elevation / kDegree},
                    {"azimuth_dms", formatDms(fromAzimuth(a.azimuth, HorizontalKind::SurveyAzimuth))},
                    {"zenith_dms", formatDms(0.5 * std::numbers::pi - a.elevation)}};
        if (const auto& w = result.orientations[p.stations[s]])
            row["hz_deg"] = fromAzimuth(a.azimuth, HorizontalKind::Circle, *w) / kDegree;
        settingOut.push_back(std::move(row));
    }
    Json intervals = Json::array();
    for (int a = 0; a < 3; ++a)
        intervals.push_back(Json::array({p.monteCarlo.low(a) * 1e3, p.monteCarlo.high(a) * 1e3}));
    Json subset = Json::array();
    for (const std::size_t k : p.stations)
        subset.push_back(study.stations[k].name);
    Json excluded = Json::array();
    for (const std::size_t r : p.excludedRows)
        excluded.push_back(study.measured[r].line);

    Json j = {
        {"name", p.name},
        {"block", p.block},
        {"drawing_m", vec(p.drawing)},
        {"nominal_dock_m", vec(p.nominal)},
        {"station_subset", subset},
        {"setting_out", settingOut},
        {"measured", p.measured},
        {"sightings", p.sightings},
        {"excluded_lines", excluded},
        {"worst_case",
         {{"frame", "dock"},
          {"min_mm", vec(p.worstCase.min, 1e3)},
          {"max_mm", vec(p.worstCase.max, 1e3)},
          {"terms", p.worstCase.terms},
          {"all_sign_combinations", p.worstCase.enumerated}}},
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
    };
    Json covariance = covarianceJson(p.linear.covariance);
    covariance["frame"] = "dock";
    covariance["ellipsoid_scale_95"] = kEllipsoidScale95;
    covariance["note"] = "a priori: first-order propagation of every elementary error (pose and drawing included)";
    j["covariance"] = covariance;
    if (!p.measured)
    {
        // Never a deviation of 0 mm for a point nobody measured.
        j["intersection"] = {{"status", kNotMeasured},
                             {"from_measured_angles", false},
                             {"angle_deg", p.intersectionAngle / kDegree},
                             {"horizontal_angle_deg", p.horizontalAngle / kDegree}};
        j["deviation"] = {{"status", kNotMeasured}};
        return j;
    }
    j["intersection"] = {{"x_m", p.intersection.point(0)},
                         {"y_m", p.intersection.point(1)},
                         {"z_m", p.intersection.point(2)},
                         {"miss_mm", p.intersection.miss * 1e3},
                         {"angle_deg", p.intersectionAngle / kDegree},
                         {"horizontal_angle_deg", p.horizontalAngle / kDegree},
                         {"method", solutionMethodId(p.method)},
                         {"from_measured_angles", true}};
    j["deviation"] = {{"frame", "ship"}, {"d_mm", vec(p.deviation, 1e3)}, {"norm_mm", p.deviation.norm() * 1e3}};
    if (p.deviationFitted)
        j["deviation_fitted_pose"] = {{"frame", "ship (fitted pose)"},
                                      {"d_mm", vec(*p.deviationFitted, 1e3)},
                                      {"norm_mm", p.deviationFitted->norm() * 1e3}};
    std::optional<Vec3> adjusted;
    Json solutions = Json::object();
    if (p.adjusted)
    {
        const Adjustment& a = *result.adjustment;
        const AdjustedPoint& ap = a.points[*p.adjusted];
        adjusted = ap.position;
        solutions["adjustment"] = {{"x_m", ap.position(0)}, {"y_m", ap.position(1)}, {"z_m", ap.position(2)}};
        Json adjustment = {{"a_priori", covarianceJson(ap.cofactor)},
                           {"a_posteriori", covarianceJson(a.posteriorCovariance(*p.adjusted))},
                           {"frame", "dock"},
                           {"ellipsoid_scale_95", kEllipsoidScale95}};
        j["adjustment"] = adjustment;
    }
    if (p.minDistance)
        solutions["min_distance"] = solutionJson(*p.minDistance, adjusted);
    if (p.planeTrig)
    {
        solutions["plane_trig"] = solutionJson(*p.planeTrig, adjusted);
        solutions["plane_trig"]["height_spread_mm"] = p.planeTrig->heightSpread * 1e3;
    }
    j["solutions"] = solutions;
    return j;
}

Json adjustmentJson(const Study& study, const Adjustment& a)
{
    Json observations = Json::array();
    for (std::size_t i = 0; i < a.observations.size(); ++i)
    {
        const AdjustedObservation& o = a.observations[i];
        const bool angle = o.row != kNone;
        Json row = {{"kind", observationKindId(o.kind)},
                    {"station", study.stations[o.station].name},
                    {"target", o.target},
                    {"backsight", o.backsight},
                    {"redundancy", o.redundancy},
                    {"w", o.w ? Json(*o.w) : Json(nullptr)},
                    {"suspect", a.suspect && *a.suspect == i}};
        if (angle)
        {
            row["line"] = study.measured[o.row].line;
            row["sigma_arcsec"] = o.sigma / kArcSecond;
            row["residual_arcsec"] = o.residual / kArcSecond;
            row["lateral_mm"] = o.lateral() * 1e3;
        }
        else
        {
            row["sigma_mm"] = o.sigma * 1e3;
            row["residual_mm"] = o.residual * 1e3;
        }
        observations.push_back(std::move(row));
    }
    Json stations = Json::array();
    for (std::size_t k = 0; k < a.stations.size(); ++k)
    {
        const AdjustedStation& s = a.stations[k];
        Json row = {{"name", study.stations[k].name}, {"position_m", vec(s.position)}};
        if (s.sigma)
            row["sigma_mm"] = vec(*s.sigma, 1e3);
        if (s.orientation)
        {
            row["orientation_deg"] = *s.orientation / kDegree;
            row["orientation_sigma_arcsec"] = *s.orientationSigma / kArcSecond;
        }
        stations.push_back(std::move(row));
    }
    Json frames = Json::array();
    for (std::size_t b = 1; b < a.baseFrames.size(); ++b)
        frames.push_back({{"base", b},
                          {"rotation_matrix", mat(a.baseFrames[b].rotation)},
                          {"translation_m", vec(a.baseFrames[b].translation)},
                          {"scale_ppm", (a.baseFrames[b].scale - 1.0) * 1e6}});
    Json j = {{"observations_count", a.observations.size()},
              {"unknowns", a.unknowns},
              {"redundancy", a.redundancy},
              {"iterations", a.iterations},
              {"vtpv", a.weightedSquares},
              {"sigma0_squared", a.redundancy > 0 ? Json(a.sigma0Squared) : Json(nullptr)},
              {"global_test",
               {{"alpha", a.globalTestAlpha},
                {"chi2_low", a.chiSquareLow},
                {"chi2_high", a.chiSquareHigh},
                {"passed", a.globalTestPassed},
                {"applicable", a.redundancy > 0}}},
              {"w_critical", a.wCritical},
              {"suspect", a.suspect ? Json(observationName(study, a.observations[*a.suspect])) : Json(nullptr)},
              {"observations", observations},
              {"stations", stations},
              {"base_frames", frames}};
    return j;
}

} // namespace

Json resultJson(const Study& study, const Result& result)
{
    Json points = Json::array();
    for (const auto& p : result.points)
        points.push_back(pointJson(study, result, p));
    Json out = {{"domain", "dock"},
                {"study", study.name},
                {"approach", study.approach == Approach::Network ? "network" : "isolated"},
                {"points", points}};
    out["solution"] = {{"method", solutionMethodId(study.solution.method)},
                       {"ray_weighting", study.solution.rayWeighting == RayWeighting::Equal ? "equal"
                                         : study.solution.rayWeighting == RayWeighting::InverseDistance ? "1/d"
                                                                                                        : "1/d2"},
                       {"refraction",
                        {{"enabled", study.solution.refraction.enabled},
                         {"k", study.solution.refraction.k},
                         {"earth_radius_m", study.solution.refraction.earthRadius}}}};
    out["angle_convention"] =
        "A from +x towards +y (counter-clockwise seen from above), φ up from the horizon; surveying azimuth from "
        "north = +y clockwise (A = 90° − α), zenith z = 90° − φ, circle readings Hz clockwise (A = ω − Hz)";
    out["warnings"] = result.warnings;
    Json plausibility = Json::array();
    for (const auto& issue : result.plausibility)
        plausibility.push_back({{"subject", issue.subject}, {"problem", issue.problem}, {"likely_cause", issue.cause}});
    out["plausibility"] = plausibility;
    if (result.adjustment)
        out["adjustment"] = adjustmentJson(study, *result.adjustment);
    if (result.poseFit)
    {
        const PoseFit& f = *result.poseFit;
        Json std = Json::array();
        for (int i = 0; i < 6; ++i)
            std.push_back(std::sqrt(f.covariance(i, i)) * (i < 3 ? 1e3 : 1.0 / kArcSecond));
        Json covariance = Json::array();
        for (int i = 0; i < 6; ++i)
        {
            Json row = Json::array();
            for (int k = 0; k < 6; ++k)
                row.push_back(f.covariance(i, k));
            covariance.push_back(std::move(row));
        }
        out["pose_fit"] = {{"points", result.poseFitPoints},
                           {"a_m", f.pose.offset(0)},
                           {"b_m", f.pose.offset(1)},
                           {"c_m", f.pose.offset(2)},
                           {"psi_deg", f.pose.yaw / kDegree},
                           {"theta_deg", f.pose.pitch / kDegree},
                           {"gamma_deg", f.pose.roll / kDegree},
                           {"std_mm_arcsec", std},
                           {"covariance_m_rad", covariance},
                           {"minus_entered",
                            {{"abc_mm", vec(f.pose.offset - study.pose.offset, 1e3)},
                             {"psi_theta_gamma_arcsec",
                              vec(Vec3(f.pose.yaw - study.pose.yaw, f.pose.pitch - study.pose.pitch,
                                       f.pose.roll - study.pose.roll),
                                  1.0 / kArcSecond)}}},
                           {"vtpv", f.weightedSquares},
                           {"redundancy", f.redundancy},
                           {"iterations", f.iterations}};
    }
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
    out["ties"] = ties;
    auto toMm = [](std::vector<double> v) {
        for (double& x : v)
            x *= 1e3;
        return v;
    };
    out["intersection_angle_curves"] = {{"angle_deg", result.angles.angleDeg},
                                        {"distance_m", result.angles.distance},
                                        {"slant_distance_m", result.angles.slantDistance},
                                        {"base_m", result.angles.base},
                                        {"note", "S and b horizontal, γ in plan (the textbook's)"},
                                        {"fixed_distance_mm", toMm(result.angles.fixedDistance)},
                                        {"textbook_mm", toMm(result.angles.textbook)},
                                        {"fixed_base_mm", toMm(result.angles.fixedBase)}};
    if (result.commonPoints)
        out["common_points_curve"] = {{"point", study.points[result.commonPoints->point].name},
                                      {"count", result.commonPoints->count},
                                      {"linear_mm", toMm(result.commonPoints->linear)},
                                      {"worst_mm", toMm(result.commonPoints->worst)}};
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
        out["heat_map"] = {{"point", study.points[h.point].name},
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
    return out;
}

} // namespace verstak::dock::output
