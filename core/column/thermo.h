// Pure-component properties of MEA, DEA, TEA and water/steam for the column model.
//
// Amines: ChemSep v8.00 pure-component databank (Kooijman & Taylor 2018, Artistic
// License 2.0) as shipped by DWSIM (DanWBR/dwsim, DWSIM.Thermodynamics/Assets/Databases/
// chemsep1.xml, compounds 1723–1725); transcribed in resources/ethanolamines/.
// Steam: IAPWS-IF97 region 4 saturation line (IAPWS R7-97(2012), eqs. 30 and 31) and the
// Watson (1943) latent-heat correlation.
#pragma once

#include <array>

namespace verstak::column {

inline constexpr int kComponents = 3;            ///< MEA, DEA, TEA in this order
using Composition = std::array<double, kComponents>;

/// Molar mass, kg/kmol (ChemSep "MolecularWeight").
double molarMass(int component);
/// Normal boiling point, K (ChemSep "NormalBoilingPointTemperature").
double normalBoilingPoint(int component);
/// "MEA", "DEA", "TEA".
const char* componentName(int component);

/// Vapour pressure, Pa: MEA, DEA ChemSep eq. 10, TEA eq. 101 (T in K).
double vapourPressure(int component, double T);
/// d ln Psat / dT, 1/K.
double vapourPressureLogSlope(int component, double T);
/// Heat of vaporisation, J/kmol (ChemSep eq. 106).
double heatOfVaporisation(int component, double T);
/// Saturation temperature of a pure amine at pressure P (Pa), K (Newton on the correlation).
double saturationTemperature(int component, double P);

/// Bubble point of an ideal (Raoult) liquid x at pressure P (Pa): Σ xᵢ Psatᵢ(T) = P.
/// `guess` (K) speeds it up; returns T in K, NaN for an empty liquid (all xᵢ ≤ 0, e.g. at a
/// rejected integrator trial point). Throws NumericError if it does not converge.
double bubbleTemperature(const Composition& x, double P, double guess = 0.0);

/// Raoult vapour in equilibrium with liquid x at its bubble point T and pressure P (Pa).
Composition equilibriumVapour(const Composition& x, double T, double P);
/// Heat of vaporisation of a mixture, Σ yᵢ ΔHvapᵢ(T), J/kmol (ideal: no heat of mixing).
double mixtureHeatOfVaporisation(const Composition& y, double T);

/// IAPWS-IF97 saturation temperature (K) of water at p (MPa), 611.213 Pa ≤ p ≤ 22.064 MPa.
double steamSaturationTemperature(double p_MPa);
/// IAPWS-IF97 saturation pressure (MPa) at T (K), 273.15 K ≤ T ≤ 647.096 K.
double steamSaturationPressure(double T);
/// Latent heat of condensing steam at its saturation temperature T, J/kg: Watson
/// correlation ΔH(T) = 2256.4 kJ/kg · ((Tc − T)/(Tc − 373.124))^0.38, Tc = 647.096 K.
double steamLatentHeat(double T);

} // namespace verstak::column
