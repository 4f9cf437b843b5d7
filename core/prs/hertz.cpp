#include "prs/hertz.h"

#include "common/error.h"
#include "common/output.h"

#include <boost/math/special_functions/ellint_d.hpp>
#include <boost/math/tools/roots.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace verstak::prs {

namespace {

constexpr double kPi = std::numbers::pi;

struct Integrals
{
    double K, E, D;
};

Integrals integrals(double e)
{
    return {std::comp_ellint_1(e), std::comp_ellint_2(e), boost::math::ellint_d(e)};
}

/// B/A as a function of the eccentricity; 1 at e = 0, increasing to ∞ as e → 1.
double curvatureRatio(double e)
{
    const Integrals i = integrals(e);
    return (i.K - i.D) / ((1.0 - e * e) * i.D);
}

} // namespace

std::pair<double, double> relativeCurvature(double k1, double k1p, double k2, double k2p, double angle)
{
    const double sum = 0.5 * (k1 + k1p + k2 + k2p);
    const double d1 = k1 - k1p, d2 = k2 - k2p;
    const double difference = 0.5 * std::sqrt(std::max(0.0, d1 * d1 + d2 * d2 + 2.0 * d1 * d2 * std::cos(2.0 * angle)));
    return {0.5 * (sum - difference), 0.5 * (sum + difference)};
}

double HertzCoefficients::stiffness() const
{
    return std::pow(approach1, -1.5);
}

HertzCoefficients hertzCoefficients(double A, double B, double reducedModulus)
{
    if (!(A > 0.0) || !(B >= A) || !std::isfinite(B) || !(reducedModulus > 0.0))
        throw NumericError("Hertz point contact needs positive relative curvatures (A = " + formatNumber(A) +
                           ", B = " + formatNumber(B) + " 1/mm): the surfaces make a line or conformal contact here");
    HertzCoefficients c;
    c.A = A;
    c.B = B;
    c.reducedModulus = reducedModulus;
    const double target = B / A;
    if (target - 1.0 > 1e-14)
    {
        // The ratio grows without bound as e → 1; bracket the root from below 1.
        double hi = 0.5;
        while (curvatureRatio(hi) < target && hi < 1.0 - 1e-15)
            hi = 1.0 - 0.5 * (1.0 - hi);
        if (curvatureRatio(hi) < target)
            throw NumericError("Hertz contact: curvature ratio B/A = " + formatNumber(target) + " is too elongated");
        std::uintmax_t iterations = 200;
        const auto [lo, up] = boost::math::tools::toms748_solve([target](double e) { return curvatureRatio(e) - target; },
                                                                0.0, hi, boost::math::tools::eps_tolerance<double>(52),
                                                                iterations);
        c.eccentricity = 0.5 * (lo + up);
    }
    const Integrals i = integrals(c.eccentricity);
    c.K = i.K;
    c.E = i.E;
    c.D = i.D;
    c.ratio = std::sqrt(1.0 - c.eccentricity * c.eccentricity);
    c.a1 = std::cbrt(3.0 * c.D / (2.0 * kPi * A * reducedModulus));
    c.b1 = c.ratio * c.a1;
    c.p01 = 3.0 / (2.0 * kPi * c.a1 * c.b1);
    c.approach1 = A * c.a1 * c.a1 * c.K / c.D;
    return c;
}

HertzContact hertzForForce(const HertzCoefficients& c, double force)
{
    HertzContact h;
    if (!(force > 0.0))
        return h;
    const double s = std::cbrt(force);
    h.force = force;
    h.a = c.a1 * s;
    h.b = c.b1 * s;
    h.p0 = c.p01 * s;
    h.approach = c.approach1 * s * s;
    return h;
}

HertzContact hertzForApproach(const HertzCoefficients& c, double approach)
{
    if (!(approach > 0.0))
        return {};
    return hertzForForce(c, std::pow(approach / c.approach1, 1.5));
}

} // namespace verstak::prs
