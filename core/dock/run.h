// Running a dock study: setting-out angles, forward intersections, deviations from the
// drawing, the three error analyses per point, the tie error against the number of common
// points, the intersection-angle curves and the station-placement heat map; and their
// RunOutput (result.json, figures, the 3D scene, tables).
#pragma once

#include "common/domain.h"
#include "common/output.h"
#include "common/progress.h"
#include "dock/analysis.h"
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
    std::vector<std::size_t> stations;            ///< sighting stations
    std::vector<SightAngles> settingOut;          ///< per sighting station
    bool measured = false;                        ///< intersection from measured angles (else the setting-out ones)
    Intersection intersection;                    ///< dock frame
    double intersectionAngle = 0.0;               ///< rad, the pair of lines closest to 90°
    Vec3 deviation = Vec3::Zero();                ///< measured − drawing, ship frame, m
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
    std::vector<double> textbook;                 ///< m, m_β √(S1² + S2²)/(ρ″ sin γ)
    std::vector<double> fixedBase;                ///< m, base b fixed, S = b / (2 sin(γ/2))
    double distance = 0.0, base = 0.0;            ///< m
    double sigmaAngle = 0.0;                      ///< rad (1σ of δT)
};

struct CommonPointCurve
{
    std::size_t point = 0;
    std::vector<double> count;
    std::vector<double> linear;                   ///< sqrt(tr C), m
    std::vector<double> worst;                    ///< max |worst case| over the axes, m
};

/// The measured tie of an isolated base j ≥ 1 to base 0: the Helmert transform fitted to
/// the common points whose measured angles are given for every station of both bases.
struct BaseTie
{
    int base = 0;
    std::vector<std::string> commonPoints;        ///< names of the points used
    Similarity transform;                          ///< base j frame → base 0 (dock) frame
    double rmsResidual = 0.0;                      ///< m, over the common points
};

struct Result
{
    std::vector<PointResult> points;
    std::vector<BaseTie> ties;
    std::optional<HeatMap> heatMap;
    AngleCurves angles;
    std::optional<CommonPointCurve> commonPoints;
    std::vector<std::string> warnings;
};

/// Heat map of the expected error of `point` with `station` moved over an nx × ny grid of
/// the pre-dock area (first-order closed form, all cores).
HeatMap heatMap(const Study& study, const HeatMapSettings& settings, int threads = 0);

Result runStudy(const Study& study, Progress& progress);
RunOutput makeRunOutput(const Study& study, const Result& result);

/// The "dock" entry of the domain registry (commands: run).
Domain domain();

} // namespace verstak::dock
