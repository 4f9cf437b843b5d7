#include "dock/analysis.h"

#include "common/error.h"
#include "common/threads.h"

#include <algorithm>
#include <bit>
#include <cmath>

namespace verstak::dock {

double ErrorSource::variance() const
{
    return distribution == Distribution::Normal ? (limit / 3.0) * (limit / 3.0) : limit * limit / 3.0;
}

// ---- the chain ---------------------------------------------------------------------------

MeasurementChain::MeasurementChain(const Study& study, std::size_t point, std::size_t commonPointsUsed)
    : study_(study), point_(study.points.at(point)), nominal_(toDock(study.pose, point_.drawing))
{
    const ErrorLimits& e = study.errors;
    const char* const offsetNames[] = {"Δa", "Δb", "Δc"};
    const char* const attitudeNames[] = {"Δψ", "Δϑ", "Δγ"};
    const char* const drawingNames[] = {"Δx1", "Δy1", "Δz1"};
    for (int i = 0; i < 3; ++i)
        sources_.push_back({offsetNames[i], e.offset(i), e.poseDistribution});
    for (int i = 0; i < 3; ++i)
        sources_.push_back({attitudeNames[i], e.attitude(i), e.poseDistribution});
    for (int i = 0; i < 3; ++i)
        sources_.push_back({drawingNames[i], e.drawing(i), e.drawingDistribution});
    const bool network = study.approach == Approach::Network;
    auto addSightings = [&](const std::vector<std::size_t>& stations, const std::string& suffix) {
        for (const std::size_t k : stations)
        {
            sources_.push_back({"δA " + study.stations[k].name + suffix, e.angle, e.angleDistribution});
            sources_.push_back({"δφ " + study.stations[k].name + suffix, e.angle, e.angleDistribution});
            if (network)
            {
                const char* const axes[] = {"Δx0 ", "Δy0 ", "Δz0 "};
                for (int axis = 0; axis < 3; ++axis)
                    sources_.push_back({axes[axis] + study.stations[k].name + suffix, e.station(axis),
                                        e.stationDistribution});
            }
        }
    };
    addSightings(point_.stations, "");
    tied_ = study.approach == Approach::Isolated && point_.base != 0;
    if (tied_)
    {
        for (std::size_t k = 0; k < study.stations.size(); ++k)
            if (study.stations[k].base == 0)
                referenceStations_.push_back(k);
        commonPoints_ = std::min(commonPointsUsed, study.commonPoints.size());
        for (std::size_t i = 0; i < commonPoints_; ++i)
        {
            addSightings(referenceStations_, " @ " + study.commonPoints[i].name);
            addSightings(point_.stations, " @ " + study.commonPoints[i].name);
        }
    }
}

Eigen::Matrix<double, 3, Eigen::Dynamic> MeasurementChain::jacobian() const
{
    const std::size_t n = sources_.size();
    Eigen::Matrix<double, 3, Eigen::Dynamic> J = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, static_cast<Eigen::Index>(n));
    std::vector<double> errors(n, 0.0);
    for (std::size_t i = 0; i < n; ++i)
    {
        const double step = 1e-3 * sources_[i].limit;
        if (!(step > 0.0))
            continue;
        errors[i] = step;
        const Vec3 plus = evaluate(errors.data());
        errors[i] = -step;
        const Vec3 minus = evaluate(errors.data());
        errors[i] = 0.0;
        J.col(static_cast<Eigen::Index>(i)) = (plus - minus) / (2.0 * step);
    }
    return J;
}

// ---- (1) worst case, (2) linear ------------------------------------------------------------

WorstCase worstCase(const Eigen::Matrix<double, 3, Eigen::Dynamic>& jacobian, const std::vector<ErrorSource>& sources)
{
    std::vector<Vec3> terms; // each term of (7) at its passport limit
    for (std::size_t i = 0; i < sources.size(); ++i)
        if (sources[i].limit > 0.0)
            terms.push_back(jacobian.col(static_cast<Eigen::Index>(i)) * sources[i].limit);
    WorstCase result;
    result.terms = terms.size();
    if (terms.empty())
        return result;
    if (terms.size() <= 20)
    {
        // All sign combinations in Gray-code order: one term flips per step.
        Vec3 sum = Vec3::Zero();
        for (const Vec3& t : terms)
            sum -= t;
        std::vector<bool> positive(terms.size(), false);
        result.min = result.max = sum;
        const std::uint64_t combinations = std::uint64_t{1} << terms.size();
        for (std::uint64_t step = 1; step < combinations; ++step)
        {
            const std::size_t flip = static_cast<std::size_t>(std::countr_zero(step));
            sum += (positive[flip] ? -2.0 : 2.0) * terms[flip];
            positive[flip] = !positive[flip];
            result.min = result.min.cwiseMin(sum);
            result.max = result.max.cwiseMax(sum);
        }
        result.enumerated = true;
    }
    else
    {
        // Too many terms to enumerate: the extremes of a linear form over the sign box are
        // ±Σ|term| per axis, attained by choosing each sign to match.
        Vec3 range = Vec3::Zero();
        for (const Vec3& t : terms)
            range += t.cwiseAbs();
        result.min = -range;
        result.max = range;
    }
    return result;
}

LinearPropagation propagate(const Eigen::Matrix<double, 3, Eigen::Dynamic>& jacobian,
                            const std::vector<ErrorSource>& sources)
{
    Eigen::VectorXd variances(static_cast<Eigen::Index>(sources.size()));
    for (std::size_t i = 0; i < sources.size(); ++i)
        variances(static_cast<Eigen::Index>(i)) = sources[i].variance();
    LinearPropagation result;
    result.covariance = jacobian * variances.asDiagonal() * jacobian.transpose();
    result.covariance = 0.5 * (result.covariance + result.covariance.transpose()).eval();
    const Eigen::SelfAdjointEigenSolver<Mat3> eigen(result.covariance);
    result.semiAxes = eigen.eigenvalues().cwiseMax(0.0).cwiseSqrt();
    result.axes = eigen.eigenvectors();
    return result;
}

// ---- closed forms --------------------------------------------------------------------------

void IntersectionTerms::add(const Vec3& station, const Vec3& point, double angleVariance, const Vec3& stationVariance)
{
    const Vec3 d = point - station;
    const double rho = std::sqrt(d.x() * d.x() + d.y() * d.y());
    const Vec3 u = d / std::sqrt(rho * rho + d.z() * d.z());
    // ΔA, Δφ of the article move the line of sight at S by ρ·ΔA along e_A and r·Δφ along
    // e_φ: ρ e_A = (−Δy, Δx, 0), r e_φ = (−Δz Δx/ρ, −Δz Δy/ρ, ρ).
    const Vec3 alongA(-d.y(), d.x(), 0.0);
    const Vec3 alongPhi(-d.z() * d.x() / rho, -d.z() * d.y() / rho, rho);
    normal += Mat3::Identity() - u * u.transpose();
    spread += angleVariance * (alongA * alongA.transpose() + alongPhi * alongPhi.transpose());
    // A station error ΔT moves it by −P ΔT, P = I − u uᵀ: P D P = D − u wᵀ − w uᵀ + (u·w) u uᵀ, w = D u.
    const Vec3 w = stationVariance.cwiseProduct(u);
    spread += Mat3(stationVariance.asDiagonal()) - u * w.transpose() - w * u.transpose() + u.dot(w) * u * u.transpose();
}

Mat3 IntersectionTerms::covariance() const
{
    const Mat3 inverse = normal.inverse();
    return inverse * spread * inverse.transpose();
}

double IntersectionTerms::covarianceTrace() const
{
    // M is symmetric, so M⁻¹ = adj(M)/det and tr(M⁻¹ S M⁻ᵀ) = Σ_ij (adj S)_ij adj_ij / det².
    const Mat3& m = normal;
    Mat3 adjugate;
    adjugate(0, 0) = m(1, 1) * m(2, 2) - m(1, 2) * m(2, 1);
    adjugate(1, 1) = m(0, 0) * m(2, 2) - m(0, 2) * m(2, 0);
    adjugate(2, 2) = m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0);
    adjugate(1, 0) = adjugate(0, 1) = m(0, 2) * m(2, 1) - m(0, 1) * m(2, 2);
    adjugate(2, 0) = adjugate(0, 2) = m(0, 1) * m(1, 2) - m(0, 2) * m(1, 1);
    adjugate(2, 1) = adjugate(1, 2) = m(0, 2) * m(1, 0) - m(0, 0) * m(1, 2);
    const double det = m(0, 0) * adjugate(0, 0) + m(0, 1) * adjugate(1, 0) + m(0, 2) * adjugate(2, 0);
    return (adjugate * spread).cwiseProduct(adjugate).sum() / (det * det);
}

Mat3 intersectionCovariance(const std::vector<Vec3>& stations, const Vec3& point, double angleVariance,
                            const Vec3& stationVariance)
{
    IntersectionTerms terms;
    for (const Vec3& station : stations)
        terms.add(station, point, angleVariance, stationVariance);
    return terms.covariance();
}

double planeIntersectionError(double S1, double S2, double angle, double sigmaAngle)
{
    const std::vector<Vec3> stations = {Vec3(S1, 0.0, 0.0), Vec3(S2 * std::cos(angle), S2 * std::sin(angle), 0.0)};
    const Mat3 C = intersectionCovariance(stations, Vec3::Zero(), sigmaAngle * sigmaAngle, Vec3::Zero());
    return std::sqrt(C(0, 0) + C(1, 1));
}

} // namespace verstak::dock
