// Real Schur form of an upper Hessenberg matrix by the implicit double-shift (Francis) QR
// iteration — Golub & Van Loan, Matrix Computations, 4th ed., §7.5 (Algorithms 7.5.1,
// 7.5.2), with real shifts taken as a double shift at the one nearer the corner, the
// conservative deflation test of Ahues & Kressner (2004), the ad hoc exceptional shifts
// of EISPACK hqr after 10 and 20 sweeps without deflation, and 2×2 blocks put in
// LAPACK's standard form by dlanv2 — the choices LAPACK's dlahqr makes.
//
// Why not LAPACK dlahqr, which does the same: for the 10×10 and 20×20 Hamiltonians of a
// CARE at n ≤ 10, half of dlahqr's time on reference LAPACK is the per-call overhead of
// its helpers (dlarfg → dnrm2, dlapy2 → dlamch → lsame, for every 3-element reflector);
// here the reflectors are computed inline. dlahqr/dhseqr remain the fallback (the caller's)
// if this iteration does not converge.
#pragma once

#include <Eigen/Dense>

namespace verstak {

/// H (upper Hessenberg, N×N) becomes T = Zᵀ H Z quasi-triangular in standard form (each
/// 2×2 diagonal block has equal diagonal entries and off-diagonal entries of opposite
/// sign: a complex pair); Z is multiplied on the right by the orthogonal transformations
/// (pass the Hessenberg reduction's Q to get the Schur vectors of the original matrix).
/// The eigenvalues go to realParts/imagParts in the order of T's diagonal, a complex
/// pair with the positive imaginary part first. Returns false (H, Z then partly
/// transformed) if some eigenvalue has not converged within 30·max(10, N) sweeps.
bool hessenbergToSchur(Eigen::MatrixXd& H, Eigen::MatrixXd& Z, Eigen::VectorXd& realParts,
                       Eigen::VectorXd& imagParts);

} // namespace verstak
