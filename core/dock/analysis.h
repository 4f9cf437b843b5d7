// Error analysis of one characteristic point, three ways side by side:
//  (1) the article's sign-variation range of (7) from the passport limits (worst case),
//  (2) first-order propagation to a 3×3 covariance and its error ellipsoid,
//  (3) a Monte Carlo of the full nonlinear chain (JCGM 101, adaptive number of trials).
// All three work on the same MeasurementChain: elementary errors → error of the measured
// point in the dock frame.
#pragma once

#include "common/progress.h"
#include "dock/study.h"

#include <Eigen/Dense>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace verstak::dock {

/// One elementary error: its passport limit (m or rad) and how it is spread within it.
struct ErrorSource
{
    std::string name;     ///< "δA T1", "Δx0 T2", "Δψ", "δφ T3 @ C2", ...
    double limit = 0.0;
    Distribution distribution = Distribution::Uniform;
    /// Variance of the distribution: limit²/3 (uniform) or (limit/3)² (normal).
    double variance() const;
};

/// The full nonlinear measurement chain of one point.
///
/// The ship sits at the pose perturbed by (Δa, Δb, Δc, Δψ, Δϑ, Δγ) and the point is off its
/// drawing position by (Δx1, Δy1, Δz1), so it is physically at R'(p1 + Δp1) + (a, b, c)'.
/// Each theodolite actually stands at T + ΔT (network approach) and reads the angles to
/// that point with its own error δT; the point is then computed by forward intersection
/// from the nominal station positions. In the isolated approach a point measured by base
/// j ≥ 1 is read in that base's own frame (Study::baseFrames) and carried into the frame of
/// base 0 by the Helmert transform fitted to the common points, each measured (with its
/// own angle errors) by both bases.
class MeasurementChain
{
public:
    /// `commonPointsUsed` limits the isolated tie to the first n common points.
    MeasurementChain(const Study& study, std::size_t point,
                     std::size_t commonPointsUsed = std::numeric_limits<std::size_t>::max());

    const std::vector<ErrorSource>& sources() const { return sources_; }
    /// The point where the drawing puts it, dock frame.
    const Vec3& nominal() const { return nominal_; }
    /// Measured − nominal in the dock frame (m) for the given elementary errors
    /// (sources().size() values). Throws NumericError if the lines of sight became parallel.
    Vec3 evaluate(const double* errors) const;
    /// Largest number of trials evaluateBatch() takes at once.
    static constexpr std::size_t kBatch = 64;
    /// evaluate() for `count` ≤ kBatch trials at once, as structure of arrays:
    /// errors[i * stride + t] is source i of trial t, the results go to dx[t], dy[t], dz[t].
    /// Trial t gets exactly the numbers evaluate() gives it alone.
    void evaluateBatch(const double* errors, std::size_t stride, std::size_t count, double* dx, double* dy,
                       double* dz) const;
    /// ∂(measured)/∂(errors), 3 × n, by central differences at steps of 10⁻³ of each limit
    /// (the chain is smooth on that scale, the step error is O(h²)).
    Eigen::Matrix<double, 3, Eigen::Dynamic> jacobian() const;

private:
    void intersectBatch(const std::vector<std::size_t>& stations, const double* const target[3], std::size_t targetStride,
                        const Vec3& origin, const double*& errors, std::size_t stride, std::size_t count,
                        bool stationErrors, double* const out[3]) const;
    const Study& study_;
    const CharacteristicPoint& point_;
    Vec3 nominal_;
    std::vector<ErrorSource> sources_;
    std::vector<std::size_t> referenceStations_; ///< base 0 (isolated, tie)
    std::size_t commonPoints_ = 0;
    bool tied_ = false;                          ///< isolated approach, point in base ≥ 1
};

/// (1) The article's procedure on (7): vary the signs of every term at its passport limit
/// and take the extremes of Δx, Δy, Δz (m).
struct WorstCase
{
    Vec3 min = Vec3::Zero();
    Vec3 max = Vec3::Zero();
    std::size_t terms = 0;     ///< non-zero terms varied
    bool enumerated = false;   ///< all 2^terms combinations enumerated (≤ 2^20), else Σ|J|·limit (the same extremes)
};
WorstCase worstCase(const Eigen::Matrix<double, 3, Eigen::Dynamic>& jacobian, const std::vector<ErrorSource>& sources);

/// (2) First-order propagation C = J diag(u²) Jᵀ and its error ellipsoid.
struct LinearPropagation
{
    Mat3 covariance = Mat3::Zero();   ///< m²
    Vec3 semiAxes = Vec3::Zero();     ///< 1σ semi-axes, m, ascending
    Mat3 axes = Mat3::Identity();     ///< columns: unit directions of the semi-axes
};
LinearPropagation propagate(const Eigen::Matrix<double, 3, Eigen::Dynamic>& jacobian,
                            const std::vector<ErrorSource>& sources);

/// (3) JCGM 101 Monte Carlo, adaptive procedure of §7.9.
struct MonteCarloResult
{
    Vec3 mean = Vec3::Zero();
    Vec3 std = Vec3::Zero();
    Vec3 low = Vec3::Zero();          ///< probabilistically symmetric coverage interval (§7.7)
    Vec3 high = Vec3::Zero();
    long long trials = 0;
    int batches = 0;
    bool converged = false;           ///< §7.9.4 stabilisation reached before max_trials
    Vec3 tolerance = Vec3::Zero();    ///< numerical tolerance δ used per axis, m
    double seconds = 0.0;
};

/// Trial t draws source i from 32-bit half i mod 2 of word ⌊i/2⌋ mod 4 of Philox4x64-10 at
/// key (seed, stream) and counter (t, ⌊i/8⌋, 0, 0): a trial's numbers are fixed by (seed,
/// stream, t) alone, so
/// the result does not depend on the number of threads, batches or processes. Batches of
/// §7.9.4 run in parallel (one per thread, later ones speculatively); the stopping rule
/// looks at them in order, so it stops at the same batch for any thread count.
MonteCarloResult monteCarlo(const MeasurementChain& chain, const MonteCarloSettings& settings, std::uint64_t stream,
                            Progress* progress = nullptr);

/// Closed-form first-order covariance of a forward intersection from the article's angle
/// increments: δS = M⁻¹ Σ_k (ρ_k δA_k e_A + r_k δφ_k e_φ − P_k ΔT_k), M = Σ P_k,
/// P_k = I − u_k u_kᵀ. Angle variance in rad², station variances in m².
Mat3 intersectionCovariance(const std::vector<Vec3>& stations, const Vec3& point, double angleVariance,
                            const Vec3& stationVariance);

/// The sums of intersectionCovariance() station by station, so that the part of some
/// stations can be kept while another one moves (the heat map).
struct IntersectionTerms
{
    Mat3 normal = Mat3::Zero(); ///< M = Σ P_k
    Mat3 spread = Mat3::Zero(); ///< Σ of the station's contributions to the right-hand side's covariance
    void add(const Vec3& station, const Vec3& point, double angleVariance, const Vec3& stationVariance);
    /// M⁻¹ spread M⁻ᵀ.
    Mat3 covariance() const;
    /// Its trace alone (the heat map's sqrt(tr C)), from the adjugate: no inverse formed.
    double covarianceTrace() const;
};

/// Plane intersection, distances S1, S2 and intersection angle γ: the first-order
/// horizontal position error for an angle error m_β (rad, 1σ); equals the textbook
/// m = m_β √(S1² + S2²) / sin γ.
double planeIntersectionError(double S1, double S2, double angle, double sigmaAngle);

} // namespace verstak::dock
