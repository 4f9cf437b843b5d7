// The rigorous least-squares adjustment of the measured angles (Gauss–Markov model in
// angle space), solved by Gauss–Newton:
//
//   unknowns:     the coordinates of every measured point (dock frame); the coordinates of
//                 the stations whose network position is uncertain (station_error > 0);
//                 the orientation ω of every station read by its horizontal circle; the
//                 7 Helmert parameters of every isolated base j ≥ 1 (its frame → dock)
//   observations: the horizontal and vertical angle of every used sighting (backsights
//                 to stations and known points included), weight 1/σ² from δT; the given
//                 station coordinates as observations of the station unknowns, weight
//                 1/σ² from the station errors (so that one station's error moves all
//                 its lines of sight together, as it does in the field)
//
// Results: adjusted coordinates with their cofactor matrices (a-priori covariance, σ0 = 1)
// and a-posteriori covariance σ̂0² Q, the residual of every observation (arc-seconds and
// the lateral offset it makes at the target), the redundancy numbers r_i = (Q_vv P)_ii,
// σ̂0² = vᵀPv / r with the two-sided χ² global test, and Baarda's data snooping:
// w_i = v_i / (σ_i √r_i) against the normal quantile of the snooping level.
//
// The normal equations have the arrowhead form of an intersection network: the points
// couple only through the station, orientation and base unknowns, so each point's 3 × 3
// block is eliminated and only the small reduced system of those is solved (Schur
// complement); covariances of any two points follow from the same blocks.
#pragma once

#include "dock/sightings.h"

#include <Eigen/Dense>

#include <optional>
#include <string>
#include <vector>

namespace verstak::dock {

enum class ObservationKind
{
    Horizontal, ///< A, α or Hz
    Vertical,   ///< φ or z (residuals in the elevation's sense)
    StationX,   ///< given station coordinate (network station errors)
    StationY,
    StationZ,
};

struct AdjustedObservation
{
    ObservationKind kind = ObservationKind::Horizontal;
    std::size_t row = kNone;      ///< into Study::measured (angles), else kNone
    std::size_t station = 0;
    std::string target;           ///< point, or the station or mark of a backsight
    bool backsight = false;
    double sigma = 0.0;           ///< a priori: rad for angles, m for coordinates
    double residual = 0.0;        ///< v = adjusted − observed (rad or m)
    double distance = 0.0;        ///< angles: ρ (horizontal) or the slant distance (vertical), m
    double redundancy = 0.0;      ///< r_i ∈ [0, 1]
    std::optional<double> w;      ///< Baarda's w; empty where r_i ≈ 0 (the observation is not checked)
    /// The lateral offset of the line of sight at the target, m (angles only).
    double lateral() const { return residual * distance; }
};

struct AdjustedPoint
{
    std::string name;
    bool common = false;
    std::size_t index = 0;        ///< into Study::points or Study::commonPoints
    Vec3 position = Vec3::Zero(); ///< dock frame, m
    Mat3 cofactor = Mat3::Zero(); ///< Q_xx block, m² (the a-priori covariance, σ0 = 1)
    int observations = 0;
};

struct AdjustedStation
{
    Vec3 position = Vec3::Zero();       ///< in its base's frame
    std::optional<Vec3> sigma;          ///< a-priori σ of the adjusted coordinates (station unknowns only)
    std::optional<double> orientation;  ///< ω, rad (circle readings)
    std::optional<double> orientationSigma;
};

struct Adjustment
{
    std::vector<AdjustedPoint> points;
    std::vector<AdjustedObservation> observations;
    std::vector<AdjustedStation> stations;     ///< one per Study::stations
    std::vector<Similarity> baseFrames;        ///< adjusted base j → dock (identity for base 0)
    int iterations = 0;
    int unknowns = 0;
    int redundancy = 0;                        ///< n − u
    double weightedSquares = 0.0;              ///< vᵀPv
    double sigma0Squared = 0.0;                ///< vᵀPv / r (0 when r = 0)
    double globalTestAlpha = 0.05;
    double chiSquareLow = 0.0, chiSquareHigh = 0.0; ///< the two-sided acceptance region of vᵀPv
    bool globalTestPassed = true;
    double wCritical = 0.0;                    ///< normal quantile 1 − α0/2 of the snooping level
    std::optional<std::size_t> suspect;        ///< observation with the largest |w| beyond wCritical

    /// Cofactor block Q of points i and j (indices into points), dock frame, m².
    Mat3 cofactor(std::size_t i, std::size_t j) const;
    /// The a-posteriori covariance of point i: σ̂0² Q (σ̂0² = 1 when there is no redundancy).
    Mat3 posteriorCovariance(std::size_t i) const;
    const AdjustedPoint* find(const std::string& name) const;

    // Blocks of the eliminated normal equations, for cofactor(): N_jj⁻¹ and N_jj⁻¹ N_jg of
    // every point (points in dock frame), and Q_gg of the station/orientation/base unknowns.
    std::vector<Mat3> pointInverse;
    std::vector<Eigen::MatrixXd> pointCoupling;
    Eigen::MatrixXd globalCofactor;
};

/// Adjust the study's measured angles; `start` is the preliminary solution (orientations,
/// base frames from the measured ties, minimum-distance points). Throws NumericError when
/// the normal equations are singular (a base with too few common points, parallel lines).
struct AdjustmentStart
{
    std::vector<std::optional<double>> orientations;
    std::vector<Similarity> baseFrames;        ///< base j → dock
    std::vector<MeasuredTarget> targets;
    std::vector<std::optional<Vec3>> points;   ///< per target: dock-frame starting point (empty: not adjusted)
};
Adjustment adjust(const Study& study, const AdjustmentStart& start);

/// Quantiles for the tests (Boost.Math): χ²(ν) at probability p, standard normal at p.
double chiSquareQuantile(double nu, double p);
double normalQuantile(double p);

} // namespace verstak::dock
