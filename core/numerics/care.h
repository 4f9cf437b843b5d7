// Continuous-time algebraic Riccati equation
//     Aᵀ X + X A − X B R⁻¹ Bᵀ X + Q = 0
// solved for the stabilising solution by the Schur-vector method (Laub 1979) on the
// Hamiltonian matrix, with the ordered real Schur form from LAPACK (dgees with a
// stable-eigenvalue selector), followed by Newton–Kleinman refinement steps whose
// Lyapunov equations are solved by Bartels–Stewart (LAPACK dtrsyl).
#pragma once

#include <Eigen/Dense>

#include <string>

namespace verstak {

struct CareSolution
{
    Eigen::MatrixXd X;          ///< stabilising symmetric solution
    Eigen::MatrixXd K;          ///< gain R⁻¹ Bᵀ X, so u = −K x
    Eigen::VectorXcd closedLoopEigenvalues; ///< eig(A − B K)
    double residual = 0.0;      ///< ‖Aᵀ X + X A − X G X + Q‖_F
    double relativeResidual = 0.0; ///< residual / (‖AᵀX‖+‖XA‖+‖XGX‖+‖Q‖)
    int refinementSteps = 0;
};

/// Throws verstak::NumericError with a reason the user can act on: dimension mismatch,
/// R not positive definite, Hamiltonian eigenvalues on the imaginary axis (the pair is
/// not stabilisable/detectable), singular U11 (no stabilising solution).
CareSolution solveCare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                       const Eigen::MatrixXd& R);

/// Solve the Lyapunov equation Aᵀ X + X A + C = 0 (A stable) via LAPACK dtrsyl.
Eigen::MatrixXd solveLyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C);

/// Rank of the controllability matrix [B, AB, …, A^{n−1}B] with a relative tolerance,
/// computed by a staircase-free SVD of the Krylov blocks orthonormalised as they grow.
int controllabilityRank(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double relativeTolerance = 1e-10);

} // namespace verstak
