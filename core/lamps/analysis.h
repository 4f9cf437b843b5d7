// The complete analysis of one lamp spectrum: colorimetry, CIE 13.3, TM-30, photometry,
// and the rendering of the test colours. Shared by the "analyze" and "run" commands,
// the benchmark and (later) the Lamps workspace.
#pragma once

#include "io/json.h"
#include "lamps/appearance.h"
#include "lamps/colorimetry.h"
#include "lamps/cri.h"
#include "lamps/photon.h"
#include "lamps/spectrum.h"
#include "lamps/tm30.h"

#include <optional>
#include <string>
#include <vector>

namespace verstak::lamps {

/// The ranges a lamp's electrical data and measured fluxes may take (study fields, CLI
/// options and the editor alike): from an indicator LED to a stadium floodlight.
struct ValueRange
{
    double lo, hi;
};
inline constexpr ValueRange kPowerRangeW{1e-3, 1e5};
inline constexpr ValueRange kVoltageRangeV{0.1, 1e5};
inline constexpr ValueRange kCurrentRangeA{1e-6, 1e4};
inline constexpr ValueRange kLuminousFluxRangeLm{1e-3, 1e7};
inline constexpr ValueRange kRadiantFluxRangeW{1e-6, 1e5};

/// Measured electrical quantities of the lamp (any of them may be missing).
struct Electrical
{
    std::optional<double> powerW;
    std::optional<double> voltageV;
    std::optional<double> currentA;
};

struct AnalysisOptions
{
    WhitePoint white = WhitePoint::E; ///< for dominant wavelength and purity
    bool renderColours = true;        ///< the eight modelled test colours (sRGB, ΔE00)
};

struct LampAnalysis
{
    Spectrum spectrum;
    XYZ xyz;                       ///< CIE 1931 2°, Y = 100
    Chromaticity xy;
    UV uv;                         ///< CIE 1960
    UV uvPrime;                    ///< CIE 1976
    std::optional<CctDuv> cct;     ///< Ohno 2013
    WhitePoint white = WhitePoint::E;
    std::optional<DominantWavelength> dominant;
    std::optional<CriResult> cri;
    std::optional<Tm30Result> tm30;
    std::optional<double> fluxLm;
    std::optional<double> efficacyLmPerW;
    std::optional<double> powerFactor;
    std::optional<PhotonQuantities> photon; ///< PPF, bands, µmol/J, PPFD per klx
    std::string colourReference;   ///< the illuminant the test colours are compared with
    std::vector<RenderedColour> colours;
    std::vector<std::string> notes;
    std::vector<std::string> warnings; ///< notes that say an input is wrong (also in notes)
};

/// Analyse one spectrum. Quantities that do not exist for it (CCT far from the locus, no
/// absolute scale, missing electrical inputs) are left empty with a note saying why;
/// nothing is NaN. Throws NumericError only if the spectrum has no visible radiation.
LampAnalysis analyzeLamp(const Spectrum& spectrum, const Electrical& electrical, const AnalysisOptions& options = {});

/// Power factor λ = P / (U·I) (active over apparent power).
double powerFactorOf(double powerW, double voltageV, double currentA);

/// The result.json of "lamps analyze": exactly x, y, u_prime, v_prime, cct_K, duv, Ra, R
/// (R1…R14), Rf, Rg, dominant_wavelength_nm, purity, flux_lm, efficacy_lm_per_W,
/// power_factor, the photon quantities ppf_umol_per_s, blue/green/red/far_red_umol_per_s,
/// blue/green/red/far_red_fraction, par_fraction, ppf_efficacy_umol_per_J,
/// ppfd_per_klx (null where not available) and note.
Json analysisJson(const LampAnalysis& analysis);

} // namespace verstak::lamps
