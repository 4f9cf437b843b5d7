// SDRE study: the inputs of one comparison of controllers on one nonlinear plant
//     dx/dt = f(x) + B(x) u,   f(x) = A(x) x   (the SDC form, article eq. (6)–(7)),
//     J = ½ ∫ (xᵀ Q x + uᵀ R u) dt            (article eq. (2)).
// Plain data plus parseStudy(), which validates everything with field-named errors, and
// toJson(), which writes the same format back.
#pragma once

#include "io/json.h"
#include "numerics/ode.h"

#include <Eigen/Dense>

#include <string>
#include <variant>
#include <vector>

namespace verstak::sdre {

/// The three controllers compared side by side.
enum class ControllerKind
{
    Sdre,       ///< solve the SDRE (9) at every evaluation, u = −R⁻¹BᵀS(x)x (10)
    Suboptimal, ///< the article's method: S = S0 + s(t), s adapted by the gradient law (20)
    Lqr,        ///< LQR on the linearisation at x = 0, constant gain
};

/// "sdre", "suboptimal", "lqr" — the identifiers used in study files and results.
std::string controllerId(ControllerKind kind);
/// Human-readable label for legends and tables.
std::string controllerLabel(ControllerKind kind);
/// All controllers in their canonical order.
const std::vector<ControllerKind>& allControllers();

/// One entry of f, A or B: an expression in x1..xn and t, or a plain number.
using Coefficient = std::variant<double, std::string>;
/// The expression text of a coefficient (a number is written with full precision).
std::string coefficientText(const Coefficient& coefficient);

struct PlantSpec
{
    int states = 1;                                ///< n
    int inputs = 1;                                ///< r
    std::vector<Coefficient> f;                    ///< n entries of f(x)
    std::vector<std::vector<Coefficient>> A;       ///< n×n SDC matrix A(x), f(x) = A(x) x
    std::vector<std::vector<Coefficient>> B;       ///< n×r input matrix B(x)
};

struct IntegratorSettings
{
    OdeOptions::Method method = OdeOptions::Method::Bdf;
    double relativeTolerance = 1e-9;
    double absoluteTolerance = 1e-12;
};

struct Study
{
    std::string name;
    std::string description;
    PlantSpec plant;
    Eigen::MatrixXd Q;                             ///< n×n, symmetric positive semi-definite
    Eigen::MatrixXd R;                             ///< r×r, symmetric positive definite
    Eigen::VectorXd x0;                            ///< initial state, n entries
    double horizon = 5.0;                          ///< simulated time span [0, horizon] in seconds
    int samples = 501;                             ///< equally spaced output times, ≥ 2
    std::vector<ControllerKind> controllers;       ///< at least one, no repeats
    double gamma = 1.0;                            ///< adaptation gain γ of the gradient law (20)
    IntegratorSettings integrator;
};

/// The variable names expressions may use, in evaluation order: x1..xn, then t.
std::vector<std::string> expressionVariables(int states);

/// Validate and read a study. Every InputError names the field ("plant.A[1][0]: …",
/// "Q: expected 2×2, found 2×3", "controllers[1]: unknown controller 'foo' …"), prefixed
/// by `source`. Beyond shapes and types it checks Q ⪰ 0, R ≻ 0, f(0) = 0 and that the SDC
/// factorisation is consistent, A(x)·x = f(x), at x0 and at sample points around it.
Study parseStudy(const Json& study, const std::string& source);

/// The study in the format parseStudy() reads (current format version).
Json toJson(const Study& study);

} // namespace verstak::sdre
