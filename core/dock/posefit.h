// The ship pose from the measured characteristic points: the weighted 6-DOF best fit of
// p_i ≈ R(ψ, ϑ, γ) p1_i + (a, b, c) — how a block is actually set up on the keel blocks —
// minimising rᵀ C⁻¹ r over the stacked residuals with C the covariance of the measured
// points (their cross-covariances included), by Gauss–Newton from the entered pose.
#pragma once

#include "dock/geometry.h"

#include <Eigen/Dense>

#include <optional>
#include <vector>

namespace verstak::dock {

struct PoseFit
{
    Pose pose;
    /// Covariance of (a, b, c, ψ, ϑ, γ): m², rad² — (Jᵀ C⁻¹ J)⁻¹ at the solution.
    Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Zero();
    double weightedSquares = 0.0; ///< rᵀ C⁻¹ r
    int redundancy = 0;           ///< 3n − 6
    int iterations = 0;
    /// Measured point i in the fitted ship frame minus its drawing coordinates, m.
    std::vector<Vec3> deviations;
};

/// Empty when fewer than 3 points or they are collinear (the turn about their line is
/// free). `covariance` is 3n × 3n, points in order, m².
std::optional<PoseFit> fitPose(const std::vector<Vec3>& drawing, const std::vector<Vec3>& measured,
                               const Eigen::MatrixXd& covariance, const Pose& start);

} // namespace verstak::dock
