// The double-shift Francis QR (numerics/francis.h) against the definition of a real Schur
// form and against Eigen's eigenvalue solver, on random matrices, Hamiltonians (whose
// ±λ spectrum stalls the plain Wilkinson shifts) and matrices with known eigenvalues.
#include "numerics/francis.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <complex>
#include <random>
#include <vector>

using Eigen::MatrixXd;

namespace {

MatrixXd randomMatrix(int n, std::mt19937_64& engine)
{
    std::normal_distribution<double> normal(0.0, 1.0);
    MatrixXd m(n, n);
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
            m(i, j) = normal(engine);
    return m;
}

/// Schur form of M via Eigen's Hessenberg reduction and hessenbergToSchur, checked against
/// the definition: M = Z T Zᵀ, Z orthogonal, T quasi-triangular with standard 2×2 blocks,
/// eigenvalues those of the blocks and of Eigen's EigenSolver.
void expectSchur(const MatrixXd& M)
{
    const Eigen::Index n = M.rows();
    const Eigen::HessenbergDecomposition<MatrixXd> hessenberg(M);
    MatrixXd T = hessenberg.matrixH();
    MatrixXd Z = hessenberg.matrixQ();
    Eigen::VectorXd re, im;
    ASSERT_TRUE(verstak::hessenbergToSchur(T, Z, re, im));
    const double scale = M.norm();
    EXPECT_LT((Z * T * Z.transpose() - M).norm(), 1e-13 * scale);
    EXPECT_LT((Z.transpose() * Z - MatrixXd::Identity(n, n)).norm(), 1e-13 * static_cast<double>(n));
    for (Eigen::Index j = 0; j < n; ++j)
        for (Eigen::Index i = j + 2; i < n; ++i)
            ASSERT_EQ(T(i, j), 0.0) << i << "," << j;
    for (Eigen::Index k = 0; k < n; ++k)
    {
        if (im(k) == 0.0)
        {
            EXPECT_EQ(re(k), T(k, k));
            if (k + 1 < n)
            {
                EXPECT_EQ(T(k + 1, k), 0.0) << k;
            }
            continue;
        }
        // A complex pair: a standard 2×2 block (equal diagonal, off-diagonals of opposite sign).
        ASSERT_LT(k + 1, n);
        EXPECT_GT(im(k), 0.0);
        EXPECT_EQ(im(k + 1), -im(k));
        EXPECT_EQ(T(k, k), T(k + 1, k + 1));
        EXPECT_LT(T(k, k + 1) * T(k + 1, k), 0.0);
        EXPECT_NEAR(im(k), std::sqrt(-T(k, k + 1) * T(k + 1, k)), 1e-14 * scale);
        ++k;
    }
    const Eigen::VectorXcd reference = Eigen::EigenSolver<MatrixXd>(M, false).eigenvalues();
    std::vector<bool> used(static_cast<std::size_t>(n), false);
    for (Eigen::Index k = 0; k < n; ++k)
    {
        const std::complex<double> lambda(re(k), im(k));
        Eigen::Index nearest = -1;
        for (Eigen::Index j = 0; j < n; ++j)
            if (!used[static_cast<std::size_t>(j)] &&
                (nearest < 0 || std::abs(reference(j) - lambda) < std::abs(reference(nearest) - lambda)))
                nearest = j;
        used[static_cast<std::size_t>(nearest)] = true;
        EXPECT_LT(std::abs(reference(nearest) - lambda), 1e-10 * scale) << k;
    }
}

} // namespace

TEST(Francis, RandomMatrices)
{
    std::mt19937_64 engine(17);
    for (const int n : {1, 2, 3, 4, 7, 10, 25, 60})
        for (int repeat = 0; repeat < 3; ++repeat)
        {
            SCOPED_TRACE(n);
            expectSchur(randomMatrix(n, engine));
        }
}

TEST(Francis, HamiltoniansWithTheirPlusMinusSpectrum)
{
    std::mt19937_64 engine(29);
    for (const int n : {1, 2, 5, 10, 25})
    {
        SCOPED_TRACE(n);
        const MatrixXd A = randomMatrix(n, engine), B = randomMatrix(n, engine), C = randomMatrix(n, engine);
        MatrixXd H(2 * n, 2 * n);
        H << A, -(B * B.transpose()), -(C.transpose() * C), -A.transpose();
        expectSchur(H);
    }
}

TEST(Francis, KnownEigenvalues)
{
    // V diag(blocks) V⁻¹ with a well-conditioned V: eigenvalues 3, −1, 0.5 ± 2i, 0 (a
    // zero eigenvalue and a complex pair), recovered to rounding.
    std::mt19937_64 engine(3);
    MatrixXd D = MatrixXd::Zero(5, 5);
    D(0, 0) = 3.0;
    D(1, 1) = -1.0;
    D(2, 2) = 0.5;
    D(3, 3) = 0.5;
    D(2, 3) = 2.0;
    D(3, 2) = -2.0;
    const MatrixXd V = MatrixXd::Identity(5, 5) + 0.3 * randomMatrix(5, engine);
    const MatrixXd M = V * D * V.inverse();
    const Eigen::HessenbergDecomposition<MatrixXd> hessenberg(M);
    MatrixXd T = hessenberg.matrixH();
    MatrixXd Z = hessenberg.matrixQ();
    Eigen::VectorXd re, im;
    ASSERT_TRUE(verstak::hessenbergToSchur(T, Z, re, im));
    std::vector<std::pair<double, double>> found;
    for (int k = 0; k < 5; ++k)
        found.emplace_back(re(k), im(k));
    std::sort(found.begin(), found.end());
    const std::vector<std::pair<double, double>> expected = {{-1.0, 0.0}, {0.0, 0.0}, {0.5, -2.0}, {0.5, 2.0}, {3.0, 0.0}};
    for (int k = 0; k < 5; ++k)
    {
        EXPECT_NEAR(found[static_cast<std::size_t>(k)].first, expected[static_cast<std::size_t>(k)].first, 1e-12) << k;
        EXPECT_NEAR(found[static_cast<std::size_t>(k)].second, expected[static_cast<std::size_t>(k)].second, 1e-12) << k;
    }
}
