// Pure-component data for the column model: the built-in amine databank and water/steam.
//
// Amines: ChemSep v8.00 pure-component databank (Kooijman & Taylor 2018, Artistic
// License 2.0) as shipped by DWSIM (DanWBR/dwsim, DWSIM.Thermodynamics/Assets/Databases/
// chemsep1.xml, compounds 1723–1725); transcribed in resources/ethanolamines/.
// Steam: IAPWS-IF97 region 4 saturation line (IAPWS R7-97(2012), eqs. 30 and 31) and the
// Watson (1943) latent-heat correlation.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace verstak::column {

/// One component of the mixture. For Raoult's law it carries its ChemSep correlations; for
/// constant relative volatility only α (against the heaviest component) is used.
struct ComponentSpec
{
    std::string name;
    double molarMass = 0.0;              ///< kg/kmol; 0 = not given (constant α only: accounting in kmol)
    double alpha = 0.0;                  ///< constant-α VLE: volatility relative to the heaviest component
    int vapourPressureEq = 0;            ///< ChemSep eqno: 10 exp(A − B/(T + C)); 101 exp(A + B/T + C ln T + D T^E)
    std::array<double, 5> vapourPressure{};  ///< A…E, Pa with T in K
    double criticalT = 0.0;              ///< K (heat of vaporisation, eq. 106)
    std::array<double, 5> heatOfVaporisation{}; ///< eq. 106 A…E: A (1 − Tr)^(B + C Tr + D Tr² + E Tr³), J/kmol
    double normalBoilingPoint = 0.0;     ///< K; the bubble-point solver's first guess
    bool fromDatabank = false;           ///< given by name only (toJson writes the name back)
};

/// The built-in ChemSep entry of "MEA", "DEA" or "TEA" (nullopt for other names).
std::optional<ComponentSpec> databankComponent(const std::string& name);
/// Names the databank holds, for error messages.
std::vector<std::string> databankNames();

/// Vapour pressure (Pa) and d ln Psat / dT (1/K) of a component with Raoult data.
double vapourPressure(const ComponentSpec& c, double T);
double vapourPressureLogSlope(const ComponentSpec& c, double T);
/// Heat of vaporisation, J/kmol (ChemSep eq. 106).
double heatOfVaporisation(const ComponentSpec& c, double T);
/// Saturation temperature of the pure component at P (Pa), K (Newton on the correlation).
double saturationTemperature(const ComponentSpec& c, double P);

/// IAPWS-IF97 saturation temperature (K) of water at p (MPa), 611.213 Pa ≤ p ≤ 22.064 MPa.
double steamSaturationTemperature(double p_MPa);
/// IAPWS-IF97 saturation pressure (MPa) at T (K), 273.15 K ≤ T ≤ 647.096 K.
double steamSaturationPressure(double T);
/// Latent heat of condensing steam at its saturation temperature T, J/kg: Watson
/// correlation ΔH(T) = 2256.4 kJ/kg · ((Tc − T)/(Tc − 373.124))^0.38, Tc = 647.096 K.
double steamLatentHeat(double T);

} // namespace verstak::column
