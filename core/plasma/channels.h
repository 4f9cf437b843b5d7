// The temperature and optical channels of the article, for imported series:
//  * temperature (thermocouple in the holder, 1 Hz): heating rate V_heat and T_max;
//  * plasma-cloud diameters per video frame (25 Hz): pulsation amplitudes |d_i − d_(i−1)|,
//    pulsations accumulated over each second, distribution fits with goodness of fit,
//    the accumulated range R_pl = q0.95 − q0.05 and the mode of the diameter M_d;
//  * the regression of the surface layer's density increment Δρ_Σ on V_heat and T_max.
#pragma once

#include <string>
#include <vector>

namespace verstak::plasma {

struct Heating
{
    double t0_c = 0.0;     ///< first temperature
    double tmax_c = 0.0;   ///< T_max
    double rate_c_s = 0.0; ///< V_heat: least-squares slope between 10 % and 90 % of the rise
    double from_s = 0.0, to_s = 0.0; ///< the interval the slope is fitted on
};
/// Throws std::invalid_argument for fewer than 3 points, unequal lengths, times that do not
/// increase, or a series that does not rise.
Heating heatingRate(const std::vector<double>& t_s, const std::vector<double>& temperature_c);

/// Sample quantile, linear between order statistics (type 7, as R's default and NumPy's).
double quantile(std::vector<double> values, double p);

/// A fitted distribution law and its goodness of fit.
struct DistributionFit
{
    std::string law;       ///< "normal", "lognormal", "gamma", "weibull"
    double a = 0, b = 0;   ///< normal: mean, sd; lognormal: μ, σ of log; gamma: shape, scale; weibull: shape, scale
    double logLikelihood = 0;
    double aic = 0;
    double ks = 0;         ///< Kolmogorov–Smirnov statistic
    double pValue = 0;     ///< asymptotic (parameters estimated: indicative)
    double mode = 0;       ///< the fitted law's most probable value
    double cdf(double x) const;
    double pdf(double x) const;
};
/// Maximum-likelihood fits of the four laws (positive laws only for positive data),
/// best AIC first.
std::vector<DistributionFit> fitDistributions(const std::vector<double>& values);

/// Kolmogorov–Smirnov statistic of `values` against `fit`.
double ksStatistic(std::vector<double> values, const DistributionFit& fit);

/// Most probable value: the maximum of a Gaussian kernel density (Silverman's bandwidth).
double kdeMode(const std::vector<double>& values);

struct Pulsations
{
    std::vector<double> amplitudes;   ///< |d_i − d_(i−1)|
    std::vector<double> accumulated;  ///< per whole second: sum of frames_per_s amplitudes
    double q05 = 0, q95 = 0, range = 0; ///< R_pl = q95 − q05 of the accumulated pulsations
    double diameterMode = 0;          ///< M_d
    std::vector<DistributionFit> accumulatedFits, diameterFits;
};
/// Throws std::invalid_argument when there is not one second of amplitudes.
Pulsations pulsationStatistics(const std::vector<double>& diameters, int framesPerSecond = 25);

struct Regression
{
    std::vector<double> coefficients; ///< intercept, then one per regressor
    std::vector<double> standardErrors;
    double r2 = 0;
    double residualSd = 0;
};
/// Least squares y = b0 + Σ b_j x_j (x given by column); needs more points than coefficients.
Regression linearRegression(const std::vector<std::vector<double>>& regressors, const std::vector<double>& y);

} // namespace verstak::plasma
