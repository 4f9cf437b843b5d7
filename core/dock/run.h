// Running a dock study: setting-out angles, forward intersections, deviations from the
// drawing, the three error analyses per point, the tie error against the number of common
// points, the intersection-angle curves and the station-placement heat map; and their
// RunOutput (result.json, figures, the 3D scene, tables).
#pragma once

#include "common/domain.h"
#include "common/output.h"
#include "common/progress.h"
#include "dock/adjustment.h"
#include "dock/analysis.h"
#include "dock/plausibility.h"
#include "dock/posefit.h"
#include "dock/sightings.h"
#include "dock/study.h"

#include <optional>
#include <vector>

namespace verstak::dock {

struct PointResult
{
    std::string name;
    std::string block;
    Vec3 drawing = Vec3::Zero();                  ///< ship frame, m
    Vec3 nominal = Vec3::Zero();                  ///< dock frame, m
    std::vector<std::size_t> stations;            ///< its station subset
    std::vector<SightAngles> settingOut;          ///< per subset station, in the station's frame
    /// Measured: at least 2 measured lines of sight from its subset. Otherwise it is "not
    /// measured": intersection, deviations and solutions below are not set.
    bool measured = false;
    std::size_t sightings = 0;                    ///< measured lines of sight used
    std::vector<std::size_t> excludedRows;        ///< its rows from stations outside the subset
    SolutionMethod method = SolutionMethod::Adjustment; ///< the solution `intersection` holds
    Intersection intersection;                    ///< dock frame
    std::optional<PointSolution> minDistance;     ///< dock frame
    std::optional<PointSolution> planeTrig;       ///< dock frame
    std::optional<std::size_t> adjusted;          ///< index into Result::adjustment->points
    double intersectionAngle = 0.0;               ///< rad, 3D: the pair of lines closest to 90°
    double horizontalAngle = 0.0;                 ///< rad, in plan (the textbook's γ), same pair
    Vec3 deviation = Vec3::Zero();                ///< measured − drawing, ship frame, m
    std::optional<Vec3> deviationFitted;          ///< measured − drawing in the fitted pose's ship frame, m
    WorstCase worstCase;                          ///< dock frame, m
    LinearPropagation linear;                     ///< dock frame, m²
    MonteCarloResult monteCarlo;                  ///< dock frame, m
    std::size_t errorSources = 0;
};

struct HeatMap
{
    std::size_t point = 0;
    std::size_t station = 0;                      ///< the moving station
    std::vector<double> x, y;                     ///< candidate positions, m
    /// Expected error sqrt(tr C) of the point (m) per candidate, row-major [iy][ix]; empty
    /// where the candidate cannot sight the point (on top of it, parallel lines).
    std::vector<std::optional<double>> error;
    std::vector<double> angle;                    ///< intersection angle per candidate, rad (0 where invalid)
    Vec3 best = Vec3::Zero();
    double bestError = 0.0;
    double seconds = 0.0;
};

struct AngleCurves
{
    std::vector<double> angleDeg;
    std::vector<double> fixedDistance;            ///< m, S1 = S2 fixed, first-order propagation
    std::vector<double> textbook;                 ///< m, m_β √(S1² + S2²)/(ρ″ sin γ), S and γ horizontal
    std::vector<double> fixedBase;                ///< m, base b fixed, S = b / (2 sin(γ/2))
    double distance = 0.0, base = 0.0;            ///< m, horizontal (the textbook's S and b)
    double slantDistance = 0.0;                   ///< m, mean slant distance, for comparison
    double sigmaAngle = 0.0;                      ///< rad (1σ of δT)
};

struct CommonPointCurve
{
    std::size_t point = 0;
    std::vector<double> count;
    std::vector<double> linear;                   ///< sqrt(tr C), m
    std::vector<double> worst;                    ///< max |worst case| over the axes, m
};

struct Result
{
    std::vector<PointResult> points;
    std::vector<BaseTie> ties;
    std::vector<Similarity> baseFrames;            ///< used: measured ties, else a priori
    std::vector<std::optional<double>> orientations; ///< circle-reading stations, from the backsights
    std::optional<Adjustment> adjustment;
    std::optional<PoseFit> poseFit;
    std::vector<std::string> poseFitPoints;        ///< the points it was fitted to
    std::vector<PlausibilityIssue> plausibility;
    std::optional<HeatMap> heatMap;
    AngleCurves angles;
    std::optional<CommonPointCurve> commonPoints;
    std::vector<std::string> warnings;
};

/// Heat map of the expected error of `point` with `station` moved over an nx × ny grid of
/// the pre-dock area (first-order closed form, all cores).
HeatMap heatMap(const Study& study, const HeatMapSettings& settings, int threads = 0);

/// Run a study; the stations of isolated bases are placed by the measured ties (else the
/// a-priori base frames) for the setting-out angles, the error chain and the heat map.
Result runStudy(const Study& study, Progress& progress);
/// `study` as parsed; its base frames are taken from the result.
RunOutput makeRunOutput(const Study& study, const Result& result);

/// The "dock" entry of the domain registry (commands: run).
Domain domain();

} // namespace verstak::dock
