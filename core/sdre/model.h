// The SDRE plant and the three closed loops compared by a study.
//
// Plant: dx/dt = f(x) + B(x) u with the SDC factorisation f(x) = A(x) x (article (6)–(7)),
// every entry a compiled muparser expression in x1..xn and t.
//
// Closed loops (integrated state y = [x, J, s]):
//   * SDRE:       S(x) solves the SDRE (9) at every evaluation, u = −R⁻¹BᵀS(x)x (10);
//   * suboptimal: S = S0 + s(t), S0 from the constant ARE (16) at x0, s adapted by the
//                 gradient law (20) ds/dt = −γ (∂H/∂s) H, u* = −R⁻¹Bᵀ(S0+s)x (21);
//   * LQR:        P from the ARE of the linearisation (∂f/∂x(0), B(0)), u = −R⁻¹BᵀPx.
// The accumulated cost J = ½∫(xᵀQx + uᵀRu)dt is integrated with the state.
#pragma once

#include "numerics/expression.h"
#include "sdre/study.h"

#include <Eigen/Dense>

#include <optional>
#include <string>
#include <vector>

namespace verstak::sdre {

class Plant
{
public:
    /// Compiles every entry of f, A and B. InputError names the entry ("plant.A[1][0]: …"),
    /// prefixed by `source` when given. Not thread-safe: evaluation uses a scratch buffer.
    explicit Plant(const PlantSpec& spec, const std::string& source = {});

    int states() const { return states_; }
    int inputs() const { return inputs_; }

    /// f(x); NumericError (naming the entry) if an entry is not finite at (t, x).
    Eigen::VectorXd f(double t, const Eigen::VectorXd& x) const;
    /// SDC matrix A(x), n×n.
    Eigen::MatrixXd A(double t, const Eigen::VectorXd& x) const;
    /// Input matrix B(x), n×r.
    Eigen::MatrixXd B(double t, const Eigen::VectorXd& x) const;
    /// ∂f/∂x at x = 0, t = 0, by central differences (for the LQR design).
    Eigen::MatrixXd jacobianAtOrigin() const;

    /// The field ("plant.A[0][1]") of the first entry of f, A or B that does not evaluate
    /// to a finite number at (t, x); empty if all do.
    std::string firstNonFiniteEntry(double t, const Eigen::VectorXd& x) const;

private:
    struct Entry
    {
        std::string field;
        double constant = 0.0;                 ///< used when there is no expression
        std::optional<Expression> expression;
    };
    void load(double t, const Eigen::VectorXd& x) const;
    double value(const Entry& entry) const;

    int states_;
    int inputs_;
    std::vector<Entry> f_;
    std::vector<Entry> A_; ///< row-major
    std::vector<Entry> B_; ///< row-major
    mutable std::vector<double> variables_; ///< x1..xn, t for the next evaluation
};

/// What a controller computes at one point (t, y) of its closed loop.
struct ControlEvaluation
{
    Eigen::VectorXd x;
    Eigen::VectorXd f;        ///< f(x)
    Eigen::MatrixXd A;        ///< A(x)
    Eigen::MatrixXd B;        ///< B(x)
    Eigen::MatrixXd S;        ///< Riccati matrix in use: S(x), S0 + s(t) or P
    Eigen::MatrixXd K;        ///< gain R⁻¹BᵀS, u = −K x
    Eigen::VectorXd u;
    double runningCost = 0.0; ///< ½(xᵀQx + uᵀRu) = dJ/dt
    double hamiltonian = 0.0; ///< H(x, u, Sx), see ClosedLoop::evaluate
};

class ClosedLoop
{
public:
    /// Compiles the plant and designs the constant parts: S0 (suboptimal, ARE (16) at x0)
    /// or P (LQR at the linearisation). NumericError if that ARE has no stabilising solution.
    ClosedLoop(const Study& study, ControllerKind kind);

    ControllerKind kind() const { return kind_; }
    const Plant& plant() const { return plant_; }
    int states() const { return plant_.states(); }

    /// Size of the integrated state y = [x (n), J (1), upper triangle of s (suboptimal only)].
    Eigen::Index size() const;
    /// y(0) = [x0, 0, 0].
    Eigen::VectorXd initialState() const;

    Eigen::VectorXd stateOf(const Eigen::VectorXd& y) const { return y.head(states()); }
    double costOf(const Eigen::VectorXd& y) const { return y(states()); }
    /// s(t) of the suboptimal controller (symmetric n×n); zero for the other controllers.
    Eigen::MatrixXd adaptationOf(const Eigen::VectorXd& y) const;

    /// Control, gain and Hamiltonian at (t, y). H is ½(xᵀQx + uᵀRu) + (Sx)ᵀ(f + Bu) with the
    /// controller's own S (≈ 0 for SDRE); for the suboptimal one the article's form (18).
    /// NumericError if the SDRE (9) has no stabilising solution at x.
    ControlEvaluation evaluate(double t, const Eigen::VectorXd& y) const;

    /// dy/dt: plant, cost, and for the suboptimal controller the gradient law (20).
    /// NumericError once |x|∞ exceeds 10³·max(1, |x0|∞) or |S0 + s|∞ exceeds 10⁴·max(1, |S0|∞)
    /// (the loop or the adaptation diverged).
    void rhs(double t, const Eigen::VectorXd& y, Eigen::VectorXd& dydt) const;

    /// What to try when this closed loop fails to integrate (empty if nothing specific).
    std::string divergenceHint() const;

    /// S0 of the suboptimal controller, P of LQR, S(x0) of SDRE.
    const Eigen::MatrixXd& riccatiAtStart() const { return riccatiAtStart_; }
    /// ∂f/∂x(0) used by LQR (computed for every controller, it is cheap).
    const Eigen::MatrixXd& linearisedA() const { return linearisedA_; }
    /// B(0) used by LQR.
    const Eigen::MatrixXd& linearisedB() const { return linearisedB_; }

private:
    Eigen::MatrixXd riccatiAt(double t, const Eigen::VectorXd& x, const Eigen::MatrixXd& A,
                              const Eigen::MatrixXd& B) const;

    ControllerKind kind_;
    Plant plant_;
    Eigen::MatrixXd Q_;
    Eigen::MatrixXd R_;
    Eigen::LLT<Eigen::MatrixXd> Rfactor_;
    Eigen::VectorXd x0_;
    double gamma_;
    double divergenceBound_; ///< |x|∞ beyond which the closed loop counts as diverged
    double adaptationBound_ = 0.0; ///< |S0 + s|∞ beyond which the adaptation counts as diverged
    Eigen::MatrixXd riccatiAtStart_;
    Eigen::MatrixXd linearisedA_;
    Eigen::MatrixXd linearisedB_;
};

/// "x = (1, -0.5)" for error messages.
std::string describeState(const Eigen::VectorXd& x);

} // namespace verstak::sdre
