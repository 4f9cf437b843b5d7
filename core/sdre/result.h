// What an SDRE study run produced: one sampled closed-loop path per controller, plus the
// summary measures the comparison table and the tests use.
#pragma once

#include "io/json.h"
#include "sdre/study.h"

#include <Eigen/Dense>

#include <string>
#include <vector>

namespace verstak::sdre {

struct ControllerResult
{
    ControllerKind kind = ControllerKind::Sdre;
    std::string name;                          ///< "sdre", "suboptimal", "lqr"
    std::vector<double> t;                     ///< the study's equally spaced sample times
    std::vector<Eigen::VectorXd> x;            ///< state x(t), n entries per sample
    std::vector<Eigen::VectorXd> u;            ///< control u(t), r entries per sample
    std::vector<double> J;                     ///< accumulated cost ½∫(xᵀQx + uᵀRu)
    std::vector<double> H;                     ///< Hamiltonian along the path
    std::vector<Eigen::MatrixXd> s;            ///< suboptimal only: s(t), n×n per sample
    std::vector<Eigen::VectorXcd> eigenvalues; ///< eig(A(x) − B(x)K(x)) per sample, sorted
    double J_final = 0.0;                      ///< J at the end of the horizon
    std::vector<std::string> warnings;         ///< controllability loss, non-settling, ...

    Eigen::MatrixXd riccatiAtStart;            ///< S(x0) (sdre), S0 (suboptimal), P (lqr)
    Eigen::MatrixXd gainAtStart;               ///< K at t = 0, u = −K x
    long integratorSteps = 0;
    long rhsEvaluations = 0;
    double seconds = 0.0;                      ///< wall time of the integration
};

struct Result
{
    std::vector<ControllerResult> controllers; ///< in the study's order
    Eigen::MatrixXd linearisedA;               ///< ∂f/∂x at 0 (the LQR design plant)
    Eigen::MatrixXd linearisedB;               ///< B(0)

    /// The controller's result, or nullptr if it was not run.
    const ControllerResult* find(const std::string& name) const;
};

/// Euclidean norm of the state at every sample.
std::vector<double> stateNorms(const ControllerResult& result);
/// First sample time after which |x(t)| stays within `fraction`·|x0|; NaN if it never does.
double settlingTime(const ControllerResult& result, double fraction = 0.02);
/// max over samples and components of |u|.
double maxAbsControl(const ControllerResult& result);
/// max over samples of |H|.
double maxAbsHamiltonian(const ControllerResult& result);

/// The per-controller part of result.json: t, x, u, J, H, (s), J_final, eigenvalues, warnings.
Json toJson(const ControllerResult& result);
/// result.json: {"domain": "sdre", "study": name, "controllers": {id: …}}.
Json resultJson(const Study& study, const Result& result);

} // namespace verstak::sdre
