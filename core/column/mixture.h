// The mixture the columns separate and its vapour–liquid equilibrium: Raoult's law with
// the components' vapour-pressure correlations at the column pressure (bubble-point
// temperatures), or constant relative volatilities y_i = α_i x_i / Σ α_j x_j (no
// temperatures). Components are ordered from the lightest to the heaviest.
#pragma once

#include "column/thermo.h"

#include <string>
#include <vector>

namespace verstak::column {

enum class VleModel { Raoult, ConstantAlpha };

class Mixture
{
public:
    Mixture() = default;
    Mixture(VleModel model, std::vector<ComponentSpec> components);

    VleModel model() const { return model_; }
    int size() const { return static_cast<int>(components_.size()); }
    const ComponentSpec& component(int i) const { return components_[static_cast<std::size_t>(i)]; }
    const std::vector<ComponentSpec>& components() const { return components_; }
    /// Raoult: stage temperatures exist (bubble points); constant α: they do not.
    bool hasTemperatures() const { return model_ == VleModel::Raoult; }
    /// Every component has a molar mass (accounting in tonnes, vapour density).
    bool hasMolarMasses() const;
    int index(const std::string& name) const; ///< −1 if absent

    /// Bubble point of liquid x (size() fractions) at P (Pa), Raoult only; `guess` (K)
    /// speeds it up. NaN for an empty liquid (all xᵢ ≤ 0: a rejected integrator trial
    /// point). Throws NumericError if it does not converge.
    double bubbleTemperature(const double* x, double P, double guess = 0.0) const;
    /// Vapour in equilibrium with liquid x: Raoult at (T, P), or constant α (T, P unused).
    void vapour(const double* x, double T, double P, double* y) const;
    /// Σ yᵢ ΔHvapᵢ(T), J/kmol (Raoult data only).
    double heatOfVaporisation(const double* y, double T) const;
    /// Σ xᵢ Mᵢ, kg/kmol (0 when molar masses are missing).
    double molarMass(const double* x) const;

private:
    VleModel model_ = VleModel::Raoult;
    std::vector<ComponentSpec> components_;
};

} // namespace verstak::column
