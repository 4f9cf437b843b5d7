#include "dock/posefit.h"

#include <cmath>

namespace verstak::dock {

namespace {

/// ∂R/∂ψ, ∂R/∂ϑ, ∂R/∂γ of R = Rz(ψ) Ry(ϑ) Rx(γ).
std::array<Mat3, 3> rotationDerivatives(const Pose& pose)
{
    const double cy = std::cos(pose.yaw), sy = std::sin(pose.yaw);
    const double cp = std::cos(pose.pitch), sp = std::sin(pose.pitch);
    const double cr = std::cos(pose.roll), sr = std::sin(pose.roll);
    Mat3 Rz, Ry, Rx, dRz, dRy, dRx;
    Rz << cy, -sy, 0, sy, cy, 0, 0, 0, 1;
    Ry << cp, 0, sp, 0, 1, 0, -sp, 0, cp;
    Rx << 1, 0, 0, 0, cr, -sr, 0, sr, cr;
    dRz << -sy, -cy, 0, cy, -sy, 0, 0, 0, 0;
    dRy << -sp, 0, cp, 0, 0, 0, -cp, 0, -sp;
    dRx << 0, 0, 0, 0, -sr, -cr, 0, cr, -sr;
    return {dRz * Ry * Rx, Rz * dRy * Rx, Rz * Ry * dRx};
}

} // namespace

std::optional<PoseFit> fitPose(const std::vector<Vec3>& drawing, const std::vector<Vec3>& measured,
                               const Eigen::MatrixXd& covariance, const Pose& start)
{
    const auto n = static_cast<Eigen::Index>(drawing.size());
    if (n < 3 || static_cast<Eigen::Index>(measured.size()) != n || covariance.rows() != 3 * n)
        return std::nullopt;
    const Eigen::LLT<Eigen::MatrixXd> weights(covariance);
    if (weights.info() != Eigen::Success)
        return std::nullopt;
    PoseFit fit;
    fit.pose = start;
    Eigen::MatrixXd J(3 * n, 6);
    Eigen::VectorXd r(3 * n);
    Eigen::Matrix<double, 6, 6> normal;
    auto linearise = [&] {
        const Mat3 R = rotation(fit.pose);
        const auto dR = rotationDerivatives(fit.pose);
        for (Eigen::Index i = 0; i < n; ++i)
        {
            const Vec3& p1 = drawing[static_cast<std::size_t>(i)];
            r.segment<3>(3 * i) = measured[static_cast<std::size_t>(i)] - (R * p1 + fit.pose.offset);
            J.block<3, 3>(3 * i, 0) = Mat3::Identity();
            for (int a = 0; a < 3; ++a)
                J.block<3, 1>(3 * i, 3 + a) = dR[static_cast<std::size_t>(a)] * p1;
        }
        const Eigen::MatrixXd WJ = weights.solve(J);
        normal = J.transpose() * WJ;
        return Eigen::Matrix<double, 6, 1>(WJ.transpose() * r);
    };
    for (fit.iterations = 1; fit.iterations <= 30; ++fit.iterations)
    {
        const Eigen::Matrix<double, 6, 1> rhs = linearise();
        // Collinear points leave the turn about their line free.
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> spectrum(normal, Eigen::EigenvaluesOnly);
        if (!(spectrum.eigenvalues()(0) > 1e-12 * spectrum.eigenvalues()(5)))
            return std::nullopt;
        const Eigen::Matrix<double, 6, 1> step = normal.ldlt().solve(rhs);
        fit.pose.offset += step.head<3>();
        fit.pose.yaw += step(3);
        fit.pose.pitch += step(4);
        fit.pose.roll += step(5);
        if (step.head<3>().cwiseAbs().maxCoeff() < 1e-11 && step.tail<3>().cwiseAbs().maxCoeff() < 1e-13)
            break;
    }
    linearise();
    fit.covariance = normal.inverse();
    fit.weightedSquares = r.dot(weights.solve(r));
    fit.redundancy = static_cast<int>(3 * n - 6);
    for (Eigen::Index i = 0; i < n; ++i)
        fit.deviations.push_back(toShip(fit.pose, measured[static_cast<std::size_t>(i)]) -
                                 drawing[static_cast<std::size_t>(i)]);
    return fit;
}

} // namespace verstak::dock
