#include "ins/estimators.h"

#include "common/error.h"
#include "common/output.h"

#include <boost/math/distributions/chi_squared.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace verstak::ins {

std::string estimatorId(EstimatorKind kind)
{
    switch (kind)
    {
    case EstimatorKind::Kf:
        return "kf";
    case EstimatorKind::Akf:
        return "akf";
    case EstimatorKind::Nkf:
        return "nkf";
    case EstimatorKind::Nakf:
        return "nakf";
    case EstimatorKind::GmdhNkf:
        return "gmdh_nkf";
    }
    return "?";
}

std::string estimatorLabel(EstimatorKind kind)
{
    switch (kind)
    {
    case EstimatorKind::Kf:
        return "KF";
    case EstimatorKind::Akf:
        return "AKF";
    case EstimatorKind::Nkf:
        return "NKF";
    case EstimatorKind::Nakf:
        return "NAKF";
    case EstimatorKind::GmdhNkf:
        return "GMDH-NKF";
    }
    return "?";
}

bool parseEstimatorKind(const std::string& id, EstimatorKind& kind)
{
    for (auto k : {EstimatorKind::Kf, EstimatorKind::Akf, EstimatorKind::Nkf, EstimatorKind::Nakf,
                   EstimatorKind::GmdhNkf})
        if (estimatorId(k) == id)
        {
            kind = k;
            return true;
        }
    return false;
}

double chiSquareQuantile(double dof, double probability)
{
    return boost::math::quantile(boost::math::chi_squared(dof), probability);
}

DivergenceIndicator::DivergenceIndicator(int window, int dof, double falseAlarm)
    : window_(static_cast<std::size_t>(window)), threshold_(chiSquareQuantile(window * dof, 1.0 - falseAlarm))
{
}

bool DivergenceIndicator::add(double nis)
{
    values_.push_back(nis);
    sum_ += nis;
    if (values_.size() > window_)
    {
        sum_ -= values_.front();
        values_.pop_front();
    }
    return values_.size() == window_ && sum_ > threshold_;
}

template <class Model>
Filter<Model>::Filter(const Model& model, const EstimatorSpec& spec, Discretisation discretisation, const State& x0,
                      const Matrix& P0, const MMatrix& R, double aidingPeriod)
    : model_(model), spec_(spec), discretisation_(discretisation), x_(x0), P_(P0), R_(R), H_(model.H()),
      aidingPeriod_(aidingPeriod), indicator_(spec.indicator.window, M, spec.indicator.falseAlarm)
{
}

template <class Model>
void Filter<Model>::predict(const ModelContext& context, double T, double t)
{
    Matrix F;
    if (isNonlinear(spec_.kind))
        x_ = nonlinearStep(model_, x_, context, T, F);
    const bool adaptiveQ = isAdaptive(spec_.kind) && !spec_.adaptive.adaptR;
    if (!isNonlinear(spec_.kind) || !adaptiveQ)
    {
        if (linearStep_ != T || !(context == linearContext_))
        {
            linear_ = discretise(model_, context, T, discretisation_);
            linearContext_ = context;
            linearStep_ = T;
        }
    }
    if (!isNonlinear(spec_.kind))
    {
        F = linear_.Phi;
        x_ = F * x_;
    }
    P_ = F * P_ * F.transpose();
    if (adaptiveQ)
    {
        // Eq. (17): the process noise is K E[u uᵀ] Kᵀ, added once per aiding period (also
        // through outages, so that the covariance keeps growing without measurements).
        sinceInjection_ += T;
        if (sinceInjection_ >= aidingPeriod_ - 1e-9 && innovationCount_ > 0)
        {
            const MMatrix C = innovationSum_ / static_cast<double>(innovationCount_);
            P_ += lastGain_ * C * lastGain_.transpose();
            sinceInjection_ -= aidingPeriod_;
        }
    }
    else
        P_ += linear_.Qd;
    currentCorrection_ = mode_ == 1 ? correction(t) : MVector::Zero();
    P_ = 0.5 * (P_ + P_.transpose()).eval();
    if (!x_.allFinite() || !P_.allFinite())
        throw NumericError(estimatorLabel(spec_.kind) + ": the estimate is no longer finite at t = " +
                           formatNumber(t, 6) + " s (the filter diverged)");
}

template <class Model>
typename Filter<Model>::UpdateResult Filter<Model>::update(const MVector& z, double t)
{
    lastRebuildNs_ = 0.0;
    UpdateResult r;
    const MVector prior = H_ * x_;
    // The GMDH-corrected model predicts the measurement as H x⁻ + m(τ, H x⁻).
    const MVector rawInnovation = z - prior;
    r.innovation = rawInnovation - (mode_ == 1 ? correction(t) : MVector::Zero());
    const Eigen::Matrix<double, N, M> PH = P_ * H_.transpose();
    MMatrix Rk = R_;
    if (isAdaptive(spec_.kind) && spec_.adaptive.adaptR && innovationCount_ >= static_cast<std::size_t>(M) + 2)
    {
        // R̂ = E[u uᵀ] − H P⁻ Hᵀ (Mehra), kept at least 1 % of the prior R on the diagonal.
        const MMatrix C = innovationSum_ / static_cast<double>(innovationCount_);
        Rk = C - H_ * PH;
        for (int i = 0; i < M; ++i)
            Rk(i, i) = std::max(Rk(i, i), 0.01 * R_(i, i));
        R_ = 0.5 * (Rk + Rk.transpose());
        Rk = R_;
    }
    r.S = H_ * PH + Rk;
    const MMatrix Sinv = r.S.inverse();
    const Eigen::Matrix<double, N, M> K = PH * Sinv;
    r.nis = r.innovation.dot(Sinv * r.innovation);
    x_ += K * r.innovation;
    const Matrix IKH = Matrix::Identity() - K * H_;
    P_ = IKH * P_ * IKH.transpose() + K * Rk * K.transpose();
    P_ = 0.5 * (P_ + P_.transpose()).eval();
    lastGain_ = K;

    // Innovation statistics, eq. (19) or its sliding window.
    const MMatrix product = r.innovation * r.innovation.transpose();
    innovationSum_ += product;
    ++innovationCount_;
    if (spec_.adaptive.window > 0)
    {
        innovationProducts_.push_back(product);
        if (innovationProducts_.size() > static_cast<std::size_t>(spec_.adaptive.window))
        {
            innovationSum_ -= innovationProducts_.front();
            innovationProducts_.pop_front();
            --innovationCount_;
        }
    }

    r.firing = indicator_.add(r.nis);
    if (r.firing && !wasFiring_)
        divergenceEvents_.push_back(t);
    wasFiring_ = r.firing;

    if (spec_.kind == EstimatorKind::GmdhNkf)
    {
        sample_.push_back({t, prior, rawInnovation});
        while (!sample_.empty() && sample_.front().t < t - spec_.gmdh.sample)
            sample_.pop_front();
        if (t - lastRenewal_ >= spec_.gmdh.renewal - 1e-9 || (r.firing && mode_ == 0))
            rebuild(t);
        bool anyModel = false;
        for (const auto& m : models_)
            anyModel = anyModel || !m.isNull();
        if (mode_ == 0 && r.firing && anyModel)
        {
            mode_ = 1;
            switches_.push_back({t, 1, "divergence indicator fired: the GMDH model corrects the filter's model"});
        }
        else if (mode_ == 1 && !anyModel && !r.firing)
        {
            mode_ = 0;
            switches_.push_back({t, 0, "innovations show no structure: back to the filter's own model"});
        }
        currentCorrection_ = mode_ == 1 ? correction(t) : MVector::Zero();
    }
    if (!x_.allFinite() || !P_.allFinite())
        throw NumericError(estimatorLabel(spec_.kind) + ": the estimate is no longer finite at t = " +
                           formatNumber(t, 6) + " s (the filter diverged)");
    return r;
}

template <class Model>
void Filter<Model>::rebuild(double t)
{
    const auto start = std::chrono::steady_clock::now();
    lastRenewal_ = t;
    models_.assign(M, GmdhModel{});
    GmdhRebuild record;
    record.t = t;
    const Eigen::Index n = static_cast<Eigen::Index>(sample_.size());
    if (n >= 6)
    {
        sampleStart_ = sample_.front().t;
        sampleEnd_ = sample_.back().t;
        const double span = std::max(sampleEnd_ - sampleStart_, 1e-9);
        for (int j = 0; j < M; ++j)
        {
            // Arguments: time in the sample scaled to [−1, 1] and the predicted measured
            // component scaled by its RMS; the target is the own model's innovation.
            double rms = 0.0;
            for (const auto& s : sample_)
                rms += s.prior(j) * s.prior(j);
            rms = std::sqrt(rms / static_cast<double>(n));
            argumentScale_(j) = rms > 0.0 ? 1.0 / rms : 1.0;
            Eigen::MatrixXd X(n, 2);
            Eigen::VectorXd y(n);
            for (Eigen::Index i = 0; i < n; ++i)
            {
                const Sample& s = sample_[static_cast<std::size_t>(i)];
                X(i, 0) = 2.0 * (s.t - sampleStart_) / span - 1.0;
                X(i, 1) = s.prior(j) * argumentScale_(j);
                y(i) = s.innovation(j);
            }
            argumentMin_(j) = X.col(1).minCoeff();
            argumentMax_(j) = X.col(1).maxCoeff();
            targetMax_(j) = y.cwiseAbs().maxCoeff();
            GmdhModel model = buildGmdh(X, y, spec_.gmdh.options);
            if (model.criterion > 1.0 - spec_.gmdh.minGain)
                model = GmdhModel{};
            models_[static_cast<std::size_t>(j)] = model;
        }
        // Keep the sample span for the time argument of the corrections.
        sampleEnd_ = sample_.back().t;
    }
    for (const auto& m : models_)
    {
        record.models.push_back(m.polynomial.text({"τ", "ŷ"}));
        record.terms.push_back(static_cast<int>(m.polynomial.terms().size()));
        record.criterion.push_back(m.criterion);
    }
    rebuilds_.push_back(std::move(record));
    // The whole rebuild, its record included, is counted as the rebuild's cost.
    lastRebuildNs_ = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count();
    rebuilds_.back().nanoseconds = lastRebuildNs_;
}

template <class Model>
typename Filter<Model>::State Filter<Model>::estimate() const
{
    return x_ + H_.transpose() * currentCorrection_;
}

template <class Model>
typename Filter<Model>::MVector Filter<Model>::correction(double t) const
{
    MVector c = MVector::Zero();
    if (t - sampleEnd_ > spec_.gmdh.horizon || models_.empty())
        return c;
    const double span = std::max(sampleEnd_ - sampleStart_, 1e-9);
    const MVector prior = H_ * x_;
    for (int j = 0; j < M; ++j)
    {
        const auto& m = models_[static_cast<std::size_t>(j)];
        if (m.isNull())
            continue;
        const double args[2] = {2.0 * (t - sampleStart_) / span - 1.0,
                                std::clamp(prior(j) * argumentScale_(j), argumentMin_(j), argumentMax_(j))};
        c(j) = std::clamp(m.polynomial(args), -targetMax_(j), targetMax_(j));
    }
    return c;
}

template class Filter<ChannelModel>;
template class Filter<PlatformModel>;

} // namespace verstak::ins
