// Photon quantities of a lamp for plants and corals: photosynthetic photon flux (PPF,
// 400–700 nm), the blue/green/red/far-red bands and their shares, PPF efficacy against
// the electrical power, and the PPFD a lux meter reading stands for under that lamp.
//
// A photon of wavelength λ carries E = h·c/λ, so a spectral radiant flux Φe,λ in W/nm is
// Φe,λ·λ/(h·c) photons s⁻¹ nm⁻¹, and 1 µmol = 10⁻⁶·N_A photons. The integrals are exact
// for the spectrum as sampled, read as piecewise linear between its samples (Φe,λ·λ is
// then quadratic on each interval), so no resampling and no grid enters the numbers.
//
// Yield photon flux (YPF, weighted by McCree's relative quantum efficiency) is not
// computed: no tabulation of that curve under an open licence could be found to ship.
#pragma once

#include "lamps/spectrum.h"

#include <array>
#include <optional>
#include <string>

namespace verstak::lamps {

// CODATA 2018 recommended values (Tiesinga et al., Rev. Mod. Phys. 93, 025010 (2021));
// all three are exact since the 2019 redefinition of the SI.
inline constexpr double kPlanckConstant = 6.62607015e-34; ///< h, J·s
inline constexpr double kSpeedOfLight = 299792458.0;      ///< c, m/s
inline constexpr double kAvogadroConstant = 6.02214076e23; ///< N_A, mol⁻¹

/// A wavelength band the photon flux is split into.
struct PhotonBand
{
    const char* id;    ///< "blue", "green", "red", "far_red" (JSON keys)
    const char* label; ///< "blue 400–500 nm" (tables, legend)
    double fromNm;
    double toNm;
};
/// Blue 400–500, green 500–600, red 600–700 (together PAR, 400–700 nm) and far-red
/// 700–780 nm.
const std::array<PhotonBand, 4>& photonBands();
inline constexpr double kParFromNm = 400.0;
inline constexpr double kParToNm = 700.0;

/// ∫ Φe,λ(λ)·λ dλ over [fromNm, toNm] ∩ the measured range, with Φe,λ linear between
/// samples (value unit × nm²). Exact for that interpolant.
double wavelengthWeightedIntegral(const Spectrum& spectrum, double fromNm, double toNm);
/// ∫ Φe,λ dλ over [fromNm, toNm] ∩ the measured range (trapezoids: value unit × nm).
double radiantIntegral(const Spectrum& spectrum, double fromNm, double toNm);

/// Photon flux in µmol/s of a spectrum in W/nm over [fromNm, toNm] (for a relative
/// spectrum: the same number in its own arbitrary scale).
double photonFluxUmolPerS(const Spectrum& spectrum, double fromNm, double toNm);

/// Spectral photon flux in µmol s⁻¹ nm⁻¹ of a spectral radiant flux in W/nm at λ.
double spectralPhotonFlux(double wattsPerNm, double wavelengthNm);

struct PhotonQuantities
{
    std::optional<double> ppfUmolPerS;                   ///< 400–700 nm; absolute spectra only
    std::array<std::optional<double>, 4> bandUmolPerS;   ///< photonBands() order; absolute only
    std::array<double, 4> bandFraction{};                ///< of the 400–780 nm photon flux (any scale)
    double parFraction = 0.0;                            ///< PPF / photon flux 400–780 nm
    std::optional<double> ppfEfficacyUmolPerJ;           ///< PPF / electrical power
    std::optional<double> ppfdPerKlx;                    ///< µmol m⁻² s⁻¹ per klx (any scale)
};

/// The photon quantities of `spectrum`; PPF and the band fluxes need an absolute spectrum
/// (W/nm), the efficacy also the electrical power. The fractions and PPFD/klx are ratios,
/// valid for a relative spectrum too. Throws NumericError when the spectrum has no
/// photons between 400 and 780 nm or no luminous flux.
PhotonQuantities photonQuantities(const Spectrum& spectrum, std::optional<double> electricalPowerW);

/// The spectrum scaled to W/nm so that its luminous flux is `fluxLm` (a relative shape and
/// the flux a goniophotometer or sphere measured), with a note saying so.
Spectrum scaledToLuminousFlux(const Spectrum& spectrum, double fluxLm);
/// The same with the total radiant flux ∫ Φe,λ dλ over the measured range equal to `watts`.
Spectrum scaledToRadiantFlux(const Spectrum& spectrum, double watts);

} // namespace verstak::lamps
