// Temperature and optical channels: heating rate and T_max, pulsation amplitudes and their
// per-second sums, quantiles, R_pl, the mode, the distribution fits and the Δρ regression,
// each against a direct computation or a closed form.
#include "plasma/channels.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace verstak::plasma;

TEST(PlasmaChannels, HeatingRateAndMaximumTemperature)
{
    // 20 °C, then 2.5 °C/s for 40 s, then a plateau at 120 °C; 0.1 °C resolution as the ADAM-4018.
    std::vector<double> t, T;
    for (int i = 0; i <= 80; ++i) {
        t.push_back(i);
        const double v = i < 10 ? 20.0 : std::min(120.0, 20.0 + 2.5 * (i - 10));
        T.push_back(std::round(v * 10) / 10);
    }
    const Heating h = heatingRate(t, T);
    EXPECT_DOUBLE_EQ(h.tmax_c, 120.0);
    EXPECT_DOUBLE_EQ(h.t0_c, 20.0);
    EXPECT_NEAR(h.rate_c_s, 2.5, 1e-9);
    EXPECT_THROW(heatingRate({0, 1, 1}, {1, 2, 3}), std::invalid_argument);
    EXPECT_THROW(heatingRate({0, 1, 2}, {3, 2, 1}), std::invalid_argument);
}

TEST(PlasmaChannels, PulsationsOfAHandMadeDiameterSeries)
{
    // Two seconds at 2 frames per second plus one frame: d = 10, 12, 11, 14, 14.
    const std::vector<double> d = {10, 12, 11, 14, 14};
    const Pulsations p = pulsationStatistics(d, 2);
    EXPECT_EQ(p.amplitudes, (std::vector<double>{2, 1, 3, 0}));
    EXPECT_EQ(p.accumulated, (std::vector<double>{3, 3}));
    EXPECT_DOUBLE_EQ(p.range, 0.0);
    // Quantiles (type 7) by hand: sorted 1, 2, 3, 4, 10; p = 0.95 → h = 3.8 → 4 + 0.8·6.
    EXPECT_DOUBLE_EQ(quantile({3, 10, 1, 4, 2}, 0.95), 8.8);
    EXPECT_DOUBLE_EQ(quantile({3, 10, 1, 4, 2}, 0.05), 1.2);
    EXPECT_DOUBLE_EQ(quantile({3, 10, 1, 4, 2}, 0.5), 3.0);
}

TEST(PlasmaChannels, ModeOfTheDiameterIsItsMostProbableValue)
{
    // Most frames near 30 mm, a tail of larger ones: the mode is at the cluster, not the mean.
    std::mt19937 rng(9);
    std::normal_distribution<double> main(30.0, 0.8), tail(38.0, 2.0);
    std::vector<double> d;
    for (int i = 0; i < 800; ++i)
        d.push_back(main(rng));
    for (int i = 0; i < 200; ++i)
        d.push_back(tail(rng));
    EXPECT_NEAR(kdeMode(d), 30.0, 0.3);
}

TEST(PlasmaChannels, FitsAgainstClosedFormsAndAKnownSample)
{
    std::mt19937 rng(4);
    std::gamma_distribution<double> g(3.0, 2.0);
    std::vector<double> v;
    for (int i = 0; i < 4000; ++i)
        v.push_back(g(rng));
    const std::vector<DistributionFit> fits = fitDistributions(v);
    ASSERT_EQ(fits.size(), 4u);
    EXPECT_EQ(fits.front().law, "gamma"); // best AIC
    EXPECT_NEAR(fits.front().a, 3.0, 0.15);
    EXPECT_NEAR(fits.front().b, 2.0, 0.1);
    EXPECT_GT(fits.front().pValue, 0.01);
    // Normal MLE = sample mean and population SD; lognormal = those of log x.
    double m = 0, s = 0, lm = 0, ls = 0;
    for (double x : v) {
        m += x / v.size();
        lm += std::log(x) / v.size();
    }
    for (double x : v) {
        s += (x - m) * (x - m) / v.size();
        ls += (std::log(x) - lm) * (std::log(x) - lm) / v.size();
    }
    for (const DistributionFit& f : fits) {
        if (f.law == "normal") {
            EXPECT_NEAR(f.a, m, 1e-12);
            EXPECT_NEAR(f.b, std::sqrt(s), 1e-12);
        }
        if (f.law == "lognormal") {
            EXPECT_NEAR(f.a, lm, 1e-12);
            EXPECT_NEAR(f.b, std::sqrt(ls), 1e-12);
        }
        // The KS statistic equals a direct evaluation on the sorted sample.
        std::vector<double> sorted = v;
        std::sort(sorted.begin(), sorted.end());
        double d = 0;
        for (std::size_t i = 0; i < sorted.size(); ++i)
            d = std::max({d, std::abs(double(i + 1) / sorted.size() - f.cdf(sorted[i])), std::abs(f.cdf(sorted[i]) - double(i) / sorted.size())});
        EXPECT_NEAR(f.ks, d, 1e-12) << f.law;
    }
    // Gamma mode (k − 1)·θ.
    EXPECT_NEAR(fits.front().mode, (fits.front().a - 1) * fits.front().b, 1e-12);
}

TEST(PlasmaChannels, RegressionOfTheDensityIncrementOnHeating)
{
    // Exact plane Δρ = 5 − 0.8 V − 0.01 T: recovered to rounding, R² = 1.
    const std::vector<double> V = {1.0, 1.5, 2.0, 2.5, 3.0, 1.2};
    const std::vector<double> T = {300, 320, 310, 360, 400, 280};
    std::vector<double> y;
    for (std::size_t i = 0; i < V.size(); ++i)
        y.push_back(5.0 - 0.8 * V[i] - 0.01 * T[i]);
    const Regression r = linearRegression({V, T}, y);
    EXPECT_NEAR(r.coefficients[0], 5.0, 1e-9);
    EXPECT_NEAR(r.coefficients[1], -0.8, 1e-9);
    EXPECT_NEAR(r.coefficients[2], -0.01, 1e-11);
    EXPECT_NEAR(r.r2, 1.0, 1e-12);
    EXPECT_THROW(linearRegression({V, V}, y), std::invalid_argument);
    EXPECT_THROW(linearRegression({{1, 2}}, {1, 2}), std::invalid_argument);
}
