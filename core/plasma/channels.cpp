#include "plasma/channels.h"

#include <Eigen/Dense>
#include <boost/math/special_functions/digamma.hpp>
#include <boost/math/special_functions/gamma.hpp>
#include <boost/math/special_functions/trigamma.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace verstak::plasma {
namespace {
constexpr double kPi = 3.14159265358979323846;

double mean(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / double(v.size()); }

/// Kolmogorov's asymptotic tail probability Q(λ) = 2 Σ (−1)^(k−1) exp(−2 k² λ²).
double kolmogorovQ(double lambda)
{
    if (lambda < 0.2)
        return 1.0;
    double sum = 0, sign = 1;
    for (int k = 1; k <= 100; ++k) {
        const double term = sign * std::exp(-2.0 * k * k * lambda * lambda);
        sum += term;
        if (std::abs(term) < 1e-12)
            break;
        sign = -sign;
    }
    return std::clamp(2.0 * sum, 0.0, 1.0);
}

double logPdf(const DistributionFit& f, double x)
{
    if (f.law == "normal")
        return -0.5 * std::log(2 * kPi) - std::log(f.b) - 0.5 * std::pow((x - f.a) / f.b, 2);
    if (f.law == "lognormal")
        return -0.5 * std::log(2 * kPi) - std::log(f.b) - std::log(x) - 0.5 * std::pow((std::log(x) - f.a) / f.b, 2);
    if (f.law == "gamma")
        return (f.a - 1) * std::log(x) - x / f.b - std::lgamma(f.a) - f.a * std::log(f.b);
    // weibull
    return std::log(f.a / f.b) + (f.a - 1) * std::log(x / f.b) - std::pow(x / f.b, f.a);
}

DistributionFit law(const char* name, double a, double b)
{
    DistributionFit f;
    f.law = name;
    f.a = a;
    f.b = b;
    return f;
}

void finish(DistributionFit& f, const std::vector<double>& v)
{
    f.logLikelihood = 0;
    for (double x : v)
        f.logLikelihood += logPdf(f, x);
    f.aic = 4.0 - 2.0 * f.logLikelihood;
    f.ks = ksStatistic(v, f);
    const double n = double(v.size());
    f.pValue = kolmogorovQ((std::sqrt(n) + 0.12 + 0.11 / std::sqrt(n)) * f.ks);
}

} // namespace

Heating heatingRate(const std::vector<double>& t, const std::vector<double>& T)
{
    if (t.size() != T.size() || t.size() < 3)
        throw std::invalid_argument("temperature: expected equal-length time and temperature series of at least 3 points");
    for (std::size_t i = 1; i < t.size(); ++i)
        if (!(t[i] > t[i - 1]))
            throw std::invalid_argument("temperature: times must increase (point " + std::to_string(i) + ")");
    Heating h;
    h.t0_c = T.front();
    const std::size_t imax = std::size_t(std::max_element(T.begin(), T.end()) - T.begin());
    h.tmax_c = T[imax];
    const double rise = h.tmax_c - h.t0_c;
    if (!(rise > 0))
        throw std::invalid_argument("temperature: the series does not rise");
    std::size_t from = 0, to = imax;
    while (from < imax && T[from] < h.t0_c + 0.1 * rise)
        ++from;
    while (to > from && T[to] > h.t0_c + 0.9 * rise)
        --to;
    if (to <= from + 1) {
        from = 0;
        to = imax;
    }
    // Least-squares slope over [from, to].
    double st = 0, sT = 0, n = 0;
    for (std::size_t i = from; i <= to; ++i) {
        st += t[i];
        sT += T[i];
        ++n;
    }
    const double mt = st / n, mT = sT / n;
    double num = 0, den = 0;
    for (std::size_t i = from; i <= to; ++i) {
        num += (t[i] - mt) * (T[i] - mT);
        den += (t[i] - mt) * (t[i] - mt);
    }
    h.rate_c_s = num / den;
    h.from_s = t[from];
    h.to_s = t[to];
    return h;
}

double quantile(std::vector<double> v, double p)
{
    if (v.empty())
        throw std::invalid_argument("quantile of an empty series");
    std::sort(v.begin(), v.end());
    const double h = (double(v.size()) - 1.0) * p;
    const std::size_t lo = std::size_t(std::floor(h));
    const std::size_t hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (h - double(lo)) * (v[hi] - v[lo]);
}

double DistributionFit::cdf(double x) const
{
    if (law == "normal")
        return 0.5 * std::erfc(-(x - a) / (b * std::sqrt(2.0)));
    if (x <= 0)
        return 0.0;
    if (law == "lognormal")
        return 0.5 * std::erfc(-(std::log(x) - a) / (b * std::sqrt(2.0)));
    if (law == "gamma")
        return boost::math::gamma_p(a, x / b);
    return 1.0 - std::exp(-std::pow(x / b, a));
}

double DistributionFit::pdf(double x) const
{
    if (law != "normal" && x <= 0)
        return 0.0;
    return std::exp(logPdf(*this, x));
}

double ksStatistic(std::vector<double> v, const DistributionFit& fit)
{
    std::sort(v.begin(), v.end());
    const double n = double(v.size());
    double d = 0;
    for (std::size_t i = 0; i < v.size(); ++i) {
        const double F = fit.cdf(v[i]);
        d = std::max({d, double(i + 1) / n - F, F - double(i) / n});
    }
    return d;
}

std::vector<DistributionFit> fitDistributions(const std::vector<double>& v)
{
    if (v.size() < 3)
        throw std::invalid_argument("a distribution fit needs at least 3 values");
    std::vector<DistributionFit> fits;
    const double m = mean(v);
    double var = 0;
    for (double x : v)
        var += (x - m) * (x - m) / double(v.size());
    if (var <= 0)
        throw std::invalid_argument("a distribution fit needs values that differ");
    DistributionFit normal = law("normal", m, std::sqrt(var));
    normal.mode = m;
    finish(normal, v);
    fits.push_back(normal);
    if (*std::min_element(v.begin(), v.end()) > 0) {
        double lm = 0, lv = 0, logSum = 0;
        for (double x : v)
            lm += std::log(x) / double(v.size());
        for (double x : v) {
            lv += (std::log(x) - lm) * (std::log(x) - lm) / double(v.size());
            logSum += std::log(x);
        }
        DistributionFit lognormal = law("lognormal", lm, std::sqrt(lv));
        lognormal.mode = std::exp(lm - lv);
        finish(lognormal, v);
        fits.push_back(lognormal);
        // Gamma: Newton on the shape k for log k − ψ(k) = log m − mean(log x).
        const double s = std::log(m) - logSum / double(v.size());
        double k = (3 - s + std::sqrt((s - 3) * (s - 3) + 24 * s)) / (12 * s);
        for (int it = 0; it < 50; ++it) {
            const double g = std::log(k) - boost::math::digamma(k) - s;
            const double dg = 1.0 / k - boost::math::trigamma(k);
            const double next = k - g / dg;
            if (!(next > 0))
                break;
            if (std::abs(next - k) < 1e-12 * k) {
                k = next;
                break;
            }
            k = next;
        }
        DistributionFit gamma = law("gamma", k, m / k);
        gamma.mode = k >= 1 ? (k - 1) * m / k : 0.0;
        finish(gamma, v);
        fits.push_back(gamma);
        // Weibull: Newton on the shape c for Σx^c ln x / Σx^c − 1/c − mean(ln x) = 0.
        const double meanLog = logSum / double(v.size());
        double c = 1.2 / std::sqrt(lv);
        for (int it = 0; it < 100; ++it) {
            double s0 = 0, s1 = 0, s2 = 0;
            for (double x : v) {
                const double xc = std::pow(x, c), lx = std::log(x);
                s0 += xc;
                s1 += xc * lx;
                s2 += xc * lx * lx;
            }
            const double f = s1 / s0 - 1.0 / c - meanLog;
            const double df = (s2 * s0 - s1 * s1) / (s0 * s0) + 1.0 / (c * c);
            double next = c - f / df;
            if (!(next > 0))
                next = 0.5 * c;
            if (std::abs(next - c) < 1e-12 * c) {
                c = next;
                break;
            }
            c = next;
        }
        double s0 = 0;
        for (double x : v)
            s0 += std::pow(x, c);
        const double lambda = std::pow(s0 / double(v.size()), 1.0 / c);
        DistributionFit weibull = law("weibull", c, lambda);
        weibull.mode = c > 1 ? lambda * std::pow((c - 1) / c, 1.0 / c) : 0.0;
        finish(weibull, v);
        fits.push_back(weibull);
    }
    std::sort(fits.begin(), fits.end(), [](const DistributionFit& x, const DistributionFit& y) { return x.aic < y.aic; });
    return fits;
}

double kdeMode(const std::vector<double>& v)
{
    if (v.size() < 2)
        throw std::invalid_argument("the mode needs at least 2 values");
    const double m = mean(v);
    double var = 0;
    for (double x : v)
        var += (x - m) * (x - m) / double(v.size() - 1);
    const double iqr = quantile(v, 0.75) - quantile(v, 0.25);
    double h = 0.9 * std::min(std::sqrt(var), iqr / 1.34) * std::pow(double(v.size()), -0.2);
    if (!(h > 0))
        h = std::sqrt(var) > 0 ? 0.9 * std::sqrt(var) * std::pow(double(v.size()), -0.2) : 1.0;
    const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    auto density = [&](double x) {
        double s = 0;
        for (double y : v)
            s += std::exp(-0.5 * (x - y) * (x - y) / (h * h));
        return s;
    };
    // Grid search, then golden-section refinement around the best cell.
    const int steps = 1000;
    double best = *lo, bestD = -1;
    const double dx = (*hi - *lo) / steps;
    for (int i = 0; i <= steps; ++i) {
        const double x = *lo + dx * i;
        const double d = density(x);
        if (d > bestD) {
            bestD = d;
            best = x;
        }
    }
    double a = best - dx, b = best + dx;
    const double g = 0.5 * (std::sqrt(5.0) - 1);
    for (int it = 0; it < 60 && dx > 0; ++it) {
        const double c = b - g * (b - a), d = a + g * (b - a);
        if (density(c) > density(d))
            b = d;
        else
            a = c;
    }
    return dx > 0 ? 0.5 * (a + b) : best;
}

Pulsations pulsationStatistics(const std::vector<double>& d, int fps)
{
    if (fps < 1)
        throw std::invalid_argument("frames per second must be at least 1");
    Pulsations p;
    for (std::size_t i = 1; i < d.size(); ++i)
        p.amplitudes.push_back(std::abs(d[i] - d[i - 1]));
    if (p.amplitudes.size() < std::size_t(fps))
        throw std::invalid_argument("diameters: expected at least one second of frames (" + std::to_string(fps + 1) + ")");
    for (std::size_t s = 0; s + std::size_t(fps) <= p.amplitudes.size(); s += std::size_t(fps))
        p.accumulated.push_back(std::accumulate(p.amplitudes.begin() + std::ptrdiff_t(s), p.amplitudes.begin() + std::ptrdiff_t(s + std::size_t(fps)), 0.0));
    p.q05 = quantile(p.accumulated, 0.05);
    p.q95 = quantile(p.accumulated, 0.95);
    p.range = p.q95 - p.q05;
    p.diameterMode = kdeMode(d);
    if (p.accumulated.size() >= 3)
        try {
            p.accumulatedFits = fitDistributions(p.accumulated);
        } catch (const std::invalid_argument&) {
        }
    try {
        p.diameterFits = fitDistributions(d);
    } catch (const std::invalid_argument&) {
    }
    return p;
}

Regression linearRegression(const std::vector<std::vector<double>>& xs, const std::vector<double>& y)
{
    const std::size_t n = y.size(), k = xs.size() + 1;
    if (n <= k)
        throw std::invalid_argument("regression: " + std::to_string(n) + " points for " + std::to_string(k) + " coefficients");
    Eigen::MatrixXd X(n, k);
    Eigen::VectorXd Y(n);
    for (std::size_t i = 0; i < n; ++i) {
        X(Eigen::Index(i), 0) = 1.0;
        for (std::size_t j = 0; j + 1 < k; ++j) {
            if (xs[j].size() != n)
                throw std::invalid_argument("regression: regressor " + std::to_string(j + 1) + " has " + std::to_string(xs[j].size()) +
                                            " values for " + std::to_string(n) + " points");
            X(Eigen::Index(i), Eigen::Index(j + 1)) = xs[j][i];
        }
        Y(Eigen::Index(i)) = y[i];
    }
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(X);
    if (qr.rank() < Eigen::Index(k))
        throw std::invalid_argument("regression: the regressors are collinear");
    const Eigen::VectorXd b = qr.solve(Y);
    const Eigen::VectorXd r = Y - X * b;
    const double sse = r.squaredNorm();
    const double mY = Y.mean();
    const double sst = (Y.array() - mY).square().sum();
    Regression out;
    out.r2 = sst > 0 ? 1.0 - sse / sst : 1.0;
    const double s2 = sse / double(n - k);
    out.residualSd = std::sqrt(s2);
    const Eigen::MatrixXd cov = s2 * (X.transpose() * X).inverse();
    for (std::size_t j = 0; j < k; ++j) {
        out.coefficients.push_back(b(Eigen::Index(j)));
        out.standardErrors.push_back(std::sqrt(cov(Eigen::Index(j), Eigen::Index(j))));
    }
    return out;
}

} // namespace verstak::plasma
