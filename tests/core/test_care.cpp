// CARE, Lyapunov and controllability: every check goes through an independent route
// (closed forms, residuals computed here, Potter's eigenvector method with Eigen's own
// eigensolver, a Kronecker-product linear solve, the explicit Krylov matrix).
#include "common/error.h"
#include "numerics/care.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <functional>
#include <random>
#include <string>
#include <vector>

using Eigen::MatrixXd;
using Eigen::VectorXd;
using verstak::NumericError;

namespace {

MatrixXd randomMatrix(Eigen::Index rows, Eigen::Index cols, std::mt19937_64& engine)
{
    std::normal_distribution<double> normal(0.0, 1.0);
    MatrixXd m(rows, cols);
    for (Eigen::Index j = 0; j < cols; ++j)
        for (Eigen::Index i = 0; i < rows; ++i)
            m(i, j) = normal(engine);
    return m;
}

/// Relative CARE residual computed here, independently of the solver's own figure.
double relativeResidual(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R, const MatrixXd& X)
{
    const MatrixXd G = B * R.llt().solve(B.transpose());
    const MatrixXd residual = A.transpose() * X + X * A - X * G * X + Q;
    return residual.norm() / ((A.transpose() * X).norm() + (X * A).norm() + (X * G * X).norm() + Q.norm());
}

/// Potter's method: X = V2 V1⁻¹ from the Hamiltonian's stable eigenvectors (Eigen, no LAPACK).
MatrixXd potterSolution(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R)
{
    const Eigen::Index n = A.rows();
    const MatrixXd G = B * R.llt().solve(B.transpose());
    MatrixXd H(2 * n, 2 * n);
    H << A, -G, -Q, -A.transpose();
    const Eigen::EigenSolver<MatrixXd> eigen(H);
    Eigen::MatrixXcd stable(2 * n, n);
    Eigen::Index count = 0;
    for (Eigen::Index k = 0; k < 2 * n; ++k)
        if (eigen.eigenvalues()(k).real() < 0.0 && count < n)
            stable.col(count++) = eigen.eigenvectors().col(k);
    EXPECT_EQ(count, n);
    const Eigen::MatrixXcd X = stable.bottomRows(n) * stable.topRows(n).inverse();
    return X.real();
}

void expectMessageContains(const std::function<void()>& call, const std::vector<std::string>& parts)
{
    try {
        call();
        ADD_FAILURE() << "expected NumericError";
    } catch (const NumericError& error) {
        for (const auto& part : parts)
            EXPECT_NE(std::string(error.what()).find(part), std::string::npos)
                << "message \"" << error.what() << "\" lacks \"" << part << "\"";
    }
}

struct RandomSystem
{
    MatrixXd A, B, Q, R;
};

RandomSystem randomStabilisableSystem(Eigen::Index n, std::uint64_t seed)
{
    std::mt19937_64 engine(seed);
    const Eigen::Index m = 1 + n / 5;
    RandomSystem s;
    s.A = randomMatrix(n, n, engine);  // generically unstable, generically controllable by B
    s.B = randomMatrix(n, m, engine);
    const MatrixXd C = randomMatrix(n, n, engine);
    s.Q = C.transpose() * C / static_cast<double>(n) + MatrixXd::Identity(n, n);
    const MatrixXd D = randomMatrix(m, m, engine);
    s.R = D.transpose() * D / static_cast<double>(m) + MatrixXd::Identity(m, m);
    return s;
}

} // namespace

TEST(Care, ScalarMatchesClosedForm)
{
    // a x + x a − x² b²/r + q = 0  →  x = (a + sqrt(a² + b² q / r)) r / b²  (the positive root).
    struct Case { double a, b, q, r; };
    for (const Case c : {Case{1, 1, 3, 1}, Case{-2, 0.5, 0.1, 4}, Case{10, 3, 1e-3, 0.2}, Case{0, 1, 1, 1}}) {
        const auto solution = verstak::solveCare(MatrixXd::Constant(1, 1, c.a), MatrixXd::Constant(1, 1, c.b),
                                                 MatrixXd::Constant(1, 1, c.q), MatrixXd::Constant(1, 1, c.r));
        const double x = (c.a + std::sqrt(c.a * c.a + c.b * c.b * c.q / c.r)) * c.r / (c.b * c.b);
        EXPECT_NEAR(solution.X(0, 0), x, 1e-13 * x) << "a=" << c.a;
        EXPECT_NEAR(solution.K(0, 0), c.b * x / c.r, 1e-13 * c.b * x / c.r);
        // Closed loop a − b² x / r = −sqrt(a² + b² q / r).
        EXPECT_NEAR(solution.closedLoopEigenvalues(0).real(), -std::sqrt(c.a * c.a + c.b * c.b * c.q / c.r), 1e-12);
    }
    const auto article = verstak::solveCare(MatrixXd::Constant(1, 1, 1.0), MatrixXd::Constant(1, 1, 1.0),
                                            MatrixXd::Constant(1, 1, 3.0), MatrixXd::Constant(1, 1, 1.0));
    EXPECT_NEAR(article.X(0, 0), 3.0, 1e-14);  // the article's S0 = 3
}

TEST(Care, DoubleIntegratorMatchesClosedForm)
{
    // A = [0 1; 0 0], B = [0; 1], Q = diag(q1, q2), R = r: by hand from the three scalar
    // equations, x12 = sqrt(q1 r), x22 = sqrt(r (q2 + 2 x12)), x11 = x12 x22 / r.
    const double q1 = 4.0, q2 = 1.0, r = 0.5;
    MatrixXd A(2, 2), B(2, 1), Q(2, 2), R(1, 1);
    A << 0, 1, 0, 0;
    B << 0, 1;
    Q << q1, 0, 0, q2;
    R << r;
    const auto solution = verstak::solveCare(A, B, Q, R);
    const double x12 = std::sqrt(q1 * r);
    const double x22 = std::sqrt(r * (q2 + 2 * x12));
    const double x11 = x12 * x22 / r;
    MatrixXd expected(2, 2);
    expected << x11, x12, x12, x22;
    EXPECT_LT((solution.X - expected).norm(), 1e-13 * expected.norm()) << solution.X;
    // Closed loop s² + (x22/r) s + x12/r: compare with the quadratic's roots.
    const double b = x22 / r, c = x12 / r;
    const std::complex<double> root = (-b + std::sqrt(std::complex<double>(b * b - 4 * c))) / 2.0;
    bool found = false;
    for (Eigen::Index k = 0; k < 2; ++k)
        found = found || std::abs(solution.closedLoopEigenvalues(k) - root) < 1e-12;
    EXPECT_TRUE(found) << solution.closedLoopEigenvalues;

    // The textbook case Q = I, R = 1: X = [√3 1; 1 √3].
    const auto unit = verstak::solveCare(A, B, MatrixXd::Identity(2, 2), MatrixXd::Identity(1, 1));
    MatrixXd textbook(2, 2);
    textbook << std::sqrt(3.0), 1, 1, std::sqrt(3.0);
    EXPECT_LT((unit.X - textbook).norm(), 1e-14 * textbook.norm());
}

class CareRandom : public ::testing::TestWithParam<int>
{
};

TEST_P(CareRandom, SmallResidualStableClosedLoopAgreesWithPotter)
{
    const Eigen::Index n = GetParam();
    const RandomSystem s = randomStabilisableSystem(n, 20240611u + static_cast<std::uint64_t>(n));
    const auto solution = verstak::solveCare(s.A, s.B, s.Q, s.R);

    const double residual = relativeResidual(s.A, s.B, s.Q, s.R, solution.X);
    EXPECT_LE(residual, 1e-10);
    EXPECT_NEAR(solution.relativeResidual, residual, 1e-13);
    EXPECT_EQ((solution.X - solution.X.transpose()).norm(), 0.0);

    // Closed-loop eigenvalues recomputed here from K, not taken from the solver.
    const Eigen::VectorXcd eigenvalues = (s.A - s.B * solution.K).eigenvalues();
    EXPECT_LT(eigenvalues.real().maxCoeff(), 0.0) << eigenvalues.transpose();
    EXPECT_LT((solution.K - s.R.llt().solve(s.B.transpose() * solution.X)).norm(), 1e-12 * solution.K.norm());
    // Q > 0 and a stabilising solution ⇒ X > 0 (it is the cost matrix of the optimal loop).
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<MatrixXd>(solution.X).eigenvalues().minCoeff(), 0.0);

    // Second method: Potter's eigenvector method, accurate enough for these sizes.
    const MatrixXd potter = potterSolution(s.A, s.B, s.Q, s.R);
    EXPECT_LT((solution.X - potter).norm(), 1e-7 * solution.X.norm());
    RecordProperty("relativeResidual", std::to_string(solution.relativeResidual));
    std::printf("n = %2d: relative residual %.2e (Potter %.2e), %d Newton step(s), |X - X_potter|/|X| = %.1e\n",
                static_cast<int>(n), residual, relativeResidual(s.A, s.B, s.Q, s.R, potter), solution.refinementSteps,
                (solution.X - potter).norm() / solution.X.norm());
}

INSTANTIATE_TEST_SUITE_P(Sizes, CareRandom, ::testing::Values(2, 5, 10, 20, 50));

TEST(Care, BadlyScaledStatesGiveTheTransformedSolution)
{
    // Changing state units x = D z maps (A, B, Q) to (D⁻¹AD, D⁻¹B, DQD) and X to DXD; with
    // scales spanning 10⁸ this exercises the balancing.
    const RandomSystem s = randomStabilisableSystem(4, 7);
    VectorXd scales(4);
    scales << 1e-4, 1.0, 1e4, 1e2;
    const MatrixXd D = scales.asDiagonal();
    const MatrixXd Dinv = scales.cwiseInverse().asDiagonal();
    const auto plain = verstak::solveCare(s.A, s.B, s.Q, s.R);
    const auto scaled = verstak::solveCare(Dinv * s.A * D, Dinv * s.B, D * s.Q * D, s.R);
    const MatrixXd expected = D * plain.X * D;
    for (Eigen::Index i = 0; i < 4; ++i)
        for (Eigen::Index j = 0; j < 4; ++j)
            EXPECT_NEAR(scaled.X(i, j), expected(i, j), 1e-10 * scales(i) * scales(j) * plain.X.norm());
    EXPECT_LE(relativeResidual(Dinv * s.A * D, Dinv * s.B, D * s.Q * D, s.R, scaled.X), 1e-10);
}

TEST(Care, StablePlantWithoutStateCostNeedsNoFeedback)
{
    // Stable A and Q = 0: doing nothing costs nothing, so the stabilising solution is X = 0.
    MatrixXd A(2, 2), B(2, 1);
    A << -1, 2, 0, -3;
    B << 1, 1;
    const auto solution = verstak::solveCare(A, B, MatrixXd::Zero(2, 2), MatrixXd::Identity(1, 1));
    EXPECT_LT(solution.X.norm(), 1e-14);
}

TEST(Care, NonStabilisablePairIsReported)
{
    // The mode at +1 is not reached by B: controllability rank 1 < 2, so no feedback can
    // stabilise it. Rotate the basis so that the solver cannot see it structurally.
    MatrixXd A(2, 2), B(2, 1);
    A << 1, 0, 0, -1;
    B << 0, 1;
    const double angle = 0.7;
    MatrixXd T(2, 2);
    T << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
    const MatrixXd At = T * A * T.transpose();
    const MatrixXd Bt = T * B;
    EXPECT_EQ(verstak::controllabilityRank(At, Bt), 1);
    expectMessageContains([&] { verstak::solveCare(At, Bt, MatrixXd::Identity(2, 2), MatrixXd::Identity(1, 1)); },
                          {"not stabilisable", "eigenvalue 1 of A is uncontrollable"});
}

TEST(Care, ImaginaryAxisEigenvaluesAreReported)
{
    // An undamped oscillator that no input reaches: Hamiltonian eigenvalues ±i.
    MatrixXd A(2, 2);
    A << 0, 1, -1, 0;
    expectMessageContains(
        [&] { verstak::solveCare(A, MatrixXd::Zero(2, 1), MatrixXd::Identity(2, 2), MatrixXd::Identity(1, 1)); },
        {"not stabilisable", "not detectable", "imaginary axis"});
    // An integrator that Q does not observe: H = [0 −1; 0 0] has a double eigenvalue 0.
    expectMessageContains([&] {
        verstak::solveCare(MatrixXd::Zero(1, 1), MatrixXd::Ones(1, 1), MatrixXd::Zero(1, 1), MatrixXd::Ones(1, 1));
    }, {"imaginary axis"});
}

TEST(Care, SplitJordanPairsOnTheAxisAreReported)
{
    // In a rotated basis rounding splits the coinciding on-axis pair of H by ~ε^(1/k), far
    // above ε‖H‖; the eigenvalue condition numbers must still expose it. Independent check:
    // the PBH/Krylov rank (uncontrollable oscillator) and the structure (undetectable chain).
    std::mt19937_64 engine(11);
    for (int trial = 0; trial < 4; ++trial) {
        const MatrixXd T4 = MatrixXd(Eigen::HouseholderQR<MatrixXd>(randomMatrix(4, 4, engine)).householderQ());
        MatrixXd A = MatrixXd::Zero(4, 4);
        A.topLeftCorner(2, 2) << 0, 2, -2, 0;  // ±2i, not reached by B
        A(2, 2) = -1;
        A(3, 3) = 1;
        MatrixXd B = MatrixXd::Zero(4, 1);
        B(2) = 1;
        B(3) = 1;
        EXPECT_EQ(verstak::controllabilityRank(T4 * A * T4.transpose(), T4 * B), 2);
        expectMessageContains([&] {
            verstak::solveCare(T4 * A * T4.transpose(), T4 * B, MatrixXd::Identity(4, 4), MatrixXd::Identity(1, 1));
        }, {"imaginary axis"});

        // Triple integrator with only the last state weighted: the chain's zero eigenvalue
        // is unobservable from Q = e3 e3ᵀ (Q A = 0 on it), a Jordan block of size 3 on the axis.
        const MatrixXd T3 = MatrixXd(Eigen::HouseholderQR<MatrixXd>(randomMatrix(3, 3, engine)).householderQ());
        MatrixXd chain = MatrixXd::Zero(3, 3);
        chain(0, 1) = 1;
        chain(1, 2) = 1;
        MatrixXd b = MatrixXd::Zero(3, 1);
        b(2) = 1;
        MatrixXd Q = MatrixXd::Zero(3, 3);
        Q(2, 2) = 1;
        expectMessageContains([&] {
            verstak::solveCare(T3 * chain * T3.transpose(), T3 * b, T3 * Q * T3.transpose(), MatrixXd::Identity(1, 1));
        }, {"imaginary axis"});
    }
}

TEST(Care, CheapControlIsSolvedUntilRoundingHidesThePoles)
{
    // Small R makes ‖H‖ ~ 1/R while n − m closed-loop poles stay O(1): they must not be
    // mistaken for axis eigenvalues. The residual is computed here.
    const RandomSystem s = randomStabilisableSystem(6, 1234);
    for (const double r : {1e-4, 1e-8}) {
        const MatrixXd R = r * MatrixXd::Identity(s.B.cols(), s.B.cols());
        const auto solution = verstak::solveCare(s.A, s.B, s.Q, R);
        EXPECT_LE(relativeResidual(s.A, s.B, s.Q, R, solution.X), 1e-6) << "r = " << r;
        EXPECT_LT((s.A - s.B * solution.K).eigenvalues().real().maxCoeff(), 0.0);
    }
    // With Q = 1e8 I as well the finite poles are within rounding of the axis (‖H‖ ~ 1e9,
    // their condition ~1e-8): an explained error is the honest answer. Independent evidence:
    // Eigen's own eigensolver does not even find n eigenvalues in the left half-plane.
    const MatrixXd Q = 1e8 * MatrixXd::Identity(6, 6);
    const MatrixXd R = 1e-8 * MatrixXd::Identity(s.B.cols(), s.B.cols());
    MatrixXd H(12, 12);
    H << s.A, -s.B * R.llt().solve(s.B.transpose()), -Q, -s.A.transpose();
    EXPECT_NE((H.eigenvalues().real().array() < 0.0).count(), 6);
    expectMessageContains([&] { verstak::solveCare(s.A, s.B, Q, R); }, {"imaginary axis", "badly scaled"});
}

TEST(Care, IndefiniteQIsMentionedWhenItCausesAxisEigenvalues)
{
    // a = 0, b = 1, r = 1, q = −1: H = [0 −1; 1 0] has eigenvalues ±i although the pair is
    // controllable and observable.
    expectMessageContains([&] {
        verstak::solveCare(MatrixXd::Zero(1, 1), MatrixXd::Ones(1, 1), -MatrixXd::Ones(1, 1), MatrixXd::Ones(1, 1));
    }, {"imaginary axis", "Q is indefinite"});
}

TEST(Care, DimensionAndPropertyErrorsNameTheMatrix)
{
    const MatrixXd I2 = MatrixXd::Identity(2, 2);
    const MatrixXd I1 = MatrixXd::Identity(1, 1);
    const MatrixXd B = MatrixXd::Ones(2, 1);
    expectMessageContains([&] { verstak::solveCare(MatrixXd::Ones(2, 3), B, I2, I1); }, {"A must be square", "2×3"});
    expectMessageContains([&] { verstak::solveCare(I2, MatrixXd::Ones(3, 1), I2, I1); }, {"B must have 2 rows", "3×1"});
    expectMessageContains([&] { verstak::solveCare(I2, B, MatrixXd::Identity(3, 3), I1); }, {"Q must be 2×2", "3×3"});
    expectMessageContains([&] { verstak::solveCare(I2, B, I2, I2); }, {"R must be 1×1", "2×2"});
    expectMessageContains([&] { verstak::solveCare(MatrixXd(0, 0), MatrixXd(0, 1), MatrixXd(0, 0), I1); },
                          {"A is empty"});
    expectMessageContains([&] { verstak::solveCare(I2, B, I2, -I1); }, {"R must be symmetric positive definite", "-1"});
    MatrixXd asymmetric(2, 2);
    asymmetric << 1, 2, 0, 1;
    expectMessageContains([&] { verstak::solveCare(I2, B, asymmetric, I1); }, {"Q is not symmetric", "Q(2,1) = 0"});
    expectMessageContains([&] { verstak::solveCare(I2, MatrixXd::Ones(2, 2), I2, asymmetric); }, {"R is not symmetric"});
    MatrixXd withNan = I2;
    withNan(1, 0) = std::nan("");
    expectMessageContains([&] { verstak::solveCare(withNan, B, I2, I1); }, {"A(2,1) is not a finite number"});
}

TEST(Lyapunov, RecoversAKnownSolution)
{
    std::mt19937_64 engine(99);
    for (const Eigen::Index n : {1, 3, 8, 30}) {
        // Stable A: shift a random matrix left of its spectral abscissa.
        MatrixXd A = randomMatrix(n, n, engine);
        A.diagonal().array() -= A.eigenvalues().real().maxCoeff() + 0.5;
        const MatrixXd M = randomMatrix(n, n, engine);
        const MatrixXd X = M * M.transpose() + MatrixXd::Identity(n, n);
        const MatrixXd C = -(A.transpose() * X + X * A);
        const MatrixXd solved = verstak::solveLyapunov(A, C);
        EXPECT_LT((solved - X).norm(), 1e-10 * X.norm()) << "n = " << n;
    }
}

TEST(Lyapunov, AgreesWithKroneckerLinearSolve)
{
    std::mt19937_64 engine(5);
    const Eigen::Index n = 5;
    MatrixXd A = randomMatrix(n, n, engine);
    A.diagonal().array() -= A.eigenvalues().real().maxCoeff() + 1.0;
    const MatrixXd C = randomMatrix(n, n, engine);  // need not be symmetric
    // vec(AᵀX + XA) = (I ⊗ Aᵀ + Aᵀ ⊗ I) vec(X)
    MatrixXd kron = MatrixXd::Zero(n * n, n * n);
    for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = 0; j < n; ++j) {
            kron.block(i * n, j * n, n, n) += (i == j ? 1.0 : 0.0) * A.transpose();
            kron.block(i * n, j * n, n, n).diagonal().array() += A(j, i);
        }
    const VectorXd vecC = Eigen::Map<const VectorXd>(C.data(), n * n);
    const VectorXd vecX = kron.fullPivLu().solve(-vecC);
    const MatrixXd expected = Eigen::Map<const MatrixXd>(vecX.data(), n, n);
    EXPECT_LT((verstak::solveLyapunov(A, C) - expected).norm(), 1e-12 * expected.norm());
}

TEST(Lyapunov, SingularEquationIsReported)
{
    MatrixXd A(2, 2);
    A << 1, 0, 0, -1;  // λ1 + λ2 = 0: AᵀX + XA is singular as a map of X
    expectMessageContains([&] { verstak::solveLyapunov(A, MatrixXd::Identity(2, 2)); }, {"singular"});
    expectMessageContains([&] { verstak::solveLyapunov(A, MatrixXd::Identity(3, 3)); }, {"C must be 2×2", "3×3"});
}

TEST(Controllability, MatchesExplicitKrylovRank)
{
    auto krylovRank = [](const MatrixXd& A, const MatrixXd& B) {
        const Eigen::Index n = A.rows();
        MatrixXd K(n, n * B.cols());
        MatrixXd block = B;
        for (Eigen::Index k = 0; k < n; ++k) {
            K.middleCols(k * B.cols(), B.cols()) = block;
            block = A * block;
        }
        Eigen::JacobiSVD<MatrixXd> svd(K);
        svd.setThreshold(1e-10);
        return static_cast<int>(svd.rank());
    };
    MatrixXd A = VectorXd::LinSpaced(3, 1.0, 3.0).asDiagonal();
    MatrixXd b(3, 1);
    b << 1, 1, 0;
    EXPECT_EQ(verstak::controllabilityRank(A, b), 2);
    EXPECT_EQ(krylovRank(A, b), 2);
    b << 1, 1, 1;
    EXPECT_EQ(verstak::controllabilityRank(A, b), 3);
    EXPECT_EQ(krylovRank(A, b), 3);

    // A repeated eigenvalue needs as many inputs as Jordan blocks.
    const MatrixXd twice = 2.0 * MatrixXd::Identity(2, 2);
    EXPECT_EQ(verstak::controllabilityRank(twice, MatrixXd::Ones(2, 1)), 1);
    EXPECT_EQ(verstak::controllabilityRank(twice, MatrixXd::Identity(2, 2)), 2);
    EXPECT_EQ(verstak::controllabilityRank(twice, MatrixXd::Zero(2, 1)), 0);

    // Random pairs, including a structurally deficient one: B in an A-invariant subspace.
    std::mt19937_64 engine(3);
    for (int trial = 0; trial < 5; ++trial) {
        const MatrixXd Ar = randomMatrix(6, 6, engine);
        const MatrixXd Br = randomMatrix(6, 1, engine);
        EXPECT_EQ(verstak::controllabilityRank(Ar, Br), krylovRank(Ar, Br));
    }
    MatrixXd blockDiagonal = MatrixXd::Zero(4, 4);
    blockDiagonal.topLeftCorner(2, 2) = randomMatrix(2, 2, engine);
    blockDiagonal.bottomRightCorner(2, 2) = randomMatrix(2, 2, engine);
    MatrixXd topOnly = MatrixXd::Zero(4, 1);
    topOnly.topRows(2) = randomMatrix(2, 1, engine);
    EXPECT_EQ(verstak::controllabilityRank(blockDiagonal, topOnly), 2);
    EXPECT_EQ(krylovRank(blockDiagonal, topOnly), 2);

    // A 12-integrator chain: fully controllable from the last state.
    MatrixXd chain = MatrixXd::Zero(12, 12);
    chain.diagonal(1).setOnes();
    MatrixXd last = MatrixXd::Zero(12, 1);
    last(11) = 1.0;
    EXPECT_EQ(verstak::controllabilityRank(chain, last), 12);
}
