#include "column/thermo.h"

#include "common/error.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace verstak::column {
namespace {

// ChemSep v8.00 (DWSIM chemsep1.xml) — see resources/ethanolamines/correlations_chemsep.csv.
struct Amine
{
    const char* name;
    double molarMass;   // kg/kmol
    double tb;          // K
    double tc;          // K
    // Vapour pressure, Pa. eqno 10: exp(A − B/(T + C)); eqno 101: exp(A + B/T + C ln T + D T^E).
    int psatEq;
    double pA, pB, pC, pD, pE;
    // Heat of vaporisation, eqno 106, J/kmol: A (1 − Tr)^(B + C Tr + D Tr² + E Tr³).
    double hA, hB, hC, hD, hE;
};

constexpr Amine kAmines[kComponents] = {
    {"MEA", 61.08308, 444.15, 671.4, 10, 23.09274, 4319.625, -69.95024, 0.0, 0.0,
     101203100.0, 1.976961, -4.399887, 4.906054, -1.945886},
    {"DEA", 105.1356, 542.0, 736.6, 10, 23.735, 5441.7, -95.519, 0.0, 0.0,
     79013400.0, -1.865152, 6.820965, -7.963053, 3.251551},
    {"TEA", 149.1882, 613.0, 787.0, 101, 283.76, -24672.0, -37.048, 1.5689e-05, 2.0,
     135487500.0, 0.343894, 0.961738, -1.466285, 0.442687},
};

double logVapourPressure(const Amine& a, double T)
{
    if (a.psatEq == 10)
        return a.pA - a.pB / (T + a.pC);
    return a.pA + a.pB / T + a.pC * std::log(T) + a.pD * std::pow(T, a.pE);
}

double logVapourPressureSlope(const Amine& a, double T)
{
    if (a.psatEq == 10)
        return a.pB / ((T + a.pC) * (T + a.pC));
    return -a.pB / (T * T) + a.pC / T + a.pD * a.pE * std::pow(T, a.pE - 1.0);
}

// IAPWS-IF97 region 4 coefficients n1..n10 (R7-97(2012), Table 34).
constexpr double kIf97[10] = {0.11670521452767e4,  -0.72421316598313e6, -0.17073846940092e2, 0.12020824702470e5,
                              -0.32325550322333e7, 0.14915108613530e2,  -0.48232657361591e4, 0.40511340542057e6,
                              -0.23855557567849,   0.65017534844798e3};

} // namespace

double molarMass(int component) { return kAmines[component].molarMass; }
double normalBoilingPoint(int component) { return kAmines[component].tb; }
const char* componentName(int component) { return kAmines[component].name; }

double vapourPressure(int component, double T) { return std::exp(logVapourPressure(kAmines[component], T)); }

double vapourPressureLogSlope(int component, double T) { return logVapourPressureSlope(kAmines[component], T); }

double heatOfVaporisation(int component, double T)
{
    const Amine& a = kAmines[component];
    const double tr = std::min(T / a.tc, 0.999);
    return a.hA * std::pow(1.0 - tr, a.hB + tr * (a.hC + tr * (a.hD + tr * a.hE)));
}

double saturationTemperature(int component, double P)
{
    if (!(P > 0.0))
        throw NumericError("saturation temperature: pressure must be positive");
    double T = kAmines[component].tb * 0.8;
    const double target = std::log(P);
    for (int it = 0; it < 100; ++it) {
        const double f = logVapourPressure(kAmines[component], T) - target;
        const double step = f / logVapourPressureSlope(kAmines[component], T);
        T -= std::clamp(step, -50.0, 50.0);
        if (std::abs(step) < 1e-10 * T)
            return T;
    }
    throw NumericError(std::string("saturation temperature of ") + kAmines[component].name + " did not converge");
}

double bubbleTemperature(const Composition& x, double P, double guess)
{
    if (!(P > 0.0))
        throw NumericError("bubble point: pressure must be positive");
    double T = guess;
    if (!(T > 200.0 && T < 900.0)) {
        // Mole-fraction average of the pure boiling points at P: within ~20 K for these amines.
        T = 0.0;
        double sum = 0.0;
        for (int i = 0; i < kComponents; ++i) {
            const double xi = std::max(x[i], 0.0);
            T += xi * saturationTemperature(i, P);
            sum += xi;
        }
        T = sum > 0.0 ? T / sum : 450.0;
    }
    const double target = std::log(P);
    // Newton on ln Σ xᵢ Psatᵢ(T) − ln P: nearly linear in 1/T, converges in 2–4 steps.
    for (int it = 0; it < 60; ++it) {
        double sum = 0.0;
        double slope = 0.0;
        for (int i = 0; i < kComponents; ++i) {
            const double xi = std::max(x[i], 0.0);
            const double p = xi * std::exp(logVapourPressure(kAmines[i], T));
            sum += p;
            slope += p * logVapourPressureSlope(kAmines[i], T);
        }
        if (!(sum > 0.0))
            return std::numeric_limits<double>::quiet_NaN();  // no liquid: the caller's state is not physical
        const double f = std::log(sum) - target;
        const double step = f / (slope / sum);
        T -= std::clamp(step, -40.0, 40.0);
        if (std::abs(step) < 1e-9 * T)
            return T;
    }
    throw NumericError("bubble point did not converge at P = " + std::to_string(P) + " Pa");
}

Composition equilibriumVapour(const Composition& x, double T, double P)
{
    Composition y{};
    for (int i = 0; i < kComponents; ++i)
        y[static_cast<std::size_t>(i)] = x[static_cast<std::size_t>(i)] * vapourPressure(i, T) / P;
    return y;
}

double mixtureHeatOfVaporisation(const Composition& y, double T)
{
    double h = 0.0;
    for (int i = 0; i < kComponents; ++i)
        h += y[static_cast<std::size_t>(i)] * heatOfVaporisation(i, T);
    return h;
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
