#include "numerics/francis.h"

#include <algorithm>
#include <cmath>
#include <limits>

extern "C" {
// LAPACK: Schur factorisation of a real 2×2 block in standard form.
void dlanv2_(double* a, double* b, double* c, double* d, double* rt1r, double* rt1i, double* rt2r, double* rt2i,
             double* cs, double* sn);
}

namespace verstak {
namespace {

using Eigen::Index;
using Eigen::MatrixXd;

/// P = I − τ w wᵀ with w = (1, v1, v2), mapping (x, y, z) to (β, 0, 0); τ = 0 is the identity.
struct Reflector
{
    double tau = 0.0, v1 = 0.0, v2 = 0.0, beta = 0.0;
};

Reflector reflector(double x, double y, double z)
{
    Reflector r;
    const double scale = std::abs(x) + std::abs(y) + std::abs(z);
    r.beta = x;
    if (y == 0.0 && z == 0.0)
        return r;
    // Scaled by |x| + |y| + |z| so that the squares can neither overflow nor underflow.
    const double inverse = 1.0 / scale;
    x *= inverse;
    y *= inverse;
    z *= inverse;
    const double norm = std::sqrt(x * x + y * y + z * z);
    const double beta = x >= 0.0 ? -norm : norm;
    r.tau = (beta - x) / beta;
    const double f = 1.0 / (x - beta);
    r.v1 = y * f;
    r.v2 = z * f;
    r.beta = beta * scale;
    return r;
}

/// Rows k, k+1 (and k+2 if `three`) of M, columns first … M.cols()−1, times P from the left.
void applyFromLeft(MatrixXd& M, Index k, bool three, const Reflector& r, Index first)
{
    for (Index j = first; j < M.cols(); ++j)
    {
        double* column = &M(0, j);
        const double s = r.tau * (column[k] + r.v1 * column[k + 1] + (three ? r.v2 * column[k + 2] : 0.0));
        column[k] -= s;
        column[k + 1] -= s * r.v1;
        if (three)
            column[k + 2] -= s * r.v2;
    }
}

/// Columns k, k+1 (and k+2) of M, rows 0 … last, times P from the right.
void applyFromRight(MatrixXd& M, Index k, bool three, const Reflector& r, Index last)
{
    double* a = &M(0, k);
    double* b = &M(0, k + 1);
    if (three)
    {
        double* c = &M(0, k + 2);
        for (Index i = 0; i <= last; ++i)
        {
            const double s = r.tau * (a[i] + r.v1 * b[i] + r.v2 * c[i]);
            a[i] -= s;
            b[i] -= s * r.v1;
            c[i] -= s * r.v2;
        }
    }
    else
        for (Index i = 0; i <= last; ++i)
        {
            const double s = r.tau * (a[i] + r.v1 * b[i]);
            a[i] -= s;
            b[i] -= s * r.v1;
        }
}

/// The converged 2×2 block at rows/columns p, p+1 in standard form (dlanv2), the rotation
/// carried to the rest of H and to Z, and its two eigenvalues.
void standardiseBlock(MatrixXd& H, MatrixXd& Z, Index p, Eigen::VectorXd& wr, Eigen::VectorXd& wi)
{
    double a = H(p, p), b = H(p, p + 1), c = H(p + 1, p), d = H(p + 1, p + 1), cs = 1.0, sn = 0.0;
    dlanv2_(&a, &b, &c, &d, &wr(p), &wi(p), &wr(p + 1), &wi(p + 1), &cs, &sn);
    H(p, p) = a;
    H(p, p + 1) = b;
    H(p + 1, p) = c;
    H(p + 1, p + 1) = d;
    // The plane rotation x ← cs·x + sn·y, y ← cs·y − sn·x (LAPACK drot).
    auto rotate = [cs, sn](double& x, double& y) {
        const double t = cs * x + sn * y;
        y = cs * y - sn * x;
        x = t;
    };
    for (Index j = p + 2; j < H.cols(); ++j)
        rotate(H(p, j), H(p + 1, j));
    for (Index i = 0; i < p; ++i)
        rotate(H(i, p), H(i, p + 1));
    for (Index i = 0; i < Z.rows(); ++i)
        rotate(Z(i, p), Z(i, p + 1));
}

} // namespace

bool hessenbergToSchur(MatrixXd& H, MatrixXd& Z, Eigen::VectorXd& realParts, Eigen::VectorXd& imagParts)
{
    const Index n = H.rows();
    realParts.resize(n);
    imagParts.resize(n);
    constexpr double kUlp = std::numeric_limits<double>::epsilon();
    const double negligible = std::numeric_limits<double>::min() * (static_cast<double>(n) / kUlp);
    const int maxSweeps = 30 * static_cast<int>(std::max<Index>(10, n));
    int sweeps = 0; // since the last deflation
    for (Index hi = n - 1; hi >= 0;)
    {
        // The active block [low, hi]: below a subdiagonal entry negligible against its
        // diagonal neighbours (or, where those vanish, against the next entries out).
        Index low = hi;
        for (; low > 0; --low)
        {
            const double sub = std::abs(H(low, low - 1));
            if (sub <= negligible)
                break;
            double nearby = std::abs(H(low - 1, low - 1)) + std::abs(H(low, low));
            if (nearby == 0.0)
                nearby = (low >= 2 ? std::abs(H(low - 1, low - 2)) : 0.0) + (low < hi ? std::abs(H(low + 1, low)) : 0.0);
            if (sub <= kUlp * nearby)
            {
                // Ahues & Kressner's conservative test (as in LAPACK dlahqr): deflate only
                // if the entry is also negligible against the 2×2 block's own scale, which
                // keeps small eigenvalues accurate to their condition.
                const double upper = std::abs(H(low - 1, low));
                const double ab = std::max(sub, upper), ba = std::min(sub, upper);
                const double difference = std::abs(H(low - 1, low - 1) - H(low, low));
                const double aa = std::max(std::abs(H(low, low)), difference);
                const double bb = std::min(std::abs(H(low, low)), difference);
                const double s = aa + ab;
                if (ba * (ab / s) <= std::max(negligible, kUlp * (bb * (aa / s))))
                    break;
            }
        }
        if (low > 0)
            H(low, low - 1) = 0.0;
        if (low == hi)
        {
            realParts(hi) = H(hi, hi);
            imagParts(hi) = 0.0;
            hi -= 1;
            sweeps = 0;
            continue;
        }
        if (low == hi - 1)
        {
            standardiseBlock(H, Z, hi - 1, realParts, imagParts);
            hi -= 2;
            sweeps = 0;
            continue;
        }
        if (++sweeps > maxSweeps)
            return false;

        // The two shifts: the eigenvalues of the trailing 2×2 block (Wilkinson), or the
        // exceptional ones of EISPACK hqr after 10 (from the top) and 20 (the bottom)
        // sweeps without deflation, which break the rare cycles of the plain shifts.
        double h11 = H(hi - 1, hi - 1), h12 = H(hi - 1, hi), h21 = H(hi, hi - 1), h22 = H(hi, hi);
        if (sweeps % 10 == 0)
        {
            const bool top = sweeps % 20 == 10;
            const double s = top ? std::abs(H(low + 1, low)) + std::abs(H(low + 2, low + 1))
                                 : std::abs(H(hi, hi - 1)) + std::abs(H(hi - 1, hi - 2));
            h11 = 0.75 * s + (top ? H(low, low) : H(hi, hi));
            h12 = -0.4375 * s;
            h21 = s;
            h22 = h11;
        }
        double trace = h11 + h22, det = h11 * h22 - h12 * h21;
        // Real shifts: both at the one nearer h22. The pair of them would not do for a
        // Hamiltonian, whose eigenvalues come as ±λ: a shift polynomial (z − λ)(z + λ)
        // is even and cannot tell λ from −λ, and the iteration stalled.
        const double half = 0.5 * (h11 - h22), discriminant = half * half + h12 * h21;
        if (discriminant >= 0.0)
        {
            const double root = std::sqrt(discriminant), mean = 0.5 * trace;
            const double shift = std::abs(mean + root - h22) <= std::abs(mean - root - h22) ? mean + root : mean - root;
            trace = 2.0 * shift;
            det = shift * shift;
        }

        // First column of (H − σ1 I)(H − σ2 I), then the bulge chased down the block.
        double x = H(low, low) * H(low, low) + H(low, low + 1) * H(low + 1, low) - trace * H(low, low) + det;
        double y = H(low + 1, low) * (H(low, low) + H(low + 1, low + 1) - trace);
        double z = H(low + 1, low) * H(low + 2, low + 1);
        for (Index k = low; k < hi; ++k)
        {
            const bool three = k + 2 <= hi;
            if (k > low)
            {
                x = H(k, k - 1);
                y = H(k + 1, k - 1);
                z = three ? H(k + 2, k - 1) : 0.0;
            }
            const Reflector r = reflector(x, y, z);
            if (k > low)
            {
                H(k, k - 1) = r.beta;
                H(k + 1, k - 1) = 0.0;
                if (three)
                    H(k + 2, k - 1) = 0.0;
            }
            if (r.tau == 0.0)
                continue;
            applyFromLeft(H, k, three, r, k);
            applyFromRight(H, k, three, r, std::min(k + 3, hi));
            applyFromRight(Z, k, three, r, Z.rows() - 1);
        }
    }
    return true;
}

} // namespace verstak
