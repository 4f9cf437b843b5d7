#include "column/mixture.h"

#include "common/error.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace verstak::column {

Mixture::Mixture(VleModel model, std::vector<ComponentSpec> components)
    : model_(model), components_(std::move(components))
{
}

bool Mixture::hasMolarMasses() const
{
    return std::all_of(components_.begin(), components_.end(), [](const ComponentSpec& c) { return c.molarMass > 0.0; });
}

int Mixture::index(const std::string& name) const
{
    for (std::size_t i = 0; i < components_.size(); ++i)
        if (components_[i].name == name)
            return static_cast<int>(i);
    return -1;
}

double Mixture::bubbleTemperature(const double* x, double P, double guess) const
{
    if (!(P > 0.0))
        throw NumericError("bubble point: pressure must be positive");
    const int n = size();
    double T = guess;
    if (!(T > 150.0 && T < 1200.0)) {
        // Mole-fraction average of the pure boiling points at P: within ~20 K for the amines.
        T = 0.0;
        double sum = 0.0;
        for (int i = 0; i < n; ++i) {
            const double xi = std::max(x[i], 0.0);
            T += xi * saturationTemperature(components_[static_cast<std::size_t>(i)], P);
            sum += xi;
        }
        T = sum > 0.0 ? T / sum : 450.0;
    }
    const double target = std::log(P);
    // Newton on ln Σ xᵢ Psatᵢ(T) − ln P: nearly linear in 1/T, converges in 2–4 steps.
    for (int it = 0; it < 60; ++it) {
        double sum = 0.0;
        double slope = 0.0;
        for (int i = 0; i < n; ++i) {
            const ComponentSpec& c = components_[static_cast<std::size_t>(i)];
            const double p = std::max(x[i], 0.0) * vapourPressure(c, T);
            sum += p;
            slope += p * vapourPressureLogSlope(c, T);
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

void Mixture::vapour(const double* x, double T, double P, double* y) const
{
    const int n = size();
    if (model_ == VleModel::ConstantAlpha) {
        double sum = 0.0;
        for (int i = 0; i < n; ++i)
            sum += components_[static_cast<std::size_t>(i)].alpha * x[i];
        const double denominator = sum > 1e-300 ? sum : 1e-300;
        for (int i = 0; i < n; ++i)
            y[i] = components_[static_cast<std::size_t>(i)].alpha * x[i] / denominator;
        return;
    }
    for (int i = 0; i < n; ++i)
        y[i] = x[i] * vapourPressure(components_[static_cast<std::size_t>(i)], T) / P;
}

double Mixture::heatOfVaporisation(const double* y, double T) const
{
    double h = 0.0;
    for (int i = 0; i < size(); ++i)
        h += y[i] * column::heatOfVaporisation(components_[static_cast<std::size_t>(i)], T);
    return h;
}

double Mixture::molarMass(const double* x) const
{
    double m = 0.0;
    for (int i = 0; i < size(); ++i)
        m += x[i] * components_[static_cast<std::size_t>(i)].molarMass;
    return m;
}

} // namespace verstak::column
