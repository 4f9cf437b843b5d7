// CVODE wrapper: closed forms, invariants, literature reference values and asymptotics.
#include "common/error.h"
#include "common/progress.h"
#include "numerics/ode.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

using Eigen::VectorXd;
using verstak::OdeOptions;

namespace {

VectorXd state(std::initializer_list<double> values)
{
    VectorXd v(static_cast<Eigen::Index>(values.size()));
    Eigen::Index i = 0;
    for (double value : values)
        v(i++) = value;
    return v;
}

struct RhsFailure : std::runtime_error
{
    using std::runtime_error::runtime_error;
};

} // namespace

TEST(Ode, ExponentialDecayMatchesClosedFormWithBothMethods)
{
    const double rate = 3.0;
    const auto rhs = [&](double, const VectorXd& y, VectorXd& dydt) { dydt = -rate * y; };
    for (const auto method : {OdeOptions::Method::Bdf, OdeOptions::Method::Adams}) {
        OdeOptions options;
        options.method = method;
        options.relativeTolerance = 1e-10;
        options.absoluteTolerance = 1e-14;
        const auto times = verstak::linspace(0.0, 2.0, 20);
        const auto solution = verstak::integrate(rhs, 0.0, state({1.0, -2.0}), times, options);
        ASSERT_EQ(solution.t.size(), times.size());
        for (std::size_t k = 0; k < times.size(); ++k) {
            EXPECT_EQ(solution.t[k], times[k]);
            const double exact = std::exp(-rate * times[k]);
            EXPECT_NEAR(solution.y[k](0), exact, 1e-8 * exact + 1e-13) << "t = " << times[k];
            EXPECT_NEAR(solution.y[k](1), -2.0 * exact, 2e-8 * exact + 1e-13);
        }
        EXPECT_EQ(solution.y[0], state({1.0, -2.0}));  // output at t0 is the initial state
        EXPECT_GT(solution.steps, 0);
        EXPECT_GE(solution.rhsEvaluations, solution.steps);
    }
}

TEST(Ode, RobertsonStiffKineticsWithBdfInFewSteps)
{
    // Robertson's reaction (Hairer & Wanner II, §IV.1): eigenvalues down to about −10⁴,
    // reference values at t = 40 from the literature; y1 + y2 + y3 = 1 is conserved.
    const auto rhs = [](double, const VectorXd& y, VectorXd& dydt) {
        dydt(0) = -0.04 * y(0) + 1e4 * y(1) * y(2);
        dydt(1) = 0.04 * y(0) - 1e4 * y(1) * y(2) - 3e7 * y(1) * y(1);
        dydt(2) = 3e7 * y(1) * y(1);
    };
    OdeOptions options;
    options.relativeTolerance = 1e-8;
    options.absoluteTolerance = 1e-14;
    const auto solution = verstak::integrate(rhs, 0.0, state({1.0, 0.0, 0.0}), {0.4, 4.0, 40.0}, options);
    const VectorXd& y = solution.y.back();
    EXPECT_NEAR(y(0), 0.7158270687, 1e-7);
    EXPECT_NEAR(y(1), 9.185534764e-6, 1e-11);
    EXPECT_NEAR(y(2), 0.2841637457, 1e-7);
    for (const auto& state : solution.y)
        EXPECT_NEAR(state.sum(), 1.0, 1e-12);
    EXPECT_LT(solution.steps, 1500);
    std::printf("Robertson to t = 40 with BDF: %ld steps, %ld right-hand side evaluations\n", solution.steps,
                solution.rhsEvaluations);

    // The same problem defeats the non-stiff method (fixed-point Adams) within a budget
    // several times larger; the message points to BDF.
    options.method = OdeOptions::Method::Adams;
    options.maxSteps = 5000;
    try {
        verstak::integrate(rhs, 0.0, state({1.0, 0.0, 0.0}), {40.0}, options);
        ADD_FAILURE() << "Adams should exhaust its step budget on a stiff problem";
    } catch (const verstak::NumericError& error) {
        const std::string message = error.what();
        EXPECT_NE(message.find("step budget of 5000"), std::string::npos) << message;
        EXPECT_NE(message.find("stiff"), std::string::npos) << message;
    }
}

TEST(Ode, VanDerPolRelaxationPeriodMatchesAsymptotics)
{
    // x'' − μ(1 − x²)x' + x = 0 with μ = 1000: the period is (3 − 2 ln 2) μ + 3α μ^(−1/3)
    // + O(ln μ / μ), α = 2.33811 the first zero of −Ai (Dorodnicyn's expansion).
    const double mu = 1000.0;
    const auto rhs = [&](double, const VectorXd& y, VectorXd& dydt) {
        dydt(0) = y(1);
        dydt(1) = mu * (1.0 - y(0) * y(0)) * y(1) - y(0);
    };
    OdeOptions options;
    options.relativeTolerance = 1e-8;
    options.absoluteTolerance = 1e-8;
    const auto times = verstak::linspace(0.0, 3000.0, 30000);
    const auto solution = verstak::integrate(rhs, 0.0, state({2.0, 0.0}), times, options);
    std::vector<double> downwardCrossings;
    for (std::size_t k = 1; k < times.size(); ++k) {
        const double a = solution.y[k - 1](0), b = solution.y[k](0);
        if (a > 0.0 && b <= 0.0)
            downwardCrossings.push_back(times[k - 1] + a / (a - b) * (times[k] - times[k - 1]));
    }
    ASSERT_EQ(downwardCrossings.size(), 2u);
    const double period = downwardCrossings[1] - downwardCrossings[0];
    const double asymptotic = (3.0 - 2.0 * std::log(2.0)) * mu + 3.0 * 2.33811 * std::cbrt(1.0 / mu);
    EXPECT_NEAR(period, asymptotic, 0.5);
    EXPECT_LT(solution.steps, 10000);  // an explicit method would need millions
    std::printf("van der Pol mu = 1000 to t = 3000 with BDF: %ld steps, period %.3f (asymptotic %.3f)\n",
                solution.steps, period, asymptotic);
}

TEST(Ode, HarmonicOscillatorConservesEnergy)
{
    const double omega = 2.0;
    const auto rhs = [&](double, const VectorXd& y, VectorXd& dydt) {
        dydt(0) = y(1);
        dydt(1) = -omega * omega * y(0);
    };
    OdeOptions options;
    options.method = OdeOptions::Method::Adams;
    options.relativeTolerance = 1e-11;
    options.absoluteTolerance = 1e-13;
    const double tenPeriods = 10.0 * 2.0 * std::numbers::pi / omega;
    const auto times = verstak::linspace(0.0, tenPeriods, 200);
    const auto solution = verstak::integrate(rhs, 0.0, state({1.0, 0.0}), times, options);
    const double energy0 = 0.5 * omega * omega;
    for (std::size_t k = 0; k < times.size(); ++k) {
        const VectorXd& y = solution.y[k];
        const double energy = 0.5 * (y(1) * y(1) + omega * omega * y(0) * y(0));
        EXPECT_NEAR(energy, energy0, 1e-8 * energy0) << "t = " << times[k];
        EXPECT_NEAR(y(0), std::cos(omega * times[k]), 1e-8);
    }
    EXPECT_NEAR(solution.y.back()(0), 1.0, 1e-8);  // back where it started after ten periods
}

TEST(Ode, ExceptionFromRightHandSidePropagatesWithItsType)
{
    int callsAfterThrow = 0;
    bool thrown = false;
    const auto rhs = [&](double t, const VectorXd& y, VectorXd& dydt) {
        if (thrown)
            ++callsAfterThrow;
        if (t > 0.5) {
            thrown = true;
            throw RhsFailure("plant.f[0]: log of a negative number at t > 0.5");
        }
        dydt = -y;
    };
    try {
        verstak::integrate(rhs, 0.0, state({1.0}), verstak::linspace(0.0, 1.0, 10));
        ADD_FAILURE() << "expected the right-hand side's exception";
    } catch (const RhsFailure& error) {
        EXPECT_STREQ(error.what(), "plant.f[0]: log of a negative number at t > 0.5");
    }
    EXPECT_EQ(callsAfterThrow, 0);  // CVODE stopped at the first failure

    // A right-hand side that returns the wrong number of derivatives.
    const auto wrongSize = [](double, const VectorXd&, VectorXd& dydt) { dydt = VectorXd::Zero(3); };
    try {
        verstak::integrate(wrongSize, 0.0, state({1.0, 2.0}), {1.0});
        ADD_FAILURE() << "expected NumericError";
    } catch (const verstak::NumericError& error) {
        EXPECT_NE(std::string(error.what()).find("returned 3 derivatives for a state of size 2"), std::string::npos)
            << error.what();
    }
}

TEST(Ode, CancellationThroughProgressUnwinds)
{
    // Cancel from the progress callback after the third output time.
    verstak::Progress* self = nullptr;
    std::vector<double> fractions;
    verstak::Progress progress([&](double fraction, const std::string&) {
        fractions.push_back(fraction);
        if (fractions.size() == 3)
            self->cancel();
    });
    self = &progress;
    long evaluationsAfterCancel = 0;
    const auto rhs = [&](double, const VectorXd& y, VectorXd& dydt) {
        if (progress.cancelled())
            ++evaluationsAfterCancel;
        dydt = -y;
    };
    EXPECT_THROW(verstak::integrate(rhs, 0.0, state({1.0}), verstak::linspace(0.0, 10.0, 10), {}, &progress),
                 verstak::Cancelled);
    ASSERT_EQ(fractions.size(), 3u);
    EXPECT_DOUBLE_EQ(fractions[1], 0.1);  // fraction of the time span at t = 1 of [0, 10]
    EXPECT_EQ(evaluationsAfterCancel, 0);  // the right-hand side is not even called again

    // Cancel in the middle of one long interval (as the GUI's Stop button would).
    verstak::Progress midway;
    long evaluations = 0;
    const auto slow = [&](double t, const VectorXd& y, VectorXd& dydt) {
        if (++evaluations == 100)
            midway.cancel();
        dydt(0) = y(1);
        dydt(1) = -std::sin(30.0 * t) * y(0);
    };
    EXPECT_THROW(verstak::integrate(slow, 0.0, state({1.0, 0.0}), {1000.0}, {}, &midway), verstak::Cancelled);
    EXPECT_EQ(evaluations, 100);
}

TEST(Ode, ProgressIsReportedPerOutputTime)
{
    std::vector<double> fractions;
    verstak::Progress progress([&](double fraction, const std::string&) { fractions.push_back(fraction); });
    const auto times = verstak::linspace(1.0, 3.0, 8);
    verstak::integrate([](double, const VectorXd& y, VectorXd& dydt) { dydt = y; }, 1.0, state({1.0}), times, {},
                       &progress);
    ASSERT_EQ(fractions.size(), times.size());
    for (std::size_t k = 0; k < times.size(); ++k)
        EXPECT_NEAR(fractions[k], (times[k] - 1.0) / 2.0, 1e-15);
    EXPECT_EQ(progress.fraction(), 1.0);
}

TEST(Ode, BlowUpIsReportedWithTheTimeReached)
{
    // y' = y², y(0) = 1 has the solution 1/(1 − t): it leaves every bound at t = 1.
    const auto rhs = [](double, const VectorXd& y, VectorXd& dydt) { dydt = y.cwiseProduct(y); };
    try {
        verstak::integrate(rhs, 0.0, state({1.0}), {2.0});
        ADD_FAILURE() << "expected NumericError";
    } catch (const verstak::NumericError& error) {
        const std::string message = error.what();
        const std::string marker = "failed at t = ";
        const std::size_t at = message.find(marker);
        ASSERT_NE(at, std::string::npos) << message;
        const double reached = std::stod(message.substr(at + marker.size()));
        EXPECT_GT(reached, 0.99) << message;
        EXPECT_LE(reached, 1.0) << message;
    }
}

TEST(Ode, BadArgumentsAreReported)
{
    const auto rhs = [](double, const VectorXd& y, VectorXd& dydt) { dydt = -y; };
    EXPECT_THROW(verstak::integrate(rhs, 0.0, state({1.0}), {1.0, 0.5}), verstak::NumericError);
    EXPECT_THROW(verstak::integrate(rhs, 1.0, state({1.0}), {0.5}), verstak::NumericError);
    EXPECT_THROW(verstak::integrate(rhs, 0.0, VectorXd(), {1.0}), verstak::NumericError);
    OdeOptions options;
    options.maxSteps = 0;
    EXPECT_THROW(verstak::integrate(rhs, 0.0, state({1.0}), {1.0}, options), verstak::NumericError);
    EXPECT_TRUE(verstak::integrate(rhs, 0.0, state({1.0}), {}).t.empty());
}

TEST(Ode, MaxStepLimitsTheStepSize)
{
    // Without a limit the decay is done in a few dozen steps; with h ≤ 0.01 on [0, 10]
    // at least 1000 steps are needed.
    const auto rhs = [](double, const VectorXd& y, VectorXd& dydt) { dydt = -y; };
    OdeOptions options;
    options.relativeTolerance = 1e-6;
    options.absoluteTolerance = 1e-9;
    const long free = verstak::integrate(rhs, 0.0, state({1.0}), {10.0}, options).steps;
    options.maxStep = 0.01;
    const long limited = verstak::integrate(rhs, 0.0, state({1.0}), {10.0}, options).steps;
    EXPECT_LT(free, 500);
    EXPECT_GE(limited, 1000);
}

TEST(Linspace, EndpointsAndSpacing)
{
    const auto times = verstak::linspace(-1.0, 3.0, 8);
    ASSERT_EQ(times.size(), 9u);
    EXPECT_EQ(times.front(), -1.0);
    EXPECT_EQ(times.back(), 3.0);
    for (std::size_t k = 0; k < times.size(); ++k)
        EXPECT_NEAR(times[k], -1.0 + 0.5 * static_cast<double>(k), 1e-15);
    EXPECT_EQ(verstak::linspace(0.7, 2.0, 0), std::vector<double>{0.7});
    const auto tenth = verstak::linspace(0.0, 0.3, 3);
    EXPECT_EQ(tenth.back(), 0.3);  // not 0.30000000000000004
}
