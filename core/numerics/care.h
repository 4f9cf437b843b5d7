// Continuous-time algebraic Riccati equation
//     Aᵀ X + X A − X B R⁻¹ Bᵀ X + Q = 0
// solved for the stabilising solution by the Schur-vector method (Laub 1979) on the
// Hamiltonian matrix [A, −G; −Q, −Aᵀ], G = B R⁻¹ Bᵀ, after a symplectic diagonal balancing,
// with the ordered real Schur form (Eigen's Hessenberg reduction, the double-shift Francis
// QR of numerics/francis.h, LAPACK dtrsen moving the stable eigenvalues first), followed —
// when the relative residual exceeds
// 2.5e-13 — by Newton–Kleinman refinement steps (correction form, kept while the residual
// falls) whose Lyapunov equations are solved by Bartels–Stewart (LAPACK dtrsyl).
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

/// Throws verstak::NumericError with a reason the user can act on: dimension mismatch
/// (naming the matrix and both sizes), non-finite entries, Q or R not symmetric, R not
/// positive definite, a Hamiltonian eigenvalue on the imaginary axis (the pair is not
/// stabilisable/detectable; "on" means within that eigenvalue's own rounding uncertainty
/// ε‖H‖/s from LAPACK dtrsna, which also rejects problems too badly scaled to decide),
/// fewer than n stable eigenvalues, singular U11 (not stabilisable, naming uncontrollable
/// unstable modes of A found by the PBH test), or a closed loop that is not stable.
CareSolution solveCare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                       const Eigen::MatrixXd& R);

/// Solve the Lyapunov equation Aᵀ X + X A + C = 0 via the real Schur form of A and LAPACK
/// dtrsyl. The solution is unique iff no two eigenvalues of A sum to zero (always so for a
/// stable A); otherwise NumericError. C need not be symmetric.
Eigen::MatrixXd solveLyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C);

/// Rank of the controllability matrix [B, AB, …, A^{n−1}B] with a relative tolerance,
/// computed by a staircase-free SVD of the Krylov blocks orthonormalised as they grow
/// (block Arnoldi with deflation: a new direction counts if its singular value exceeds
/// relativeTolerance · max(‖A‖_F, ‖B‖_F)); the badly scaled Krylov matrix is never formed.
int controllabilityRank(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double relativeTolerance = 1e-10);

} // namespace verstak
