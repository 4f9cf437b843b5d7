// The estimator family behind one interface: KF, AKF (the article's eqs. 17–19), NKF (EKF
// on the nonlinear error model), NAKF (the AKF's adaptive covariance in the NKF) and the
// GMDH-modified NKF. All are one Filter<Model> configured by an EstimatorSpec.
#pragma once

#include "ins/discretise.h"
#include "ins/gmdh.h"

#include <deque>
#include <string>
#include <vector>

namespace verstak::ins {

enum class EstimatorKind
{
    Kf,
    Akf,
    Nkf,
    Nakf,
    GmdhNkf
};

std::string estimatorId(EstimatorKind kind);    ///< "kf", "akf", "nkf", "nakf", "gmdh_nkf"
std::string estimatorLabel(EstimatorKind kind); ///< "KF", "AKF", "NKF", "NAKF", "GMDH-NKF"
bool parseEstimatorKind(const std::string& id, EstimatorKind& kind);
inline bool isNonlinear(EstimatorKind k) { return k == EstimatorKind::Nkf || k == EstimatorKind::Nakf || k == EstimatorKind::GmdhNkf; }
inline bool isAdaptive(EstimatorKind k) { return k == EstimatorKind::Akf || k == EstimatorKind::Nakf; }

struct AdaptiveSpec
{
    int window = 0;      ///< innovations averaged for E[u uᵀ]: 0 = the whole history (19), else a sliding window
    bool adaptR = false; ///< estimate R = E[u uᵀ] − H P⁻ Hᵀ instead of the process noise (17)
};

struct IndicatorSpec
{
    int window = 10;          ///< updates whose NIS are summed
    double falseAlarm = 1e-4; ///< probability that a consistent filter trips it at one update
};

struct GmdhSpec
{
    double sample = 30.0;   ///< s of innovations the model is built from
    double renewal = 3.0;   ///< s between rebuilds (the article's 3 s)
    double horizon = 30.0;  ///< s the model may be extrapolated past its sample (outages)
    double minGain = 0.3;   ///< a model is used only if it explains this fraction of the innovations
    GmdhOptions options;
};

struct EstimatorSpec
{
    EstimatorKind kind = EstimatorKind::Kf;
    AdaptiveSpec adaptive;
    IndicatorSpec indicator;
    GmdhSpec gmdh;
};

/// Divergence indicator on the innovations: the sum of the last `window` NIS values is
/// χ²(window·m) distributed for a filter whose covariance is right (the Cramér–Rao bound
/// of a linear Gaussian model); it fires when the sum exceeds its (1 − falseAlarm) quantile.
class DivergenceIndicator
{
public:
    DivergenceIndicator(int window, int dof, double falseAlarm);
    /// Add one update's NIS; true while the indicator fires.
    bool add(double nis);
    double threshold() const { return threshold_; }
    double statistic() const { return sum_; }

private:
    std::deque<double> values_;
    std::size_t window_;
    double sum_ = 0.0;
    double threshold_;
};

/// χ² quantile (Boost.Math).
double chiSquareQuantile(double dof, double probability);

struct SwitchEvent
{
    double t = 0.0;
    int mode = 0;           ///< 0 = the filter's own model, 1 = corrected by the GMDH model
    std::string reason;
};

struct GmdhRebuild
{
    double t = 0.0;
    double nanoseconds = 0.0;
    std::vector<std::string> models; ///< per measured component
    std::vector<int> terms;
    std::vector<double> criterion;
};

template <class Model>
class Filter
{
public:
    static constexpr int N = Model::N;
    static constexpr int M = Model::M;
    using State = typename Model::State;
    using Matrix = typename Model::Matrix;
    using MVector = Eigen::Matrix<double, M, 1>;
    using MMatrix = Eigen::Matrix<double, M, M>;

    struct UpdateResult
    {
        MVector innovation;
        MMatrix S;
        double nis = 0.0;
        bool firing = false;
    };

    Filter(const Model& model, const EstimatorSpec& spec, Discretisation discretisation, const State& x0,
           const Matrix& P0, const MMatrix& R, double aidingPeriod);

    void predict(const ModelContext& context, double T, double t);
    UpdateResult update(const MVector& z, double t);

    /// The filter's state (its own model's estimate).
    const State& x() const { return x_; }
    /// The estimate it reports: x plus, in the GMDH-corrected mode, the GMDH model of what
    /// the own model misses in the measured components.
    State estimate() const;
    const Matrix& P() const { return P_; }
    int mode() const { return mode_; }
    const std::vector<SwitchEvent>& switches() const { return switches_; }
    const std::vector<GmdhRebuild>& rebuilds() const { return rebuilds_; }
    const std::vector<double>& divergenceEvents() const { return divergenceEvents_; }
    /// Time of the GMDH rebuild done inside the last update(), ns (0 if none).
    double lastRebuildNanoseconds() const { return lastRebuildNs_; }
    const MMatrix& R() const { return R_; }

private:
    MVector correction(double t) const;
    void rebuild(double t);

    Model model_;
    EstimatorSpec spec_;
    Discretisation discretisation_;
    State x_;
    Matrix P_;
    MMatrix R_;
    typename Model::HMatrix H_;
    double aidingPeriod_;
    // Discrete linear model, recomputed only when the context changes.
    DiscreteModel<Model> linear_;
    ModelContext linearContext_;
    double linearStep_ = -1.0;
    // AKF: innovation statistics and the last gain.
    std::deque<MMatrix> innovationProducts_;
    MMatrix innovationSum_ = MMatrix::Zero();
    std::size_t innovationCount_ = 0;
    Eigen::Matrix<double, N, M> lastGain_ = Eigen::Matrix<double, N, M>::Zero();
    double sinceInjection_ = 0.0;
    // Divergence indicator (every estimator reports it; the GMDH-NKF acts on it).
    DivergenceIndicator indicator_;
    bool wasFiring_ = false;
    std::vector<double> divergenceEvents_;
    // GMDH-NKF.
    struct Sample
    {
        double t;
        MVector prior;      ///< H x⁻
        MVector innovation; ///< of the filter's own model, z − H x⁻
    };
    std::deque<Sample> sample_;
    std::vector<GmdhModel> models_;
    MVector argumentScale_ = MVector::Ones();
    // The GMDH models are trusted within their data only: the state argument is clamped
    // to the sample's range and the correction to the largest innovation of the sample.
    MVector argumentMin_ = MVector::Zero(), argumentMax_ = MVector::Zero(), targetMax_ = MVector::Zero();
    double sampleStart_ = 0.0, sampleEnd_ = 0.0;
    double lastRenewal_ = -1e300;
    MVector currentCorrection_ = MVector::Zero();
    int mode_ = 0;
    std::vector<SwitchEvent> switches_;
    std::vector<GmdhRebuild> rebuilds_;
    double lastRebuildNs_ = 0.0;
};

} // namespace verstak::ins
