// Adaptive-step ODE integration through SUNDIALS CVODE: BDF (stiff-capable, dense
// Newton with a difference-quotient Jacobian) or Adams (non-stiff), with error control
// on rtol/atol. The right-hand side may throw; the exception is carried out of CVODE
// and rethrown to the caller.
#pragma once

#include "common/progress.h"

#include <Eigen/Dense>

#include <functional>
#include <vector>

namespace verstak {

using OdeRhs = std::function<void(double t, const Eigen::VectorXd& y, Eigen::VectorXd& dydt)>;

struct OdeOptions
{
    enum class Method { Bdf, Adams };
    Method method = Method::Bdf;
    double relativeTolerance = 1e-8;
    double absoluteTolerance = 1e-10;
    double maxStep = 0.0;             ///< 0 = no limit
    long maxSteps = 500000;           ///< total internal steps before giving up
};

struct OdeSolution
{
    std::vector<double> t;
    std::vector<Eigen::VectorXd> y;
    long steps = 0;                   ///< internal steps taken
    long rhsEvaluations = 0;
};

/// Integrate dy/dt = rhs(t, y) from (t0, y0), returning y at each of `outputTimes`
/// (increasing, first ≥ t0). Progress is reported as the fraction of the time span.
/// Throws NumericError if the integrator fails (with CVODE's reason), Cancelled if cancelled.
OdeSolution integrate(const OdeRhs& rhs, double t0, const Eigen::VectorXd& y0, const std::vector<double>& outputTimes,
                      const OdeOptions& options = {}, Progress* progress = nullptr);

/// n+1 equally spaced times on [t0, t1].
std::vector<double> linspace(double t0, double t1, std::size_t n);

} // namespace verstak
