// Standard illuminants and the reference illuminants of colour rendering: Planckian
// radiators, CIE daylight (D series), illuminant A, the F series, equal energy.
#pragma once

#include "lamps/spectrum.h"

#include <array>

namespace verstak::lamps {

/// Second radiation constant c2 = 1.4388e-2 m·K (ITS-90), as CIE 015:2018 §3.1 uses
/// for Planckian radiators and CCT.
inline constexpr double kSecondRadiationConstant = 1.4388e-2;

/// Planck's law, relative spectral radiant exitance λ⁻⁵ / (exp(c2/(λT)) − 1) with λ in m
/// (the constant c1 is left out: the reference illuminants are relative).
double planckRelative(double wavelengthNm, double temperatureK);

/// Planckian radiator at T on `grid`, scaled to 100 at 560 nm.
Spectrum planckian(double temperatureK, const WavelengthGrid& grid = {360, 830, 1});

/// Chromaticity x_D, y_D of CIE daylight at correlated colour temperature T,
/// CIE 015:2018 eq. (4.7)–(4.8); defined for 4000 K ≤ T ≤ 25000 K (std::invalid_argument
/// outside).
std::array<double, 2> daylightChromaticity(double temperatureK);

/// CIE daylight of chromaticity (x, y) from S0, S1, S2 (CIE 015:2018 eq. 4.9–4.10). With
/// roundFactors, M1 and M2 are rounded to 3 decimals as CIE 015 does for the tabulated
/// D illuminants. The 5 nm components are interpolated linearly onto finer grids
/// (CIE 015:2018 §4.1.2). Relative, 100 at 560 nm.
Spectrum daylightFromChromaticity(double x, double y, const WavelengthGrid& grid = {300, 830, 5},
                                  bool roundFactors = true);
Spectrum daylight(double temperatureK, const WavelengthGrid& grid = {300, 830, 5}, bool roundFactors = true);

/// CIE D65 built from the components at 6500 · 1.4388/1.4380 ≈ 6504 K (CIE 015 method).
Spectrum illuminantD65(const WavelengthGrid& grid = {300, 830, 5});
/// CIE standard illuminant A, as tabulated (300–830 nm, 1 nm).
Spectrum illuminantA();
/// CIE fluorescent illuminant Fn (n = 1…12), as tabulated (380–780 nm, 5 nm).
Spectrum fluorescent(int number);
/// Equal-energy illuminant E on `grid`.
Spectrum equalEnergy(const WavelengthGrid& grid = {360, 830, 1});

} // namespace verstak::lamps
