#include "numerics/care.h"

#include "common/error.h"
#include "numerics/francis.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

// LAPACK (Fortran) routines. The trailing size_t arguments are the hidden lengths of the
// CHARACTER arguments that gfortran-built LAPACK expects.
extern "C" {
void dhseqr_(const char* job, const char* compz, const int* n, const int* ilo, const int* ihi, double* h,
             const int* ldh, double* wr, double* wi, double* z, const int* ldz, double* work, const int* lwork,
             int* info, std::size_t jobLength, std::size_t compzLength);
void dtrsen_(const char* job, const char* compq, const int* select, const int* n, double* t, const int* ldt,
             double* q, const int* ldq, double* wr, double* wi, int* m, double* s, double* sep, double* work,
             const int* lwork, int* iwork, const int* liwork, int* info, std::size_t jobLength,
             std::size_t compqLength);
void dtrsyl_(const char* trana, const char* tranb, const int* isgn, const int* m, const int* n, const double* a,
             const int* lda, const double* b, const int* ldb, double* c, const int* ldc, double* scale, int* info,
             std::size_t tranaLength, std::size_t tranbLength);
void dgebal_(const char* job, const int* n, double* a, const int* lda, int* ilo, int* ihi, double* scale,
             int* info, std::size_t jobLength);
void dtrevc_(const char* side, const char* howmny, int* select, const int* n, const double* t, const int* ldt,
             double* vl, const int* ldvl, double* vr, const int* ldvr, const int* mm, int* m, double* work, int* info,
             std::size_t sideLength, std::size_t howmnyLength);
void dtrsna_(const char* job, const char* howmny, const int* select, const int* n, const double* t, const int* ldt,
             const double* vl, const int* ldvl, const double* vr, const int* ldvr, double* s, double* sep,
             const int* mm, int* m, double* work, const int* ldwork, int* iwork, int* info, std::size_t jobLength,
             std::size_t howmnyLength);
}

namespace verstak {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr double kEpsilon = std::numeric_limits<double>::epsilon();

/// Per-thread LAPACK scratch space, grown to the largest size seen and reused, so that
/// repeated solves (SDRE solves one CARE per evaluation) allocate nothing for it.
double* lapackWork(std::size_t size)
{
    thread_local std::vector<double> buffer;
    if (buffer.size() < size)
        buffer.resize(size);
    return buffer.data();
}

std::string sizeText(const MatrixXd& m)
{
    return std::to_string(m.rows()) + "×" + std::to_string(m.cols());
}

std::string number(double value)
{
    char buffer[48];
    std::snprintf(buffer, sizeof buffer, "%.6g", value);
    return buffer;
}

std::string complexText(double re, double im)
{
    if (im == 0.0)
        return number(re);
    return number(re) + (im < 0 ? " − " : " + ") + number(std::abs(im)) + "i";
}

/// Real Schur form M = U T Uᵀ, optionally with the open-left-half-plane eigenvalues
/// ordered first.
struct RealSchur
{
    MatrixXd T;
    MatrixXd U;
    VectorXd realParts;
    VectorXd imagParts;
    int selectedCount = 0;  ///< eigenvalues with Re < 0 moved to the leading block (if ordered)
    bool reorderingFailed = false;  ///< dtrsen could not swap, or the swaps moved eigenvalues across Re = 0
};

/// The steps of LAPACK dgees, chosen for the sizes a CARE has here (N = 2n ≤ a few hundred)
/// with Debian's reference BLAS: Eigen's Hessenberg reduction and accumulation (vectorised
/// Householder updates, 3× faster than the unblocked dgehd2/dorg2r that dgehrd/dorghr run
/// below N = 128), the double-shift QR of numerics/francis.h (dlahqr's algorithm without
/// its helper-call overhead: 1.7× faster than dlahqr at N = 10, 1.6× at N = 100, where
/// dlahqr was itself 1.5× faster than dhseqr's multishift dlaqr0), dhseqr only if that does
/// not converge, and dtrsen for the reordering. dgees' permutation step is left out (the
/// Hamiltonian is balanced by its caller) and so is its overflow scaling (inputs are finite
/// and the balanced Hamiltonian is far from overflow).
RealSchur realSchur(const MatrixXd& M, bool orderStableFirst)
{
    const int n = static_cast<int>(M.rows());
    RealSchur s;
    s.realParts.resize(n);
    s.imagParts.resize(n);
    const Eigen::HessenbergDecomposition<MatrixXd> hessenberg(M);
    s.T = hessenberg.matrixH();
    s.U = hessenberg.matrixQ();
    const int one = 1;
    const int ld = std::max(1, n);
    int info = hessenbergToSchur(s.T, s.U, s.realParts, s.imagParts) ? 0 : 1;
    if (info > 0) {
        // Not converged (never seen): start again with LAPACK's multishift code.
        s.T = hessenberg.matrixH();
        s.U = hessenberg.matrixQ();
        const char schurForm = 'S';
        const char accumulate = 'V';
        int lwork = -1;
        double workSize = 0.0;
        dhseqr_(&schurForm, &accumulate, &n, &one, &n, s.T.data(), &ld, s.realParts.data(), s.imagParts.data(),
                s.U.data(), &ld, &workSize, &lwork, &info, 1, 1);
        lwork = std::max(static_cast<int>(workSize), n);
        dhseqr_(&schurForm, &accumulate, &n, &one, &n, s.T.data(), &ld, s.realParts.data(), s.imagParts.data(),
                s.U.data(), &ld, lapackWork(static_cast<std::size_t>(lwork)), &lwork, &info, 1, 1);
    }
    if (info < 0)
        throw NumericError("internal error: LAPACK Schur argument " + std::to_string(-info) + " is invalid");
    if (info > 0)
        throw NumericError("the QR algorithm (LAPACK dhseqr) failed to converge on a " + std::to_string(n) + "×" +
                           std::to_string(n) + " matrix");
    if (!orderStableFirst)
        return s;

    std::vector<int> select(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k)
        select[static_cast<std::size_t>(k)] = s.realParts(k) < 0.0 ? 1 : 0;
    const char noConditionNumbers = 'N';
    const char updateVectors = 'V';
    const int lwork = std::max(1, n);  // JOB = 'N' needs N; IWORK is not referenced
    int liwork = 1;
    int iwork = 0;
    double conditionUnused = 0.0;
    double separationUnused = 0.0;
    dtrsen_(&noConditionNumbers, &updateVectors, select.data(), &n, s.T.data(), &ld, s.U.data(), &ld,
            s.realParts.data(), s.imagParts.data(), &s.selectedCount, &conditionUnused, &separationUnused,
            lapackWork(static_cast<std::size_t>(lwork)), &lwork, &iwork, &liwork, &info, 1, 1);
    if (info < 0)
        throw NumericError("internal error: dtrsen argument " + std::to_string(-info) + " is invalid");
    // As dgees does (its INFO = N+1, N+2): a failed swap, or swaps whose rounding moved an
    // eigenvalue across Re = 0, leave a leading block that is not the stable one.
    s.reorderingFailed = info > 0;
    for (int k = 0; k < n && !s.reorderingFailed; ++k)
        s.reorderingFailed = (s.realParts(k) < 0.0) != (k < s.selectedCount);
    return s;
}

/// Solve Tᵀ Y + Y T = F for quasi-triangular T (Bartels–Stewart back substitution).
MatrixXd solveLyapunovSchur(const RealSchur& schur, const MatrixXd& C)
{
    const int n = static_cast<int>(schur.T.rows());
    // Aᵀ X + X A = −C with A = U T Uᵀ becomes Tᵀ Y + Y T = −Uᵀ C U, X = U Y Uᵀ.
    MatrixXd Y = -(schur.U.transpose() * C * schur.U);
    const char transposed = 'T';
    const char plain = 'N';
    const int plusSign = 1;
    const int ld = std::max(1, n);
    double scale = 1.0;
    int info = 0;
    dtrsyl_(&transposed, &plain, &plusSign, &n, &n, schur.T.data(), &ld, schur.T.data(), &ld, Y.data(), &ld, &scale,
            &info, 1, 1);
    if (info < 0)
        throw NumericError("internal error: dtrsyl argument " + std::to_string(-info) + " is invalid");
    if (info == 1)
        throw NumericError("the Lyapunov equation is singular or nearly so: A has eigenvalues λi, λj with "
                           "λi + λj ≈ 0, so its solution is not unique (a stable A has none such)");
    // dtrsyl scales the right-hand side down (scale ≤ 1) to avoid overflow.
    return schur.U * (Y / scale) * schur.U.transpose();
}

void requireFinite(const MatrixXd& m, const char* name)
{
    for (Eigen::Index j = 0; j < m.cols(); ++j)
        for (Eigen::Index i = 0; i < m.rows(); ++i)
            if (!std::isfinite(m(i, j)))
                throw NumericError(std::string(name) + "(" + std::to_string(i + 1) + "," + std::to_string(j + 1) +
                                   ") is not a finite number");
}

/// Symmetric up to rounding: |Mij − Mji| ≤ 1e-10 · max|M|. Names the worst pair otherwise.
void requireSymmetric(const MatrixXd& m, const char* name)
{
    const double tolerance = 1e-10 * m.cwiseAbs().maxCoeff();
    for (Eigen::Index j = 0; j < m.cols(); ++j)
        for (Eigen::Index i = j + 1; i < m.rows(); ++i)
            if (std::abs(m(i, j) - m(j, i)) > tolerance)
                throw NumericError(std::string(name) + " is not symmetric: " + name + "(" + std::to_string(i + 1) +
                                   "," + std::to_string(j + 1) + ") = " + number(m(i, j)) + " but " + name + "(" +
                                   std::to_string(j + 1) + "," + std::to_string(i + 1) + ") = " + number(m(j, i)));
}

MatrixXd symmetricPart(const MatrixXd& m)
{
    return 0.5 * (m + m.transpose());
}

struct Residual
{
    double absolute = 0.0;
    double relative = 0.0;
    MatrixXd matrix;
};

Residual careResidual(const MatrixXd& A, const MatrixXd& G, const MatrixXd& Q, const MatrixXd& X)
{
    const MatrixXd AtX = A.transpose() * X;
    const MatrixXd XA = X * A;
    const MatrixXd XGX = X * G * X;
    Residual r;
    r.matrix = symmetricPart(AtX + XA - XGX + Q);
    r.absolute = r.matrix.norm();
    const double scale = AtX.norm() + XA.norm() + XGX.norm() + Q.norm();
    r.relative = scale > 0.0 ? r.absolute / scale : r.absolute;
    return r;
}

/// Eigenvalues λ of A with Re λ ≥ 0 for which rank [A − λI, B] < n (PBH test): the
/// modes no feedback can move. Used only to explain a failure.
std::string uncontrollableUnstableModes(const MatrixXd& A, const MatrixXd& B)
{
    const Eigen::Index n = A.rows();
    const Eigen::VectorXcd eigenvalues = A.eigenvalues();
    const double scale = std::max({A.norm(), B.norm(), 1.0});
    std::vector<std::complex<double>> modes;
    for (Eigen::Index k = 0; k < eigenvalues.size(); ++k) {
        const std::complex<double> lambda = eigenvalues(k);
        if (lambda.real() < -1e-8 * scale || lambda.imag() < 0.0)
            continue;  // stable, or the conjugate of one already tested
        const bool seen = std::any_of(modes.begin(), modes.end(),
                                      [&](std::complex<double> mode) { return std::abs(mode - lambda) <= 1e-8 * scale; });
        if (seen)
            continue;  // a repeated eigenvalue is reported once
        Eigen::MatrixXcd pencil(n, n + B.cols());
        pencil.leftCols(n) = A.cast<std::complex<double>>();
        pencil.leftCols(n).diagonal().array() -= lambda;
        pencil.rightCols(B.cols()) = B.cast<std::complex<double>>();
        const Eigen::VectorXd singular = Eigen::JacobiSVD<Eigen::MatrixXcd>(pencil).singularValues();
        if (singular(n - 1) <= 1e-8 * scale)
            modes.push_back(lambda);
    }
    std::string text;
    for (const auto mode : modes)
        text += (text.empty() ? "" : ", ") + complexText(mode.real(), mode.imag());
    if (modes.size() > 1)
        return "eigenvalues " + text + " of A are uncontrollable and not stable";
    return modes.empty() ? std::string() : "eigenvalue " + text + " of A is uncontrollable and not stable";
}

/// An indefinite Q can put Hamiltonian eigenvalues on the axis even for a stabilisable,
/// detectable pair; say so, since the standard explanation would then mislead.
std::string indefiniteQNote(const MatrixXd& Q)
{
    const double smallest = Eigen::SelfAdjointEigenSolver<MatrixXd>(Q, Eigen::EigenvaluesOnly).eigenvalues().minCoeff();
    if (smallest >= -1e-12 * std::max(Q.norm(), 1e-300))
        return {};
    return "; note that Q is indefinite (smallest eigenvalue " + number(smallest) +
           "), which alone can put eigenvalues there";
}

[[noreturn]] void failNotStabilisable(const MatrixXd& A, const MatrixXd& B, const std::string& detail)
{
    std::string message = "no stabilising solution: the pair (A, B) is not stabilisable (or too nearly so)";
    const std::string modes = uncontrollableUnstableModes(A, B);
    if (!modes.empty())
        message += ": " + modes;
    throw NumericError(message + " — " + detail);
}

/// Reciprocal condition numbers s_k of the eigenvalues of a real Schur form T (dtrevc +
/// dtrsna): rounding at the level ε‖T‖ can move eigenvalue k by about ε‖T‖ / s_k.
VectorXd eigenvalueReciprocalConditions(const MatrixXd& T)
{
    const int n = static_cast<int>(T.rows());
    MatrixXd left(n, n);
    MatrixXd right(n, n);
    std::vector<int> select(static_cast<std::size_t>(n), 0);  // not referenced for HOWMNY = 'A'
    double* work = lapackWork(static_cast<std::size_t>(3 * n));
    int columns = 0;
    int info = 0;
    const char both = 'B';
    const char all = 'A';
    dtrevc_(&both, &all, select.data(), &n, T.data(), &n, left.data(), &n, right.data(), &n, &n, &columns, work,
            &info, 1, 1);
    // On a (never expected) LAPACK failure fall back to s = 1, i.e. the plain rounding test.
    VectorXd reciprocal = VectorXd::Ones(n);
    if (info != 0)
        return reciprocal;
    const char eigenvaluesOnly = 'E';
    const int ldwork = 1;  // WORK, IWORK and SEP are not referenced for JOB = 'E'
    double separation = 0.0;
    std::vector<int> iwork(1);
    dtrsna_(&eigenvaluesOnly, &all, select.data(), &n, T.data(), &n, left.data(), &n, right.data(), &n,
            reciprocal.data(), &separation, &n, &columns, work, &ldwork, iwork.data(), &info, 1, 1);
    if (info != 0)
        reciprocal.setOnes();
    return reciprocal;
}

/// Symplectic diagonal balancing of the Hamiltonian (Benner's variant of Parlett–Reinsch):
/// the similarity T = diag(D, D⁻¹), D = diag(d), keeps the Hamiltonian structure and maps
/// the problem to Ã = D⁻¹AD, G̃ = D⁻¹GD⁻¹, Q̃ = DQD with solution X̃ = DXD. d is the
/// power of two nearest to sqrt(s_i / s_{n+i}) for the dgebal scaling s of |H|.
VectorXd symplecticBalancing(const MatrixXd& H)
{
    const int size = static_cast<int>(H.rows());
    const int n = size / 2;
    MatrixXd magnitude = H.cwiseAbs();
    magnitude.diagonal().setZero();  // dgebal's norms include the diagonal, which similarity cannot change
    VectorXd scale(size);
    int ilo = 0;
    int ihi = 0;
    int info = 0;
    const char job = 'S';
    dgebal_(&job, &size, magnitude.data(), &size, &ilo, &ihi, scale.data(), &info, 1);
    VectorXd d = VectorXd::Ones(n);
    if (info != 0)
        return d;
    for (int i = 0; i < n; ++i) {
        const double exponent = std::round(0.5 * (std::log2(scale(i)) - std::log2(scale(n + i))));
        d(i) = std::exp2(exponent);
    }
    return d;
}

} // namespace

CareSolution solveCare(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R)
{
    // ---- input checks ----------------------------------------------------------------
    if (A.rows() == 0)
        throw NumericError("CARE: A is empty (the state dimension must be at least 1)");
    if (A.rows() != A.cols())
        throw NumericError("CARE: A must be square, got " + sizeText(A));
    const Eigen::Index n = A.rows();
    if (B.rows() != n)
        throw NumericError("CARE: B must have " + std::to_string(n) + " rows (A is " + sizeText(A) + "), got " +
                           sizeText(B));
    if (B.cols() == 0)
        throw NumericError("CARE: B has no columns (at least one input is needed)");
    const Eigen::Index m = B.cols();
    if (Q.rows() != n || Q.cols() != n)
        throw NumericError("CARE: Q must be " + sizeText(A) + " like A, got " + sizeText(Q));
    if (R.rows() != m || R.cols() != m)
        throw NumericError("CARE: R must be " + std::to_string(m) + "×" + std::to_string(m) + " (B has " +
                           std::to_string(m) + " columns), got " + sizeText(R));
    requireFinite(A, "A");
    requireFinite(B, "B");
    requireFinite(Q, "Q");
    requireFinite(R, "R");
    requireSymmetric(Q, "Q");
    requireSymmetric(R, "R");
    const MatrixXd Qs = symmetricPart(Q);
    const Eigen::LLT<MatrixXd> cholR(symmetricPart(R));
    if (cholR.info() != Eigen::Success) {
        const double smallest = Eigen::SelfAdjointEigenSolver<MatrixXd>(symmetricPart(R)).eigenvalues().minCoeff();
        throw NumericError("CARE: R must be symmetric positive definite, but its smallest eigenvalue is " +
                           number(smallest));
    }

    // G = B R⁻¹ Bᵀ = W Wᵀ with W = B L⁻ᵀ: symmetric positive semidefinite by construction.
    const MatrixXd W = cholR.matrixL().solve(B.transpose()).transpose();
    const MatrixXd G = W * W.transpose();

    // ---- Hamiltonian, balanced ------------------------------------------------------------
    MatrixXd Hb(2 * n, 2 * n);
    Hb << A, -G, -Qs, -A.transpose();
    const VectorXd d = symplecticBalancing(Hb);
    const VectorXd dInverse = d.cwiseInverse();
    // diag(D⁻¹, D) H diag(D, D⁻¹) = [D⁻¹AD, −D⁻¹GD⁻¹; −DQD, −(D⁻¹AD)ᵀ], in place; skipped when
    // the balancing found nothing to scale (d = 1), as for most well-scaled problems.
    if ((d.array() != 1.0).any()) {
        VectorXd similarity(2 * n);
        similarity << d, dInverse;
        Hb = similarity.cwiseInverse().asDiagonal() * Hb * similarity.asDiagonal();
    }

    // ---- ordered Schur form: the leading n Schur vectors span the stable subspace ----------
    const RealSchur schur = realSchur(Hb, true);
    // Hamiltonian eigenvalues come in pairs (λ, −λ̄). Rounding (backward error ~ε‖H‖) moves
    // eigenvalue k by up to about ε‖H‖/s_k; one whose distance to the axis is within that
    // cannot be told apart from one on it. On the axis a pair coincides and typically forms
    // a Jordan block, which rounding splits by ~sqrt(ε) with s_k tiny, so a fixed margin
    // cannot serve: large enough for that would reject cheap-control problems (small R),
    // where ‖H‖ is huge but the finite poles are O(1) and well determined.
    const double hamiltonianNorm = Hb.norm();
    const double roundingLevel = 100.0 * static_cast<double>(2 * n) * kEpsilon * hamiltonianNorm;
    // The condition numbers cost about N³ flops for N = 2n, a few per cent of the Schur form;
    // near-axis splits of larger Jordan blocks (ε^(1/k)) make any cheaper pre-filter unsafe.
    const VectorXd reciprocal = eigenvalueReciprocalConditions(schur.T);
    VectorXd uncertainty(2 * n);
    for (Eigen::Index k = 0; k < 2 * n; ++k)
        uncertainty(k) = std::max(roundingLevel, reciprocal(k) > 0.0 ? 10.0 * kEpsilon * hamiltonianNorm / reciprocal(k)
                                                                     : std::numeric_limits<double>::infinity());
    Eigen::Index nearest = 0;
    for (Eigen::Index k = 1; k < 2 * n; ++k)
        if (std::abs(schur.realParts(k)) / uncertainty(k) < std::abs(schur.realParts(nearest)) / uncertainty(nearest))
            nearest = k;
    if (std::abs(schur.realParts(nearest)) <= uncertainty(nearest))
        throw NumericError("no stabilising solution: the pair (A, B) is not stabilisable or (A, Q) is not "
                           "detectable — Hamiltonian eigenvalue " +
                           complexText(schur.realParts(nearest), schur.imagParts(nearest)) +
                           " on the imaginary axis (|Re λ| is within its rounding uncertainty " +
                           number(uncertainty(nearest)) + ")" +
                           (std::abs(schur.realParts(nearest)) > roundingLevel
                                ? "; or the eigenvalue is too ill-conditioned to locate (Q, R badly scaled: ‖H‖ = " +
                                      number(hamiltonianNorm) + ")"
                                : std::string()) +
                           indefiniteQNote(Qs));
    if (schur.reorderingFailed)
        throw NumericError("no stabilising solution: reordering the Hamiltonian Schur form changed eigenvalues "
                           "close to the imaginary axis (the problem is too ill-conditioned)");
    if (schur.selectedCount != n)
        throw NumericError("no stabilising solution: the Hamiltonian has " + std::to_string(schur.selectedCount) +
                           " eigenvalues with negative real part, " + std::to_string(n) +
                           " are needed (rounding has moved eigenvalues across the imaginary axis: the problem is "
                           "too badly scaled or too close to having no stabilising solution)");

    // ---- X = U21 U11⁻¹, computed as the solution of U11ᵀ Xᵀ = U21ᵀ -----------------------
    const MatrixXd U11 = schur.U.topLeftCorner(n, n);
    const MatrixXd U21 = schur.U.bottomLeftCorner(n, n);
    const Eigen::PartialPivLU<MatrixXd> luU11(U11.transpose());
    const double rcondU11 = luU11.rcond();
    // U11 has orthonormal-column blocks of norm ≤ 1, so rcond measures distance to singularity.
    if (!(rcondU11 > 100.0 * static_cast<double>(n) * kEpsilon))
        failNotStabilisable(A, B, "U11 of the stable Schur subspace is singular (reciprocal condition " +
                                      number(rcondU11) + "), so X = U21 U11⁻¹ is out of reach of double precision");
    const MatrixXd Xb = symmetricPart(luU11.solve(U21.transpose()).transpose());
    MatrixXd X = dInverse.asDiagonal() * Xb * dInverse.asDiagonal();
    Residual residual = careResidual(A, G, Qs, X);

    // ---- Newton–Kleinman refinement in the correction form ----------------------------
    // With Ac = A − G X, the residual of X + Δ is Res(X) + Acᵀ Δ + Δ Ac − Δ G Δ, so each step
    // solves the Lyapunov equation Acᵀ Δ + Δ Ac + Res(X) = 0 for a small correction Δ.
    // A step costs an n×n Schur form, about a quarter of a solve at n ≤ 5 and a tenth at
    // n = 50, so it is taken only when the Schur solution's residual is not already well
    // under the 1e-12 that callers rely on; once started, it goes on to rounding level.
    constexpr double kRefineAbove = 2.5e-13;
    CareSolution solution;
    constexpr int kMaxRefinementSteps = 10;
    const bool refine = residual.relative > kRefineAbove;
    for (int step = 0; refine && step < kMaxRefinementSteps && residual.absolute > 0.0; ++step) {
        const RealSchur closedLoop = realSchur(A - G * X, false);
        if (closedLoop.realParts.maxCoeff() >= 0.0)
            break;  // not stabilising: Newton's theory (and its Lyapunov solve) does not apply
        MatrixXd candidate;
        try {
            candidate = symmetricPart(X + solveLyapunovSchur(closedLoop, residual.matrix));
        } catch (const NumericError&) {
            break;
        }
        const Residual candidateResidual = careResidual(A, G, Qs, candidate);
        if (!(candidateResidual.absolute < residual.absolute))
            break;
        const bool stalled = candidateResidual.absolute > 0.5 * residual.absolute;
        X = candidate;
        residual = candidateResidual;
        ++solution.refinementSteps;
        if (stalled)
            break;  // at rounding level: a further step would gain nothing
    }

    // ---- results -------------------------------------------------------------------------
    solution.X = X;
    solution.K = cholR.solve(B.transpose() * X);
    const MatrixXd closedLoopMatrix = A - B * solution.K;
    solution.closedLoopEigenvalues = closedLoopMatrix.eigenvalues();
    solution.residual = residual.absolute;
    solution.relativeResidual = residual.relative;
    const Eigen::Index worst = [&] {
        Eigen::Index index = 0;
        solution.closedLoopEigenvalues.real().maxCoeff(&index);
        return index;
    }();
    if (solution.closedLoopEigenvalues(worst).real() >= 0.0)
        failNotStabilisable(A, B, "the computed solution leaves the closed-loop eigenvalue " +
                                      complexText(solution.closedLoopEigenvalues(worst).real(),
                                                  solution.closedLoopEigenvalues(worst).imag()) +
                                      " in the closed right half-plane");
    return solution;
}

MatrixXd solveLyapunov(const MatrixXd& A, const MatrixXd& C)
{
    if (A.rows() != A.cols())
        throw NumericError("Lyapunov: A must be square, got " + sizeText(A));
    if (C.rows() != A.rows() || C.cols() != A.cols())
        throw NumericError("Lyapunov: C must be " + sizeText(A) + " like A, got " + sizeText(C));
    if (A.rows() == 0)
        return MatrixXd(0, 0);
    requireFinite(A, "A");
    requireFinite(C, "C");
    return solveLyapunovSchur(realSchur(A, false), C);
}

int controllabilityRank(const MatrixXd& A, const MatrixXd& B, double relativeTolerance)
{
    if (A.rows() != A.cols())
        throw NumericError("controllability: A must be square, got " + sizeText(A));
    if (B.rows() != A.rows())
        throw NumericError("controllability: B must have " + std::to_string(A.rows()) + " rows (A is " +
                           sizeText(A) + "), got " + sizeText(B));
    const Eigen::Index n = A.rows();
    const double scale = std::max(A.norm(), B.norm());
    if (n == 0 || B.cols() == 0 || scale == 0.0)
        return 0;
    const double tolerance = relativeTolerance * scale;

    // Block Arnoldi with deflation: V holds an orthonormal basis of the Krylov space so far;
    // each new block (B first, then A times the newest basis vectors) is orthogonalised
    // against V (twice, for stability), and only its directions with singular value above
    // the tolerance extend V. The Krylov matrix itself, which is badly scaled, is never formed.
    MatrixXd V(n, 0);
    MatrixXd block = B;
    while (V.cols() < n && block.cols() > 0) {
        for (int pass = 0; pass < 2; ++pass)
            block -= V * (V.transpose() * block);
        const Eigen::BDCSVD<MatrixXd> svd(block, Eigen::ComputeThinU);
        Eigen::Index newDirections = 0;
        while (newDirections < svd.singularValues().size() && svd.singularValues()(newDirections) > tolerance)
            ++newDirections;
        newDirections = std::min(newDirections, n - V.cols());
        if (newDirections == 0)
            break;
        const MatrixXd fresh = svd.matrixU().leftCols(newDirections);
        V.conservativeResize(n, V.cols() + newDirections);
        V.rightCols(newDirections) = fresh;
        block = A * fresh;
    }
    return static_cast<int>(V.cols());
}

} // namespace verstak
