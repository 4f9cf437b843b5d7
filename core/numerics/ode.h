// Adaptive-step ODE integration through SUNDIALS CVODE: BDF (stiff-capable, dense
// Newton with a difference-quotient Jacobian) or Adams (non-stiff), with error control
// on rtol/atol. The right-hand side may throw; the exception is carried out of CVODE
// and rethrown to the caller.
#pragma once

#include "common/progress.h"

#include <Eigen/Dense>

#include <functional>
#include <memory>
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
    /// BDF only: ≥ 0 selects a banded Newton matrix with these half-bandwidths (CVODE's
    /// difference-quotient band Jacobian, mu + ml + 1 evaluations instead of n). Couplings
    /// outside the band only make Newton converge more slowly, not the solution wrong.
    /// −1 = dense.
    int upperBandwidth = -1;
    int lowerBandwidth = -1;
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

struct CvodeSession;

/// An integrator that keeps its state between calls, for simulations that alternate
/// integration with discrete events (sampled controllers): advance to t, change inputs
/// the right-hand side reads, advance again. CVODE keeps its step size and order across
/// calls (it never steps past the requested time); reset() restarts it after a jump in
/// the state. Here options.maxSteps is the budget of one advanceTo() call.
class OdeStepper
{
public:
    OdeStepper(OdeRhs rhs, double t0, const Eigen::VectorXd& y0, const OdeOptions& options = {});
    ~OdeStepper();
    OdeStepper(const OdeStepper&) = delete;
    OdeStepper& operator=(const OdeStepper&) = delete;

    /// Integrate to t ≥ time(); returns the state there. Throws NumericError (with CVODE's
    /// reason) or whatever the right-hand side threw.
    const Eigen::VectorXd& advanceTo(double t);
    /// Restart from (t, y): after a discontinuous change of the state.
    void reset(double t, const Eigen::VectorXd& y);
    double time() const { return time_; }
    const Eigen::VectorXd& state() const { return state_; }
    long steps() const;                 ///< internal steps since construction or reset()
    long rhsEvaluations() const;

private:
    OdeRhs rhs_;
    OdeOptions options_;
    std::unique_ptr<CvodeSession> session_;
    double time_ = 0.0;
    Eigen::VectorXd state_;
};

/// n+1 equally spaced times on [t0, t1].
std::vector<double> linspace(double t0, double t1, std::size_t n);

} // namespace verstak
