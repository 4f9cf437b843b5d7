#include "dock/adjustment.h"

#include "common/error.h"
#include "dock/analysis.h"

#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/normal.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

namespace verstak::dock {

double chiSquareQuantile(double nu, double p)
{
    return boost::math::quantile(boost::math::chi_squared_distribution<double>(nu), p);
}

double normalQuantile(double p)
{
    return boost::math::quantile(boost::math::normal_distribution<double>(0.0, 1.0), p);
}

Mat3 Adjustment::cofactor(std::size_t i, std::size_t j) const
{
    Mat3 q = Mat3::Zero();
    if (i == j)
        q = pointInverse[i];
    if (globalCofactor.size() > 0)
        q += pointCoupling[i] * globalCofactor * pointCoupling[j].transpose();
    return q;
}

Mat3 Adjustment::posteriorCovariance(std::size_t i) const
{
    return (redundancy > 0 ? sigma0Squared : 1.0) * points[i].cofactor;
}

const AdjustedPoint* Adjustment::find(const std::string& name) const
{
    for (const auto& p : points)
        if (p.name == name)
            return &p;
    return nullptr;
}

namespace {

constexpr int kMaxIterations = 30;

/// A linearised observation: v ≈ a_p·δX_p + Σ a_g δg + v0 with weight 1/σ².
struct Row
{
    int point = -1;                                ///< adjusted point, or none
    Vec3 dPoint = Vec3::Zero();
    std::vector<std::pair<int, double>> dGlobal;   ///< (index of a global unknown, ∂v/∂g)
    double residual = 0.0;                         ///< v at the current estimate
    double sigma = 1.0;
    AdjustedObservation meta;
};

Mat3 skew(const Vec3& v)
{
    Mat3 m;
    m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
    return m;
}

/// Everything that varies between iterations, and where each unknown sits.
class Model
{
public:
    Model(const Study& study, const AdjustmentStart& start) : study_(study), start_(start)
    {
        angleSigma_ = std::sqrt(ErrorSource{"", study.errors.angle, study.errors.angleDistribution}.variance());
        if (!(angleSigma_ > 0.0))
            throw InputError("instrument.delta_T_arcsec", "the adjustment weights the angles by δT: it must be positive");
        for (std::size_t t = 0; t < start.targets.size(); ++t)
            if (start.points[t])
            {
                pointOfTarget_.push_back(static_cast<int>(points_.size()));
                points_.push_back(*start.points[t]);
            }
            else
                pointOfTarget_.push_back(-1);

        // Which stations and bases take part: those with a used observation.
        std::vector<bool> used(study.stations.size(), false), circle(study.stations.size(), false);
        for (std::size_t t = 0; t < start.targets.size(); ++t)
            if (pointOfTarget_[t] >= 0)
                for (const auto& s : start.targets[t].sightings)
                    used[s.station] = true;
        for (std::size_t r = 0; r < study.measured.size(); ++r)
            if (backsightTarget(study, study.measured[r]))
            {
                backsights_.push_back(r);
                used[findStationIndex(study, study.measured[r].station)] = true;
            }
        for (const auto& row : study.measured)
            if (row.horizontalKind == HorizontalKind::Circle)
                circle[findStationIndex(study, row.station)] = true;

        const bool network = study.approach == Approach::Network;
        stationIndex_.assign(study.stations.size(), {-1, -1, -1});
        orientationIndex_.assign(study.stations.size(), -1);
        stations_.resize(study.stations.size());
        orientations_.assign(study.stations.size(), 0.0);
        for (std::size_t k = 0; k < study.stations.size(); ++k)
        {
            stations_[k] = study.stations[k].position;
            if (!used[k])
                continue;
            for (int a = 0; a < 3; ++a)
            {
                stationSigma_[a] = std::sqrt(
                    ErrorSource{"", study.errors.station(a), study.errors.stationDistribution}.variance());
                if (network && stationSigma_[a] > 0.0)
                    stationIndex_[k][static_cast<std::size_t>(a)] = globals_++;
            }
            if (circle[k])
            {
                orientationIndex_[k] = globals_++;
                orientations_[k] = start.orientations[k].value_or(0.0);
            }
        }
        frames_ = start.baseFrames;
        frames_.resize(static_cast<std::size_t>(study.bases));
        baseIndex_.assign(static_cast<std::size_t>(study.bases), -1);
        for (std::size_t k = 0; k < study.stations.size(); ++k)
        {
            const auto base = static_cast<std::size_t>(study.stations[k].base);
            if (used[k] && base > 0 && baseIndex_[base] < 0)
            {
                baseIndex_[base] = globals_;
                globals_ += 7; // translation, small rotation, log scale
            }
        }
    }

    int pointCount() const { return static_cast<int>(points_.size()); }
    int globalCount() const { return globals_; }

    /// Every observation linearised at the current estimate.
    std::vector<Row> linearise() const
    {
        std::vector<Row> rows;
        for (std::size_t t = 0; t < start_.targets.size(); ++t)
        {
            const int p = pointOfTarget_[t];
            if (p < 0)
                continue;
            for (const auto& s : start_.targets[t].sightings)
                addAngles(rows, s.row, s.station, p, start_.targets[t].name);
        }
        for (const std::size_t r : backsights_)
            addAngles(rows, r, findStationIndex(study_, study_.measured[r].station), -1, study_.measured[r].point);
        for (std::size_t k = 0; k < stations_.size(); ++k)
            for (int a = 0; a < 3; ++a)
                if (const int g = stationIndex_[k][static_cast<std::size_t>(a)]; g >= 0)
                {
                    Row row;
                    row.dGlobal = {{g, 1.0}};
                    row.residual = stations_[k](a) - study_.stations[k].position(a);
                    row.sigma = stationSigma_[a];
                    row.meta.kind = static_cast<ObservationKind>(static_cast<int>(ObservationKind::StationX) + a);
                    row.meta.station = k;
                    row.meta.target = study_.stations[k].name;
                    rows.push_back(std::move(row));
                }
        return rows;
    }

    void update(const Eigen::VectorXd& dPoints, const Eigen::VectorXd& dGlobals)
    {
        for (std::size_t p = 0; p < points_.size(); ++p)
            points_[p] += dPoints.segment<3>(3 * static_cast<Eigen::Index>(p));
        for (std::size_t k = 0; k < stations_.size(); ++k)
        {
            for (int a = 0; a < 3; ++a)
                if (const int g = stationIndex_[k][static_cast<std::size_t>(a)]; g >= 0)
                    stations_[k](a) += dGlobals(g);
            if (orientationIndex_[k] >= 0)
                orientations_[k] += dGlobals(orientationIndex_[k]);
        }
        for (std::size_t b = 1; b < frames_.size(); ++b)
            if (const int g = baseIndex_[b]; g >= 0)
            {
                Similarity& f = frames_[b];
                f.translation += dGlobals.segment<3>(g);
                const Vec3 turn = dGlobals.segment<3>(g + 3);
                if (turn.norm() > 0.0)
                    f.rotation = f.rotation * Eigen::AngleAxisd(turn.norm(), turn.normalized()).toRotationMatrix();
                f.scale *= std::exp(dGlobals(g + 6));
            }
    }

    const std::vector<Vec3>& points() const { return points_; }
    const std::vector<int>& pointOfTarget() const { return pointOfTarget_; }
    const std::vector<Vec3>& stations() const { return stations_; }
    const std::vector<double>& orientations() const { return orientations_; }
    const std::vector<Similarity>& frames() const { return frames_; }
    int stationUnknown(std::size_t k, int axis) const { return stationIndex_[k][static_cast<std::size_t>(axis)]; }
    int orientationUnknown(std::size_t k) const { return orientationIndex_[k]; }

private:
    /// The horizontal and vertical angle of row `r` from station k to point p (≥ 0), or to
    /// the known target of a backsight (p < 0).
    void addAngles(std::vector<Row>& rows, std::size_t r, std::size_t k, int p, const std::string& target) const
    {
        const MeasuredAngle& m = study_.measured[r];
        const auto base = static_cast<std::size_t>(study_.stations[k].base);
        const Similarity& frame = frames_[base];
        // The target in the station's frame and ∂(target)/∂(point).
        Vec3 y;
        Mat3 dYdX = Mat3::Identity();
        std::size_t targetStation = kNone;
        if (p >= 0)
        {
            const Vec3& X = points_[static_cast<std::size_t>(p)];
            if (base == 0)
                y = X;
            else
            {
                dYdX = frame.rotation.transpose() / frame.scale;
                y = dYdX * (X - frame.translation);
            }
        }
        else if ((targetStation = findStationIndex(study_, target)) != kNone)
            y = stations_[targetStation];
        else
            y = *backsightTarget(study_, m);
        const Vec3 d = y - stations_[k];
        const double rho2 = d.x() * d.x() + d.y() * d.y();
        const double rho = std::sqrt(rho2);
        const double c = study_.solution.refraction.coefficient();
        const double u = d.z() - c * rho2;
        const Vec3 dRho(d.x() / rho, d.y() / rho, 0.0);

        for (int vertical = 0; vertical < 2; ++vertical)
        {
            Row row;
            row.sigma = angleSigma_;
            row.meta.row = r;
            row.meta.station = k;
            row.meta.target = target;
            row.meta.backsight = p < 0;
            Vec3 g; // ∂(predicted)/∂d
            double sign = 1.0; // the quantity as read runs against A (α, Hz) or φ (z)
            if (!vertical)
            {
                row.meta.kind = ObservationKind::Horizontal;
                row.meta.distance = rho;
                const double A = std::atan2(d.y(), d.x());
                g = Vec3(-d.y() / rho2, d.x() / rho2, 0.0);
                if (m.horizontalKind == HorizontalKind::Circle)
                {
                    // Hz = ω − A
                    row.residual = wrapAngle(orientations_[k] - A - m.horizontal);
                    g = -g;
                    row.dGlobal.push_back({orientationIndex_[k], 1.0});
                }
                else
                {
                    row.residual = wrapAngle(A - m.angles.azimuth);
                    sign = m.horizontalKind == HorizontalKind::SurveyAzimuth ? -1.0 : 1.0;
                }
            }
            else
            {
                row.meta.kind = ObservationKind::Vertical;
                row.meta.distance = d.norm();
                const double phi = std::atan2(u, rho);
                // dφ = (ρ du − u dρ)/(ρ² + u²), du = dz − 2cρ dρ
                g = (rho * Vec3::UnitZ() - (2.0 * c * rho * rho + u) * dRho) / (rho2 + u * u);
                row.residual = phi - m.angles.elevation;
                sign = m.verticalKind == VerticalKind::Zenith ? -1.0 : 1.0;
            }
            if (p >= 0)
            {
                row.point = p;
                row.dPoint = dYdX.transpose() * g;
            }
            for (int a = 0; a < 3; ++a)
            {
                if (const int s = stationIndex_[k][static_cast<std::size_t>(a)]; s >= 0)
                    row.dGlobal.push_back({s, -g(a)});
                if (targetStation != kNone)
                    if (const int s = stationIndex_[targetStation][static_cast<std::size_t>(a)]; s >= 0)
                        row.dGlobal.push_back({s, g(a)});
            }
            if (p >= 0 && base > 0)
            {
                // y = Rᵀ(X − t)/s with R ← R(I + [δθ]×), s ← s·e^δσ:
                // ∂y/∂t = −Rᵀ/s, ∂y/∂δθ = [y]×, ∂y/∂δσ = −y.
                const int b = baseIndex_[base];
                const Vec3 dt = -dYdX.transpose() * g;
                const Vec3 dTheta = skew(y).transpose() * g;
                for (int a = 0; a < 3; ++a)
                {
                    row.dGlobal.push_back({b + a, dt(a)});
                    row.dGlobal.push_back({b + 3 + a, dTheta(a)});
                }
                row.dGlobal.push_back({b + 6, -y.dot(g)});
            }
            // Residuals are reported in the sense of the quantity read.
            row.meta.residual = sign * row.residual;
            rows.push_back(std::move(row));
        }
    }

    const Study& study_;
    const AdjustmentStart& start_;
    double angleSigma_ = 0.0;
    Vec3 stationSigma_ = Vec3::Zero();
    std::vector<Vec3> points_;
    std::vector<int> pointOfTarget_;
    std::vector<std::size_t> backsights_;
    std::vector<std::array<int, 3>> stationIndex_;
    std::vector<int> orientationIndex_;
    std::vector<int> baseIndex_;
    std::vector<Vec3> stations_;
    std::vector<double> orientations_;
    std::vector<Similarity> frames_;
    int globals_ = 0;
};

/// The normal equations in arrowhead form, eliminated down to the global unknowns.
struct Elimination
{
    std::vector<Mat3> pointInverse;          ///< N_pp⁻¹
    std::vector<Eigen::MatrixXd> coupling;   ///< K_p = N_pp⁻¹ N_pg
    Eigen::MatrixXd globalCofactor;          ///< (N_gg − Σ N_gp K_p)⁻¹
    Eigen::VectorXd dPoints, dGlobals;
};

Elimination solve(const std::vector<Row>& rows, int points, int globals, const std::vector<std::string>& names)
{
    std::vector<Mat3> Npp(static_cast<std::size_t>(points), Mat3::Zero());
    std::vector<Eigen::MatrixXd> Npg(static_cast<std::size_t>(points), Eigen::MatrixXd::Zero(3, globals));
    std::vector<Vec3> bp(static_cast<std::size_t>(points), Vec3::Zero());
    Eigen::MatrixXd Ngg = Eigen::MatrixXd::Zero(globals, globals);
    Eigen::VectorXd bg = Eigen::VectorXd::Zero(globals);
    for (const Row& row : rows)
    {
        const double weight = 1.0 / (row.sigma * row.sigma);
        const double w = -row.residual; // observed − computed
        if (row.point >= 0)
        {
            const auto p = static_cast<std::size_t>(row.point);
            Npp[p] += weight * row.dPoint * row.dPoint.transpose();
            bp[p] += weight * w * row.dPoint;
            for (const auto& [g, a] : row.dGlobal)
                Npg[p].col(g) += weight * a * row.dPoint;
        }
        for (const auto& [g, a] : row.dGlobal)
        {
            bg(g) += weight * a * w;
            for (const auto& [h, b] : row.dGlobal)
                Ngg(g, h) += weight * a * b;
        }
    }
    Elimination e;
    e.dPoints = Eigen::VectorXd::Zero(3 * points);
    Eigen::MatrixXd S = Ngg;
    Eigen::VectorXd rhs = bg;
    for (std::size_t p = 0; p < Npp.size(); ++p)
    {
        // A point's block is singular when its lines of sight are parallel.
        const Eigen::SelfAdjointEigenSolver<Mat3> eigen(Npp[p]);
        if (!(eigen.eigenvalues()(0) > 1e-12 * eigen.eigenvalues()(2)))
            throw NumericError("point " + names[p] + ": its lines of sight do not determine it (parallel)");
        e.pointInverse.push_back(Npp[p].inverse());
        e.coupling.push_back(e.pointInverse.back() * Npg[p]);
        S -= Npg[p].transpose() * e.coupling.back();
        rhs -= e.coupling.back().transpose() * bp[p];
    }
    if (globals > 0)
    {
        S = 0.5 * (S + S.transpose()).eval();
        const Eigen::LDLT<Eigen::MatrixXd> ldlt(S);
        if (ldlt.info() != Eigen::Success || !ldlt.isPositive() || !(ldlt.rcond() > 1e-14))
            throw NumericError("the station, orientation and base unknowns are not determined by the observations "
                               "(a backsight or common points missing)");
        e.dGlobals = ldlt.solve(rhs);
        e.globalCofactor = ldlt.solve(Eigen::MatrixXd::Identity(globals, globals));
        e.globalCofactor = 0.5 * (e.globalCofactor + e.globalCofactor.transpose()).eval();
    }
    else
        e.dGlobals = Eigen::VectorXd::Zero(0);
    for (std::size_t p = 0; p < Npp.size(); ++p)
    {
        Vec3 dp = e.pointInverse[p] * bp[p];
        if (globals > 0)
            dp -= e.coupling[p] * e.dGlobals;
        e.dPoints.segment<3>(3 * static_cast<Eigen::Index>(p)) = dp;
    }
    return e;
}

} // namespace

Adjustment adjust(const Study& study, const AdjustmentStart& start)
{
    Model model(study, start);
    std::vector<std::string> names;
    for (std::size_t t = 0; t < start.targets.size(); ++t)
        if (model.pointOfTarget()[t] >= 0)
            names.push_back(start.targets[t].name);
    Adjustment result;
    result.globalTestAlpha = study.solution.globalTestAlpha;
    std::vector<Row> rows = model.linearise();
    Elimination e;
    for (result.iterations = 1;; ++result.iterations)
    {
        e = solve(rows, model.pointCount(), model.globalCount(), names);
        model.update(e.dPoints, e.dGlobals);
        rows = model.linearise();
        const double step = std::max(e.dPoints.size() ? e.dPoints.cwiseAbs().maxCoeff() : 0.0,
                                     e.dGlobals.size() ? e.dGlobals.cwiseAbs().maxCoeff() : 0.0);
        if (step < 1e-10)
            break;
        if (result.iterations == kMaxIterations)
            throw NumericError("the adjustment did not converge in " + std::to_string(kMaxIterations) +
                               " iterations (last step " + std::to_string(step) + ")");
    }
    // Cofactors at the solution.
    e = solve(rows, model.pointCount(), model.globalCount(), names);
    result.pointInverse = e.pointInverse;
    result.pointCoupling = e.coupling;
    result.globalCofactor = e.globalCofactor;
    const int globals = model.globalCount();

    for (std::size_t t = 0, p = 0; t < start.targets.size(); ++t)
        if (model.pointOfTarget()[t] >= 0)
        {
            AdjustedPoint point;
            point.name = start.targets[t].name;
            point.common = start.targets[t].common;
            point.index = start.targets[t].index;
            point.position = model.points()[p];
            point.observations = 2 * static_cast<int>(start.targets[t].sightings.size());
            result.points.push_back(point);
            ++p;
        }
    for (std::size_t p = 0; p < result.points.size(); ++p)
        result.points[p].cofactor = result.cofactor(p, p);

    result.stations.resize(study.stations.size());
    for (std::size_t k = 0; k < study.stations.size(); ++k)
    {
        AdjustedStation& s = result.stations[k];
        s.position = model.stations()[k];
        Vec3 sigma = Vec3::Zero();
        bool any = false;
        for (int a = 0; a < 3; ++a)
            if (const int g = model.stationUnknown(k, a); g >= 0)
            {
                sigma(a) = std::sqrt(e.globalCofactor(g, g));
                any = true;
            }
        if (any)
            s.sigma = sigma;
        if (const int g = model.orientationUnknown(k); g >= 0)
        {
            s.orientation = model.orientations()[k];
            s.orientationSigma = std::sqrt(e.globalCofactor(g, g));
        }
    }
    result.baseFrames = model.frames();

    // Residuals, redundancy numbers and the tests.
    const std::size_t n = rows.size();
    result.unknowns = 3 * model.pointCount() + globals;
    result.redundancy = static_cast<int>(n) - result.unknowns;
    result.wCritical = normalQuantile(1.0 - study.solution.snoopingAlpha / 2.0);
    double largest = 0.0;
    for (const Row& row : rows)
    {
        AdjustedObservation o = row.meta;
        o.sigma = row.sigma;
        // a Q aᵀ with Q the cofactor of the unknowns this observation involves.
        Eigen::VectorXd aGlobal = Eigen::VectorXd::Zero(globals);
        for (const auto& [g, a] : row.dGlobal)
            aGlobal(g) += a;
        double q = 0.0;
        if (globals > 0)
            q += aGlobal.dot(e.globalCofactor * aGlobal);
        if (row.point >= 0)
        {
            const auto p = static_cast<std::size_t>(row.point);
            q += row.dPoint.dot(result.points[p].cofactor * row.dPoint);
            if (globals > 0)
                q -= 2.0 * row.dPoint.dot(e.coupling[p] * (e.globalCofactor * aGlobal));
        }
        o.redundancy = std::clamp(1.0 - q / (row.sigma * row.sigma), 0.0, 1.0);
        result.weightedSquares += row.residual * row.residual / (row.sigma * row.sigma);
        if (o.redundancy > 1e-4)
        {
            o.w = o.residual / (row.sigma * std::sqrt(o.redundancy));
            if (std::abs(*o.w) > result.wCritical && std::abs(*o.w) > largest)
            {
                largest = std::abs(*o.w);
                result.suspect = result.observations.size();
            }
        }
        result.observations.push_back(std::move(o));
    }
    if (result.redundancy > 0)
    {
        const double nu = result.redundancy;
        result.sigma0Squared = result.weightedSquares / nu;
        result.chiSquareLow = chiSquareQuantile(nu, study.solution.globalTestAlpha / 2.0);
        result.chiSquareHigh = chiSquareQuantile(nu, 1.0 - study.solution.globalTestAlpha / 2.0);
        result.globalTestPassed =
            result.weightedSquares >= result.chiSquareLow && result.weightedSquares <= result.chiSquareHigh;
    }
    return result;
}

} // namespace verstak::dock
