// The measurement chain evaluated on batches of trials (structure of arrays), the inner
// loop of the Monte Carlo. Profiling the per-trial version (callgrind, README) showed most
// of a trial in atan2/sincos/hypot calls, a heap-allocated ray list and a 3×3 LDLT; here
// the lines of sight come without trigonometric calls — cos A = Δx/ρ, sin A = Δy/ρ,
// cos φ = ρ/r, sin φ = Δz/r of the true direction, turned by the small angle errors with
// the addition theorems — and the 3×3 normal equations are solved by their adjugate, in
// loops over trials the compiler vectorises.
#include "dock/analysis.h"

#include "common/error.h"

#include <cmath>

namespace verstak::dock {
namespace {

constexpr std::size_t kBatch = MeasurementChain::kBatch;

/// sin x and cos x for a batch. Angle errors are arc-seconds to arc-minutes, so their
/// Taylor series to x¹¹ and x¹² (truncation below 10⁻¹⁸ relative for |x| ≤ 0.2) replaces
/// the library calls; larger angles, which a passport limit hardly ever reaches, go to
/// std::sin/std::cos lane by lane, so a trial's value never depends on its batch.
void sinCos(const double* x, std::size_t count, double* s, double* c)
{
    for (std::size_t t = 0; t < count; ++t)
    {
        const double a = x[t], a2 = a * a;
        s[t] = a * (1.0 + a2 * (-1.0 / 6 + a2 * (1.0 / 120 + a2 * (-1.0 / 5040 + a2 * (1.0 / 362880 + a2 * (-1.0 / 39916800))))));
        c[t] = 1.0 + a2 * (-0.5 + a2 * (1.0 / 24 + a2 * (-1.0 / 720 + a2 * (1.0 / 40320 + a2 * (-1.0 / 3628800 + a2 * (1.0 / 479001600))))));
    }
    for (std::size_t t = 0; t < count; ++t)
        if (!(std::abs(x[t]) <= 0.2))
        {
            s[t] = std::sin(x[t]);
            c[t] = std::cos(x[t]);
        }
}

const double kZeros[kBatch] = {};

} // namespace

void MeasurementChain::intersectBatch(const std::vector<std::size_t>& stations, const double* const target[3],
                                      std::size_t targetStride, const Vec3& origin, const double*& errors,
                                      std::size_t stride, std::size_t count, bool stationErrors,
                                      double* const out[3]) const
{
    // Normal equations Σ (I − u uᵀ) (S − origin) = Σ (I − u uᵀ)(T − origin), lower triangle.
    double m00[kBatch] = {}, m10[kBatch] = {}, m11[kBatch] = {}, m20[kBatch] = {}, m21[kBatch] = {}, m22[kBatch] = {};
    double r0[kBatch] = {}, r1[kBatch] = {}, r2[kBatch] = {};
    double sinA[kBatch], cosA[kBatch], sinPhi[kBatch], cosPhi[kBatch];
    const double *tx = target[0], *ty = target[1], *tz = target[2];
    for (const std::size_t k : stations)
    {
        const Vec3& believed = study_.stations[k].position; // the rays start where the station is thought to be
        const double* dA = errors;
        const double* dPhi = errors + stride;
        const double *ex = kZeros, *ey = kZeros, *ez = kZeros;
        errors += 2 * stride;
        if (stationErrors)
        {
            ex = errors;
            ey = errors + stride;
            ez = errors + 2 * stride;
            errors += 3 * stride;
        }
        sinCos(dA, count, sinA, cosA);
        sinCos(dPhi, count, sinPhi, cosPhi);
        const double wx = believed.x() - origin.x(), wy = believed.y() - origin.y(), wz = believed.z() - origin.z();
        for (std::size_t t = 0; t < count; ++t)
        {
            // The angles read at the actual station: the true direction turned by δA, δφ.
            const double dx = tx[t * targetStride] - (believed.x() + ex[t]);
            const double dy = ty[t * targetStride] - (believed.y() + ey[t]);
            const double dz = tz[t * targetStride] - (believed.z() + ez[t]);
            const double rho = std::sqrt(dx * dx + dy * dy);
            const double r = std::sqrt(rho * rho + dz * dz);
            // A vertical sight has A = atan2(0, 0) = 0. (Arithmetic, not a branch or an
            // ordered comparison, so that the loop vectorises.)
            const double vertical = rho == 0.0 ? 1.0 : 0.0;
            const double perRho = 1.0 / (rho + vertical), perR = 1.0 / r;
            const double cA = (dx + vertical) * perRho, sA = dy * perRho;
            const double cP = rho * perR, sP = dz * perR;
            const double cAr = cA * cosA[t] - sA * sinA[t], sAr = sA * cosA[t] + cA * sinA[t];
            const double cPr = cP * cosPhi[t] - sP * sinPhi[t], sPr = sP * cosPhi[t] + cP * sinPhi[t];
            const double ux = cPr * cAr, uy = cPr * sAr, uz = sPr;
            m00[t] += 1.0 - ux * ux;
            m11[t] += 1.0 - uy * uy;
            m22[t] += 1.0 - uz * uz;
            m10[t] -= ux * uy;
            m20[t] -= ux * uz;
            m21[t] -= uy * uz;
            const double uw = ux * wx + uy * wy + uz * wz;
            r0[t] += wx - ux * uw;
            r1[t] += wy - uy * uw;
            r2[t] += wz - uz * uw;
        }
    }
    double det[kBatch];
    for (std::size_t t = 0; t < count; ++t)
    {
        // The symmetric adjugate; for two lines det = 2 sin²γ, below 10⁻¹² (γ < 0.15″) parallel.
        const double c00 = m11[t] * m22[t] - m21[t] * m21[t];
        const double c10 = m20[t] * m21[t] - m10[t] * m22[t];
        const double c20 = m10[t] * m21[t] - m20[t] * m11[t];
        const double c11 = m00[t] * m22[t] - m20[t] * m20[t];
        const double c21 = m10[t] * m20[t] - m00[t] * m21[t];
        const double c22 = m00[t] * m11[t] - m10[t] * m10[t];
        det[t] = m00[t] * c00 + m10[t] * c10 + m20[t] * c20;
        const double inverse = 1.0 / det[t];
        out[0][t] = (c00 * r0[t] + c10 * r1[t] + c20 * r2[t]) * inverse;
        out[1][t] = (c10 * r0[t] + c11 * r1[t] + c21 * r2[t]) * inverse;
        out[2][t] = (c20 * r0[t] + c21 * r1[t] + c22 * r2[t]) * inverse;
    }
    for (std::size_t t = 0; t < count; ++t)
        if (!(det[t] > 1e-12))
            throw NumericError("point '" + point_.name + "': the lines of sight became parallel under the errors");
}

void MeasurementChain::evaluateBatch(const double* errors, std::size_t stride, std::size_t count, double* dx,
                                     double* dy, double* dz) const
{
    if (count > kBatch)
        throw std::logic_error("MeasurementChain::evaluateBatch: more than kBatch trials");
    // ---- where the point physically is: R(ψ+Δψ, ϑ+Δϑ, γ+Δγ)(p1 + Δp1) + (a, b, c) + Δ(a, b, c)
    const Pose& pose = study_.pose;
    double sinYaw[kBatch], cosYaw[kBatch], sinPitch[kBatch], cosPitch[kBatch], sinRoll[kBatch], cosRoll[kBatch];
    sinCos(errors + 3 * stride, count, sinYaw, cosYaw);
    sinCos(errors + 4 * stride, count, sinPitch, cosPitch);
    sinCos(errors + 5 * stride, count, sinRoll, cosRoll);
    const double cy0 = std::cos(pose.yaw), sy0 = std::sin(pose.yaw);
    const double cp0 = std::cos(pose.pitch), sp0 = std::sin(pose.pitch);
    const double cr0 = std::cos(pose.roll), sr0 = std::sin(pose.roll);
    const Vec3& p1 = point_.drawing;
    double ax[kBatch], ay[kBatch], az[kBatch];
    for (std::size_t t = 0; t < count; ++t)
    {
        const double cy = cy0 * cosYaw[t] - sy0 * sinYaw[t], sy = sy0 * cosYaw[t] + cy0 * sinYaw[t];
        const double cp = cp0 * cosPitch[t] - sp0 * sinPitch[t], sp = sp0 * cosPitch[t] + cp0 * sinPitch[t];
        const double cr = cr0 * cosRoll[t] - sr0 * sinRoll[t], sr = sr0 * cosRoll[t] + cr0 * sinRoll[t];
        const double qx = p1.x() + errors[6 * stride + t];
        const double qy = p1.y() + errors[7 * stride + t];
        const double qz = p1.z() + errors[8 * stride + t];
        // R = Rz(ψ) Ry(ϑ) Rx(γ) as in rotation().
        ax[t] = cy * cp * qx + (cy * sp * sr - sy * cr) * qy + (cy * sp * cr + sy * sr) * qz + pose.offset.x() +
                errors[t];
        ay[t] = sy * cp * qx + (sy * sp * sr + cy * cr) * qy + (sy * sp * cr - cy * sr) * qz + pose.offset.y() +
                errors[stride + t];
        az[t] = -sp * qx + cp * sr * qy + cp * cr * qz + pose.offset.z() + errors[2 * stride + t];
    }
    // ---- a base j ≥ 1 sees the dock through its own frame (its stations' coordinates
    // are in it): the point in that frame
    const Similarity frame = tied_ ? study_.baseFrames.at(static_cast<std::size_t>(point_.base)) : Similarity{};
    if (tied_)
        for (std::size_t t = 0; t < count; ++t)
        {
            const Vec3 inBase = frame.applyInverse(Vec3(ax[t], ay[t], az[t]));
            ax[t] = inBase.x();
            ay[t] = inBase.y();
            az[t] = inBase.z();
        }
    const Vec3 origin = tied_ ? frame.applyInverse(nominal_) : nominal_;
    // ---- intersected from the stations' readings, relative to the nominal point
    const double* cursor = errors + 9 * stride;
    const double* const actual[3] = {ax, ay, az};
    double* const result[3] = {dx, dy, dz};
    intersectBatch(point_.stations, actual, 1, origin, cursor, stride, count,
                   study_.approach == Approach::Network, result);
    if (!tied_)
        return;
    // ---- isolated base: carried into base 0's frame by the Helmert tie fitted, trial by
    // trial, to the common points as both bases measured them.
    std::vector<double> local(3 * kBatch * commonPoints_), reference(3 * kBatch * commonPoints_);
    std::vector<Vec3> marksInBase(commonPoints_);
    for (std::size_t i = 0; i < commonPoints_; ++i)
    {
        const Vec3& mark = study_.commonPoints[i].position;
        marksInBase[i] = frame.applyInverse(mark);
        const Vec3& markInBase = marksInBase[i];
        const double* const fixed[3] = {&mark.x(), &mark.y(), &mark.z()};
        const double* const fixedInBase[3] = {&markInBase.x(), &markInBase.y(), &markInBase.z()};
        double* const ref[3] = {&reference[(3 * i) * kBatch], &reference[(3 * i + 1) * kBatch],
                                &reference[(3 * i + 2) * kBatch]};
        double* const loc[3] = {&local[(3 * i) * kBatch], &local[(3 * i + 1) * kBatch], &local[(3 * i + 2) * kBatch]};
        intersectBatch(referenceStations_, fixed, 0, mark, cursor, stride, count, false, ref);
        intersectBatch(point_.stations, fixedInBase, 0, markInBase, cursor, stride, count, false, loc);
    }
    std::vector<Vec3> from(commonPoints_), to(commonPoints_);
    for (std::size_t t = 0; t < count; ++t)
    {
        for (std::size_t i = 0; i < commonPoints_; ++i)
        {
            const Vec3& mark = study_.commonPoints[i].position;
            from[i] = marksInBase[i] + Vec3(local[(3 * i) * kBatch + t], local[(3 * i + 1) * kBatch + t],
                                  local[(3 * i + 2) * kBatch + t]);
            to[i] = mark + Vec3(reference[(3 * i) * kBatch + t], reference[(3 * i + 1) * kBatch + t],
                                reference[(3 * i + 2) * kBatch + t]);
        }
        const auto tie = fitSimilarity(from, to);
        if (!tie)
            throw NumericError("point '" + point_.name + "': the common points do not determine the Helmert tie");
        const Vec3 tied = tie->apply(origin + Vec3(dx[t], dy[t], dz[t])) - nominal_;
        dx[t] = tied.x();
        dy[t] = tied.y();
        dz[t] = tied.z();
    }
}

Vec3 MeasurementChain::evaluate(const double* errors) const
{
    Vec3 d;
    evaluateBatch(errors, 1, 1, &d.x(), &d.y(), &d.z());
    return d;
}

} // namespace verstak::dock
