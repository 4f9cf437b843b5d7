#include "column/thermo.h"

#include "common/error.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace verstak::column {
namespace {

// IAPWS-IF97 region 4 coefficients n1..n10 (R7-97(2012), Table 34).
constexpr double kIf97[10] = {0.11670521452767e4,  -0.72421316598313e6, -0.17073846940092e2, 0.12020824702470e5,
                              -0.32325550322333e7, 0.14915108613530e2,  -0.48232657361591e4, 0.40511340542057e6,
                              -0.23855557567849,   0.65017534844798e3};

/// ChemSep v8.00 (DWSIM chemsep1.xml) — see resources/ethanolamines/correlations_chemsep.csv.
ComponentSpec amine(const char* name, double molarMass, double tb, double tc, int psatEq,
                    std::array<double, 5> psat, std::array<double, 5> hvap)
{
    ComponentSpec c;
    c.name = name;
    c.molarMass = molarMass;
    c.normalBoilingPoint = tb;
    c.criticalT = tc;
    c.vapourPressureEq = psatEq;
    c.vapourPressure = psat;
    c.heatOfVaporisation = hvap;
    c.fromDatabank = true;
    return c;
}

const std::vector<ComponentSpec>& databank()
{
    static const std::vector<ComponentSpec> amines = {
        amine("MEA", 61.08308, 444.15, 671.4, 10, {23.09274, 4319.625, -69.95024, 0.0, 0.0},
              {101203100.0, 1.976961, -4.399887, 4.906054, -1.945886}),
        amine("DEA", 105.1356, 542.0, 736.6, 10, {23.735, 5441.7, -95.519, 0.0, 0.0},
              {79013400.0, -1.865152, 6.820965, -7.963053, 3.251551}),
        amine("TEA", 149.1882, 613.0, 787.0, 101, {283.76, -24672.0, -37.048, 1.5689e-05, 2.0},
              {135487500.0, 0.343894, 0.961738, -1.466285, 0.442687}),
    };
    return amines;
}

double logVapourPressure(const ComponentSpec& a, double T)
{
    const auto& p = a.vapourPressure;
    if (a.vapourPressureEq == 10)
        return p[0] - p[1] / (T + p[2]);
    return p[0] + p[1] / T + p[2] * std::log(T) + p[3] * std::pow(T, p[4]);
}

} // namespace

std::optional<ComponentSpec> databankComponent(const std::string& name)
{
    for (const ComponentSpec& c : databank())
        if (c.name == name)
            return c;
    return std::nullopt;
}

std::vector<std::string> databankNames()
{
    std::vector<std::string> names;
    for (const ComponentSpec& c : databank())
        names.push_back(c.name);
    return names;
}

double vapourPressure(const ComponentSpec& c, double T) { return std::exp(logVapourPressure(c, T)); }

double vapourPressureLogSlope(const ComponentSpec& a, double T)
{
    const auto& p = a.vapourPressure;
    if (a.vapourPressureEq == 10)
        return p[1] / ((T + p[2]) * (T + p[2]));
    return -p[1] / (T * T) + p[2] / T + p[3] * p[4] * std::pow(T, p[4] - 1.0);
}

double heatOfVaporisation(const ComponentSpec& a, double T)
{
    const auto& h = a.heatOfVaporisation;
    const double tr = std::min(T / a.criticalT, 0.999);
    return h[0] * std::pow(1.0 - tr, h[1] + tr * (h[2] + tr * (h[3] + tr * h[4])));
}

double saturationTemperature(const ComponentSpec& c, double P)
{
    if (!(P > 0.0))
        throw NumericError("saturation temperature: pressure must be positive");
    double T = (c.normalBoilingPoint > 0.0 ? c.normalBoilingPoint : 400.0) * 0.8;
    const double target = std::log(P);
    for (int it = 0; it < 100; ++it) {
        const double f = logVapourPressure(c, T) - target;
        const double step = f / vapourPressureLogSlope(c, T);
        T -= std::clamp(step, -50.0, 50.0);
        if (std::abs(step) < 1e-10 * T)
            return T;
    }
    throw NumericError("saturation temperature of " + c.name + " did not converge");
}

double steamSaturationTemperature(double p_MPa)
{
    const double* n = kIf97;
    const double beta = std::pow(p_MPa, 0.25);                 // eq. 29b with p* = 1 MPa
    const double e = beta * beta + n[2] * beta + n[5];
    const double f = n[0] * beta * beta + n[3] * beta + n[6];
    const double g = n[1] * beta * beta + n[4] * beta + n[7];
    const double d = 2.0 * g / (-f - std::sqrt(f * f - 4.0 * e * g));
    return (n[9] + d - std::sqrt((n[9] + d) * (n[9] + d) - 4.0 * (n[8] + n[9] * d))) / 2.0; // eq. 31
}

double steamSaturationPressure(double T)
{
    const double* n = kIf97;
    const double theta = T + n[8] / (T - n[9]);                // eq. 29a with T* = 1 K
    const double a = theta * theta + n[0] * theta + n[1];
    const double b = n[2] * theta * theta + n[3] * theta + n[4];
    const double c = n[5] * theta * theta + n[6] * theta + n[7];
    const double r = 2.0 * c / (-b + std::sqrt(b * b - 4.0 * a * c));
    return r * r * r * r;                                       // eq. 30, MPa
}

double steamLatentHeat(double T)
{
    constexpr double tc = 647.096;       // IAPWS critical temperature
    constexpr double tb = 373.124;       // IF97 saturation temperature at 0.101325 MPa
    constexpr double hb = 2256.4e3;      // J/kg at the normal boiling point (IAPWS-95)
    const double ratio = std::max(tc - T, 0.0) / (tc - tb);
    return hb * std::pow(ratio, 0.38);
}

} // namespace verstak::column
