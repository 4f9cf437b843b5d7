#include "numerics/ode.h"

#include "common/error.h"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_band.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_band.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>
#include <memory>
#include <string>

namespace verstak {

namespace {

std::string number(double value)
{
    char buffer[48];
    std::snprintf(buffer, sizeof buffer, "%.10g", value);
    return buffer;
}

/// What the C callbacks share with integrate(). An exception thrown by the right-hand side
/// must not cross CVODE's C frames, so it is parked here and rethrown after CVode returns.
struct CallbackData
{
    const OdeRhs* rhs = nullptr;
    const Progress* progress = nullptr;
    Eigen::VectorXd y;
    Eigen::VectorXd dydt;
    std::exception_ptr error;
    long evaluations = 0;
    std::string lastCvodeMessage;
};

extern "C" int odeRightHandSide(realtype t, N_Vector y, N_Vector ydot, void* userData)
{
    auto& data = *static_cast<CallbackData*>(userData);
    if (data.error)
        return -1;
    try {
        if (data.progress)
            data.progress->checkCancelled();  // lets a long stiff interval be cancelled too
        const Eigen::Index n = data.y.size();
        data.y = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(y), n);
        data.dydt.setZero(n);
        ++data.evaluations;
        (*data.rhs)(t, data.y, data.dydt);
        if (data.dydt.size() != n)
            throw NumericError("ODE right-hand side returned " + std::to_string(data.dydt.size()) +
                               " derivatives for a state of size " + std::to_string(n));
        Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(ydot), n) = data.dydt;
        // Non-finite values at a trial point are recoverable: CVODE retries with a smaller step.
        return data.dydt.allFinite() ? 0 : 1;
    } catch (...) {
        data.error = std::current_exception();
        return -1;  // unrecoverable: CVode returns at once
    }
}

/// Keeps CVODE's own explanation for our error message instead of printing it to stderr.
extern "C" void odeErrorHandler(int errorCode, const char* /*module*/, const char* /*function*/, char* message,
                                void* userData)
{
    if (errorCode < 0 && message)
        static_cast<CallbackData*>(userData)->lastCvodeMessage = message;
}

// RAII owners for the SUNDIALS objects; declared in creation order so that they are
// destroyed in reverse (CVODE memory first, the context last).
struct ContextDeleter
{
    void operator()(SUNContext context) const { SUNContext_Free(&context); }
};
struct VectorDeleter
{
    void operator()(N_Vector vector) const { N_VDestroy(vector); }
};
struct MatrixDeleter
{
    void operator()(SUNMatrix matrix) const { SUNMatDestroy(matrix); }
};
struct LinearSolverDeleter
{
    void operator()(SUNLinearSolver solver) const { SUNLinSolFree(solver); }
};
struct NonlinearSolverDeleter
{
    void operator()(SUNNonlinearSolver solver) const { SUNNonlinSolFree(solver); }
};
struct CvodeDeleter
{
    void operator()(void* memory) const { CVodeFree(&memory); }
};
using ContextOwner = std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter>;
using VectorOwner = std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter>;
using MatrixOwner = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixDeleter>;
using LinearSolverOwner = std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, LinearSolverDeleter>;
using NonlinearSolverOwner = std::unique_ptr<std::remove_pointer_t<SUNNonlinearSolver>, NonlinearSolverDeleter>;
using CvodeOwner = std::unique_ptr<void, CvodeDeleter>;

void check(int flag, const char* call)
{
    if (flag < 0)
        throw NumericError(std::string("ODE solver setup failed: ") + call + " returned " +
                           CVodeGetReturnFlagName(flag));
}

std::string explainFailure(int flag, double reached, double target, const OdeOptions& options, long stepLimit)
{
    switch (flag) {
    case CV_TOO_MUCH_WORK:
        return "the step budget of " + std::to_string(stepLimit) + " internal steps was used up before t = " +
               number(target) + (options.method == OdeOptions::Method::Adams
                                     ? "; the problem may be stiff (use the BDF method)"
                                     : "; allow more steps or a looser tolerance");
    case CV_TOO_MUCH_ACC:
        return "the tolerances (rtol = " + number(options.relativeTolerance) + ", atol = " +
               number(options.absoluteTolerance) + ") are too tight for double precision; loosen them";
    case CV_ERR_FAILURE:
        return "the error test failed repeatedly (step size underflow): the solution may blow up or be "
               "discontinuous near t = " + number(reached);
    case CV_CONV_FAILURE:
    case CV_NLS_FAIL:
        if (options.method == OdeOptions::Method::Adams)
            return "the corrector (fixed-point) iteration failed repeatedly: the problem is probably stiff "
                   "(use the BDF method), or the solution blows up near t = " + number(reached);
        return "the corrector (Newton) iteration failed repeatedly (step size underflow): the solution may "
               "blow up near t = " + number(reached);
    case CV_FIRST_RHSFUNC_ERR:
        return "the right-hand side is not finite at the initial state";
    case CV_RHSFUNC_FAIL:
    case CV_REPTD_RHSFUNC_ERR:
    case CV_UNREC_RHSFUNC_ERR:
        return "the right-hand side kept returning non-finite values near t = " + number(reached);
    case CV_LSETUP_FAIL:
    case CV_LSOLVE_FAIL:
        return "the dense linear solver failed (singular Newton matrix)";
    case CV_TOO_CLOSE:
        return "the first output time is too close to the initial time";
    default:
        return std::string("CVODE returned ") + CVodeGetReturnFlagName(flag);
    }
}

} // namespace

/// One CVODE integrator with its SUNDIALS objects, shared by integrate() and OdeStepper.
/// Not movable: CVODE keeps a pointer to `data`.
struct CvodeSession
{
    CvodeSession(const OdeRhs& rhs, double t0, const Eigen::VectorXd& y0, const OdeOptions& options,
                 Progress* progress)
        : n(static_cast<sunindextype>(y0.size()))
    {
        data.rhs = &rhs;
        data.progress = progress;
        data.y.resize(y0.size());
        data.dydt.resize(y0.size());

        SUNContext rawContext = nullptr;
        if (SUNContext_Create(nullptr, &rawContext) != 0 || !rawContext)
            throw NumericError("ODE solver setup failed: SUNContext_Create");
        context.reset(rawContext);
        // BDF: Newton iterations with a dense difference-quotient Jacobian, as stiff problems
        // need. Adams: fixed-point iterations, cheap and without a Jacobian, for non-stiff ones
        // (with Newton, low-order Adams would be A-stable too, but costlier than BDF).
        const bool bdf = options.method == OdeOptions::Method::Bdf;
        y.reset(N_VNew_Serial(n, context.get()));
        const bool band = options.upperBandwidth >= 0 && options.lowerBandwidth >= 0;
        if (band && (options.upperBandwidth >= n || options.lowerBandwidth >= n))
            throw NumericError("ODE: band widths must be below the system size " + std::to_string(n));
        if (y && bdf && band) {
            jacobian.reset(SUNBandMatrix(n, options.upperBandwidth, options.lowerBandwidth, context.get()));
            linearSolver.reset(jacobian ? SUNLinSol_Band(y.get(), jacobian.get(), context.get()) : nullptr);
        } else {
            jacobian.reset(y && bdf ? SUNDenseMatrix(n, n, context.get()) : nullptr);
            linearSolver.reset(jacobian ? SUNLinSol_Dense(y.get(), jacobian.get(), context.get()) : nullptr);
        }
        fixedPoint.reset(y && !bdf ? SUNNonlinSol_FixedPoint(y.get(), 0, context.get()) : nullptr);
        cvode.reset(CVodeCreate(bdf ? CV_BDF : CV_ADAMS, context.get()));
        if (!y || (bdf && !linearSolver) || (!bdf && !fixedPoint) || !cvode)
            throw NumericError("ODE solver setup failed: out of memory for a system of size " + std::to_string(n));
        Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(y.get()), n) = y0;

        check(CVodeSetErrHandlerFn(cvode.get(), odeErrorHandler, &data), "CVodeSetErrHandlerFn");
        check(CVodeInit(cvode.get(), odeRightHandSide, t0, y.get()), "CVodeInit");
        check(CVodeSetUserData(cvode.get(), &data), "CVodeSetUserData");
        check(CVodeSStolerances(cvode.get(), options.relativeTolerance, options.absoluteTolerance),
              "CVodeSStolerances");
        if (bdf)
            check(CVodeSetLinearSolver(cvode.get(), linearSolver.get(), jacobian.get()), "CVodeSetLinearSolver");
        else
            check(CVodeSetNonlinearSolver(cvode.get(), fixedPoint.get()), "CVodeSetNonlinearSolver");
        if (options.maxStep > 0.0)
            check(CVodeSetMaxStep(cvode.get(), options.maxStep), "CVodeSetMaxStep");
    }
    CvodeSession(const CvodeSession&) = delete;
    CvodeSession& operator=(const CvodeSession&) = delete;

    sunindextype n;
    CallbackData data;
    ContextOwner context;
    VectorOwner y;
    MatrixOwner jacobian;
    LinearSolverOwner linearSolver;
    NonlinearSolverOwner fixedPoint;
    CvodeOwner cvode;
};

namespace {

/// The options checks both entry points share.
void checkOptions(const OdeOptions& options)
{
    if (!(options.relativeTolerance >= 0.0) || !(options.absoluteTolerance >= 0.0) ||
        options.relativeTolerance + options.absoluteTolerance <= 0.0)
        throw NumericError("ODE: tolerances must be non-negative and not both zero (rtol = " +
                           number(options.relativeTolerance) + ", atol = " + number(options.absoluteTolerance) + ")");
    if (options.maxSteps <= 0)
        throw NumericError("ODE: the step budget maxSteps must be positive, got " + std::to_string(options.maxSteps));
    if (!(options.maxStep >= 0.0))
        throw NumericError("ODE: maxStep must be non-negative (0 = no limit), got " + number(options.maxStep));
}

} // namespace

OdeSolution integrate(const OdeRhs& rhs, double t0, const Eigen::VectorXd& y0, const std::vector<double>& outputTimes,
                      const OdeOptions& options, Progress* progress)
{
    // ---- argument checks -----------------------------------------------------------------
    if (!rhs)
        throw NumericError("ODE: no right-hand side given");
    if (y0.size() == 0)
        throw NumericError("ODE: the initial state is empty");
    if (!y0.allFinite())
        throw NumericError("ODE: the initial state is not finite");
    if (!std::isfinite(t0))
        throw NumericError("ODE: the initial time is not finite");
    for (std::size_t k = 0; k < outputTimes.size(); ++k) {
        const double previous = k == 0 ? t0 : outputTimes[k - 1];
        if (!std::isfinite(outputTimes[k]) || outputTimes[k] < previous || (k > 0 && outputTimes[k] == previous))
            throw NumericError("ODE: output times must be finite, increasing and not before t0 = " + number(t0) +
                               ", but t[" + std::to_string(k) + "] = " + number(outputTimes[k]) +
                               (k == 0 ? std::string() : " follows " + number(previous)));
    }
    checkOptions(options);

    OdeSolution solution;
    if (outputTimes.empty())
        return solution;
    const double tEnd = outputTimes.back();
    const double span = tEnd - t0;
    auto reportProgress = [&](double t) {
        if (progress)
            progress->report(span > 0.0 ? (t - t0) / span : 1.0, "t = " + number(t) + " of " + number(tEnd));
    };
    solution.t.reserve(outputTimes.size());
    solution.y.reserve(outputTimes.size());

    // Outputs at t0 (to within rounding) are the initial state; CVODE cannot step to them.
    std::size_t next = 0;
    const double tooClose = 4.0 * std::numeric_limits<double>::epsilon() * std::max({1.0, std::abs(t0), std::abs(tEnd)});
    while (next < outputTimes.size() && outputTimes[next] - t0 <= tooClose) {
        solution.t.push_back(outputTimes[next]);
        solution.y.push_back(y0);
        reportProgress(outputTimes[next]);
        ++next;
    }
    if (next == outputTimes.size())
        return solution;

    // ---- CVODE setup -----------------------------------------------------------------------
    CvodeSession session(rhs, t0, y0, options, progress);
    const auto n = session.n;
    CallbackData& data = session.data;
    const CvodeOwner& cvode = session.cvode;
    const VectorOwner& y = session.y;
    // Never step past the last output: the right-hand side may be undefined beyond it.
    check(CVodeSetStopTime(cvode.get(), tEnd), "CVodeSetStopTime");

    // ---- march from output time to output time --------------------------------------------
    for (; next < outputTimes.size(); ++next) {
        const double target = outputTimes[next];
        long stepsSoFar = 0;
        check(CVodeGetNumSteps(cvode.get(), &stepsSoFar), "CVodeGetNumSteps");
        // CVODE's limit is per call; keep the budget on the whole run.
        check(CVodeSetMaxNumSteps(cvode.get(), std::max(1L, options.maxSteps - stepsSoFar)), "CVodeSetMaxNumSteps");
        realtype reached = t0;
        const int flag = CVode(cvode.get(), target, y.get(), &reached, CV_NORMAL);
        if (data.error)
            std::rethrow_exception(data.error);
        if (flag < 0) {
            std::string message = "ODE integration failed at t = " + number(reached) + ": " +
                                  explainFailure(flag, reached, target, options, options.maxSteps);
            if (!data.lastCvodeMessage.empty())
                message += " (CVODE: " + data.lastCvodeMessage + ")";
            throw NumericError(message);
        }
        solution.t.push_back(target);
        solution.y.push_back(Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(y.get()), n));
        reportProgress(target);
    }
    check(CVodeGetNumSteps(cvode.get(), &solution.steps), "CVodeGetNumSteps");
    solution.rhsEvaluations = data.evaluations;
    return solution;
}

OdeStepper::OdeStepper(OdeRhs rhs, double t0, const Eigen::VectorXd& y0, const OdeOptions& options)
    : rhs_(std::move(rhs)), options_(options)
{
    if (!rhs_)
        throw NumericError("ODE: no right-hand side given");
    checkOptions(options_);
    reset(t0, y0);
}

OdeStepper::~OdeStepper() = default;

void OdeStepper::reset(double t, const Eigen::VectorXd& y)
{
    if (y.size() == 0)
        throw NumericError("ODE: the initial state is empty");
    if (!y.allFinite() || !std::isfinite(t))
        throw NumericError("ODE: the initial state or time is not finite");
    session_.reset();
    session_ = std::make_unique<CvodeSession>(rhs_, t, y, options_, nullptr);
    time_ = t;
    state_ = y;
}

const Eigen::VectorXd& OdeStepper::advanceTo(double t)
{
    if (!(t >= time_))
        throw NumericError("ODE: cannot step back from t = " + number(time_) + " to " + number(t));
    const double tooClose = 4.0 * std::numeric_limits<double>::epsilon() * std::max({1.0, std::abs(time_), std::abs(t)});
    if (t - time_ <= tooClose)
        return state_;
    CvodeSession& s = *session_;
    check(CVodeSetStopTime(s.cvode.get(), t), "CVodeSetStopTime");
    check(CVodeSetMaxNumSteps(s.cvode.get(), options_.maxSteps), "CVodeSetMaxNumSteps");
    realtype reached = time_;
    const int flag = CVode(s.cvode.get(), t, s.y.get(), &reached, CV_NORMAL);
    if (s.data.error) {
        const std::exception_ptr error = s.data.error;
        s.data.error = nullptr;
        std::rethrow_exception(error);
    }
    if (flag < 0) {
        std::string message = "ODE integration failed at t = " + number(reached) + ": " +
                              explainFailure(flag, reached, t, options_, options_.maxSteps);
        if (!s.data.lastCvodeMessage.empty())
            message += " (CVODE: " + s.data.lastCvodeMessage + ")";
        throw NumericError(message);
    }
    time_ = t;
    state_ = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(s.y.get()), s.n);
    return state_;
}

long OdeStepper::steps() const
{
    long steps = 0;
    check(CVodeGetNumSteps(session_->cvode.get(), &steps), "CVodeGetNumSteps");
    return steps;
}

long OdeStepper::rhsEvaluations() const { return session_->data.evaluations; }

std::vector<double> linspace(double t0, double t1, std::size_t n)
{
    std::vector<double> times(n + 1);
    for (std::size_t i = 0; i <= n; ++i)
        times[i] = n == 0 ? t0 : t0 + (t1 - t0) * (static_cast<double>(i) / static_cast<double>(n));
    if (n > 0)
        times[n] = t1;  // exact end point despite rounding
    return times;
}

} // namespace verstak
