// Discrete forms of the error models: exact (matrix exponential of F T, Van Loan's
// method for the process-noise covariance) or Euler (Φ = I + F T, Qd = Qc T, the
// article's matrix (11)); and one step of the nonlinear model (RK4) with its Jacobian
// by Eigen's forward-mode automatic differentiation.
#pragma once

#include "ins/models.h"

#include <unsupported/Eigen/AutoDiff>
#include <unsupported/Eigen/MatrixFunctions>

namespace verstak::ins {

enum class Discretisation
{
    Exact,
    Euler
};

template <class Model>
struct DiscreteModel
{
    typename Model::Matrix Phi;
    typename Model::Matrix Qd;
};

/// Φ and Qd over a step T. Exact: Van Loan — exp([[−F, Qc], [0, Fᵀ]] T) = [[·, Φ⁻¹Qd], [0, Φᵀ]].
template <class Model>
DiscreteModel<Model> discretise(const Model& model, const ModelContext& context, double T, Discretisation how)
{
    constexpr int N = Model::N;
    const typename Model::Matrix F = model.F(context);
    const typename Model::Matrix Qc = model.Qc();
    DiscreteModel<Model> d;
    if (how == Discretisation::Euler)
    {
        d.Phi = Model::Matrix::Identity() + F * T;
        d.Qd = Qc * T;
        return d;
    }
    Eigen::Matrix<double, 2 * N, 2 * N> A = Eigen::Matrix<double, 2 * N, 2 * N>::Zero();
    A.template topLeftCorner<N, N>() = -F * T;
    A.template topRightCorner<N, N>() = Qc * T;
    A.template bottomRightCorner<N, N>() = F.transpose() * T;
    const Eigen::Matrix<double, 2 * N, 2 * N> E = A.exp();
    d.Phi = E.template bottomRightCorner<N, N>().transpose();
    d.Qd = d.Phi * E.template topRightCorner<N, N>();
    d.Qd = 0.5 * (d.Qd + d.Qd.transpose()).eval();
    return d;
}

/// One classical Runge–Kutta step of dx/dt = rates(x) + forcing over T.
template <class Model, class S>
Eigen::Matrix<S, Model::N, 1> rk4Step(const Model& model, const Eigen::Matrix<S, Model::N, 1>& x,
                                       const ModelContext& c, double T,
                                       const typename Model::State& forcing = Model::State::Zero())
{
    const Eigen::Matrix<S, Model::N, 1> u = forcing.template cast<S>();
    const auto k1 = (model.rates(x, c) + u).eval();
    const auto k2 = (model.rates((x + S(0.5 * T) * k1).eval(), c) + u).eval();
    const auto k3 = (model.rates((x + S(0.5 * T) * k2).eval(), c) + u).eval();
    const auto k4 = (model.rates((x + S(T) * k3).eval(), c) + u).eval();
    return x + S(T / 6.0) * (k1 + S(2.0) * k2 + S(2.0) * k3 + k4);
}

/// The nonlinear step and its Jacobian ∂x_(k+1)/∂x_k (exact derivatives of the RK4 step).
template <class Model>
typename Model::State nonlinearStep(const Model& model, const typename Model::State& x, const ModelContext& c,
                                    double T, typename Model::Matrix& jacobian)
{
    constexpr int N = Model::N;
    using Derivative = Eigen::Matrix<double, N, 1>;
    using Scalar = Eigen::AutoDiffScalar<Derivative>;
    Eigen::Matrix<Scalar, N, 1> ax;
    for (int i = 0; i < N; ++i)
        ax(i) = Scalar(x(i), N, i);
    const Eigen::Matrix<Scalar, N, 1> next = rk4Step(model, ax, c, T);
    typename Model::State value;
    for (int i = 0; i < N; ++i)
    {
        value(i) = next(i).value();
        jacobian.row(i) = next(i).derivatives().transpose();
    }
    return value;
}

} // namespace verstak::ins
