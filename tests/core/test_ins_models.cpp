// INS error models against their closed forms: the Schuler oscillation driven by an
// accelerometer bias and by a gyro drift, its 84.4 min period, the exact discretisation
// (Schuler block, Markov terms, Van Loan's Qd against a quadrature) and Euler's
// convergence to it as the step shrinks; the nonlinear model's Jacobian.
#include "ins/discretise.h"
#include "ins/earth.h"
#include "ins/simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace verstak::ins;

namespace {

SimulationSpec staticScenario(double duration, double step)
{
    SimulationSpec spec;
    spec.duration = duration;
    spec.step = step;
    spec.trajectory.latitude = 0.0;
    spec.gnss.period = 0.0;
    return spec;
}

} // namespace

TEST(InsModels, SchulerPeriodIs84Point4Minutes)
{
    EXPECT_NEAR(2.0 * std::numbers::pi / schulerFrequency() / 60.0, 84.4, 0.05);
}

TEST(InsModels, AccelerometerBiasAloneGivesSchulerSine)
{
    // dδV/dt = −gΦ + B, dΦ/dt = δV/R  ⇒  δV = (B/ω_s) sin ω_s t.
    const double B = 1e-3 * kStandardGravity; // 1 mg
    SimulationSpec spec = staticScenario(3 * 3600.0, 0.5);
    spec.trajectory.latitude = 45.0 * kDegree; // g ≈ 9.806 m/s², the 84.4 min of 2π√(R/g)
    spec.truth.accelBias = B;
    ChannelModel model;
    model.grade = spec.truth;
    ChannelModel::State x0;
    x0 << 0, 0, 0, B;
    const auto sim = simulate(model, spec, x0, 1);
    const double g = normalGravity(45.0 * kDegree), w = std::sqrt(g / kMeanRadius);
    double worst = 0.0;
    for (std::size_t k = 0; k < sim.truth.size(); k += 10)
    {
        const double t = static_cast<double>(k) * spec.step;
        worst = std::max(worst, std::abs(sim.truth[k](0) - B / w * std::sin(w * t)));
    }
    // Amplitude B/ω_s ≈ 7.9 m/s; the nonlinear sin Φ (Φ ≤ B/g = 1e-3) and RK4 stay below 1e-5 of it.
    EXPECT_LT(worst, 1e-5 * B / w) << "amplitude " << B / w << " m/s";

    // The period from the upward zero crossings of δV.
    std::vector<double> crossings;
    for (std::size_t k = 1; k < sim.truth.size(); ++k)
        if (sim.truth[k - 1](0) < 0.0 && sim.truth[k](0) >= 0.0)
        {
            const double a = sim.truth[k - 1](0), b = sim.truth[k](0);
            crossings.push_back((static_cast<double>(k - 1) + a / (a - b)) * spec.step);
        }
    ASSERT_GE(crossings.size(), 2u);
    EXPECT_NEAR((crossings[1] - crossings[0]) / 60.0, 2.0 * std::numbers::pi / w / 60.0, 1e-3);
    EXPECT_NEAR((crossings[1] - crossings[0]) / 60.0, 84.4, 0.1);
}

TEST(InsModels, GyroDriftAloneGivesMinusRDriftOneMinusCos)
{
    // dδV/dt = −gΦ, dΦ/dt = δV/R + ε  ⇒  δV = −R ε (1 − cos ω_s t).
    const double eps = 0.01 * kDegree / 3600.0; // 0.01 °/h
    SimulationSpec spec = staticScenario(2 * 3600.0, 0.5);
    spec.truth.gyroBias = eps;
    ChannelModel model;
    model.grade = spec.truth;
    const auto sim = simulate(model, spec, ChannelModel::State::Zero(), 1);
    const double g = normalGravity(0.0), w = std::sqrt(g / kMeanRadius);
    double worst = 0.0;
    for (std::size_t k = 0; k < sim.truth.size(); ++k)
    {
        const double t = static_cast<double>(k) * spec.step;
        const double expected = -kMeanRadius * eps * (1.0 - std::cos(w * t));
        worst = std::max(worst, std::abs(sim.truth[k](0) - expected));
    }
    EXPECT_LT(worst, 1e-6 * 2.0 * kMeanRadius * eps);
}

TEST(InsModels, ExactDiscretisationIsTheSchulerBlockAndTheMarkovTerms)
{
    ChannelModel model;
    model.grade.markovSigma = 0.1 * kDegree / 3600.0;
    model.grade.markovTau = 600.0;
    ModelContext c;
    const double T = 20.0, w = std::sqrt(c.g / c.R);
    const auto d = discretise(model, c, T, Discretisation::Exact);
    EXPECT_NEAR(d.Phi(0, 0), std::cos(w * T), 1e-12);
    EXPECT_NEAR(d.Phi(0, 1), -c.g / w * std::sin(w * T), 1e-9);
    EXPECT_NEAR(d.Phi(1, 0), std::sin(w * T) / (c.R * w), 1e-15);
    EXPECT_NEAR(d.Phi(1, 1), std::cos(w * T), 1e-12);
    EXPECT_NEAR(d.Phi(2, 2), std::exp(-T / 600.0), 1e-14);
    const double L2 = model.grade.markovSigma * model.grade.markovSigma;
    EXPECT_NEAR(d.Qd(2, 2) / L2, 1.0 - std::exp(-2.0 * T / 600.0), 1e-12);
}

TEST(InsModels, VanLoanProcessNoiseMatchesTheQuadrature)
{
    // Qd = ∫₀ᵀ e^(Fs) Qc e^(Fᵀs) ds by composite Simpson with 2000 panels.
    PlatformModel model;
    model.grade = {0.0, 0.05 / 60.0, 0.0, 0.01 * kDegree / 60.0, 0.02 * kDegree / 3600.0, 300.0};
    ModelContext c;
    c.aE = 2.0;
    c.aN = -1.0;
    c.tanLat = std::tan(55.0 * kDegree);
    const double T = 5.0;
    const auto d = discretise(model, c, T, Discretisation::Exact);
    const int n = 2000;
    PlatformModel::Matrix sum = PlatformModel::Matrix::Zero();
    const PlatformModel::Matrix F = model.F(c), Qc = model.Qc();
    for (int i = 0; i <= n; ++i)
    {
        const double s = T * i / n;
        const PlatformModel::Matrix E = (F * s).exp();
        const double weight = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
        sum += weight * E * Qc * E.transpose();
    }
    sum *= T / (3.0 * n);
    EXPECT_LT((sum - d.Qd).norm(), 1e-9 * d.Qd.norm());
    EXPECT_LT((d.Phi - (F * T).exp()).norm(), 1e-12);
}

TEST(InsModels, EulerConvergesToExactAsTheStepShrinks)
{
    // Propagate the bias response over 1000 s: Euler's global error is O(T).
    ChannelModel model;
    ModelContext c;
    ChannelModel::State x0;
    x0 << 0.0, 1e-4, 0.0, 1e-3;
    std::vector<double> errors;
    for (double T : {1.0, 0.1, 0.01})
    {
        const auto exact = discretise(model, c, T, Discretisation::Exact);
        const auto euler = discretise(model, c, T, Discretisation::Euler);
        ChannelModel::State a = x0, b = x0;
        const int steps = static_cast<int>(std::lround(1000.0 / T));
        for (int k = 0; k < steps; ++k)
        {
            a = exact.Phi * a;
            b = euler.Phi * b;
        }
        errors.push_back(std::abs(a(0) - b(0)));
    }
    EXPECT_GT(errors[0], 0.0);
    EXPECT_NEAR(errors[0] / errors[1], 10.0, 1.0);
    EXPECT_NEAR(errors[1] / errors[2], 10.0, 1.0);
}

TEST(InsModels, NonlinearJacobianIsTheLinearModelAtZeroAndDiffersAtLargeAzimuth)
{
    PlatformModel model;
    model.grade.markovTau = 1000.0;
    ModelContext c;
    c.aE = 3.0;
    c.aN = 4.0;
    c.tanLat = 1.0;
    const double T = 0.01;
    PlatformModel::Matrix J;
    nonlinearStep(model, PlatformModel::State::Zero(), c, T, J);
    EXPECT_LT((J - (model.F(c) * T).exp()).norm(), 1e-9);
    // At 30° of azimuth error the specific force is rotated for real: dδV_E/dt = a_E(cos ψ − 1) + a_N sin ψ.
    PlatformModel::State x = PlatformModel::State::Zero();
    x(4) = 30.0 * kDegree;
    const auto rates = model.rates(x, c);
    EXPECT_NEAR(rates(0), c.aE * (std::cos(x(4)) - 1.0) + c.aN * std::sin(x(4)), 1e-12);
    EXPECT_NEAR(rates(1), c.aN * (std::cos(x(4)) - 1.0) - c.aE * std::sin(x(4)), 1e-12);
    // Its Jacobian against central differences.
    const auto next = nonlinearStep(model, x, c, T, J);
    for (int i = 0; i < 8; ++i)
    {
        PlatformModel::State dx = PlatformModel::State::Zero();
        dx(i) = 1e-6;
        PlatformModel::Matrix unused;
        const auto plus = nonlinearStep(model, (x + dx).eval(), c, T, unused);
        const auto minus = nonlinearStep(model, (x - dx).eval(), c, T, unused);
        EXPECT_LT(((plus - minus) / 2e-6 - J.col(i)).norm(), 1e-6) << "column " << i;
    }
    (void)next;
}
