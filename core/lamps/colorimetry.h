// CIE colorimetry of light sources: tristimulus values, chromaticity coordinates, CCT and
// Duv, dominant wavelength and excitation purity, luminous flux.
#pragma once

#include "lamps/spectrum.h"

#include <optional>
#include <string>
#include <vector>

namespace verstak::lamps {

enum class Observer
{
    Cie1931TwoDegree,   ///< CIE 1931 2° (colorimetry, CIE 13.3, photometry V(λ) = ȳ)
    Cie1964TenDegree,   ///< CIE 1964 10° (TM-30 / CIE 224 sample colours)
};

struct XYZ
{
    double X = 0.0;
    double Y = 0.0;
    double Z = 0.0;
};

struct Chromaticity
{
    double x = 0.0;
    double y = 0.0;
};

/// A point in a (u, v) plane: CIE 1960 UCS (u, v) or CIE 1976 UCS (u', v') = (u, 1.5 v).
struct UV
{
    double u = 0.0;
    double v = 0.0;
};

/// Colour-matching functions of an observer sampled on `grid` (zero outside 360–830 nm);
/// a 1 nm table is subsampled exactly on a 5 nm grid (the CIE 5 nm tables are those
/// values), and interpolated linearly on other grids.
struct ObserverSamples
{
    std::vector<double> x, y, z;
};
/// Cached per grid (thread-safe): the analysis asks for the same few grids again and again.
const ObserverSamples& observerOn(Observer observer, const WavelengthGrid& grid);

/// Σ S(λ)·x̄(λ)·Δλ etc. on `grid`, unnormalised.
XYZ integrate(const std::vector<double>& spd, const ObserverSamples& cmf, double stepNm);

/// Tristimulus values of a light source normalised to Y = 100 (CIE 015:2018 eq. 7.1–7.2
/// with k = 100 / Σ S ȳ Δλ), integrated on analysisGrid(spectrum) ∩ 360–830 nm.
/// Throws NumericError when Σ S ȳ Δλ is not positive (no visible radiation).
XYZ tristimulus(const Spectrum& source, Observer observer = Observer::Cie1931TwoDegree);

Chromaticity chromaticity(const XYZ& xyz);
UV uv1960(const XYZ& xyz);        ///< u = 4X/(X+15Y+3Z), v = 6Y/(X+15Y+3Z)
UV uvPrime1976(const XYZ& xyz);   ///< u' = u, v' = 9Y/(X+15Y+3Z)
UV xyToUv1960(const Chromaticity& xy);
Chromaticity uv1960ToXy(const UV& uv);

/// CIE 1960 (u, v) of a Planckian radiator (CIE 1931 2°, 360–830 nm at 1 nm).
UV planckianUv(double temperatureK);

struct CctDuv
{
    double cctK = 0.0;
    double duv = 0.0;       ///< signed distance from the Planckian locus in (u, v'·2/3), > 0 above it
};

/// Correlated colour temperature and Duv by Ohno (2013/2014, LEUKOS 10(1) 47–55): the
/// combined triangular (|Duv| < 0.002) / parabolic solution on a fine Planckian table in
/// CIE 1960 (u, v), 1000–100000 K in 0.05 % steps (built once from the 1 nm CIE 1931
/// CMF, c2 = 1.4388e-2 m·K), so the table error is far below 0.1 K and Ohno's empirical
/// correction factor is not needed. Returns nullopt when the nearest point of the locus
/// is at an end of that range.
std::optional<CctDuv> cctOhno2013(const UV& uv);

/// Isotemperature line at T: points (u, v) at Duv = −extent … +extent perpendicular to
/// the Planckian locus (for the chromaticity diagram).
std::vector<UV> isotemperatureLine(double temperatureK, double extent = 0.05, int points = 11);

/// Spectral locus: CIE 1931 x, y of monochromatic light, 360–830 nm at 1 nm.
struct LocusPoint
{
    double wavelengthNm;
    Chromaticity xy;
};
const std::vector<LocusPoint>& spectralLocus();

enum class WhitePoint
{
    E,   ///< equal-energy white x = y = 1/3 (the default for lamps: no assumed adaptation)
    D65, ///< CIE D65 built from the D components at 6504 K: x = 0.31271, y = 0.32901
};
Chromaticity whitePointChromaticity(WhitePoint white);
std::string whitePointName(WhitePoint white);
/// "E" or "D65" (case-insensitive); nullopt otherwise.
std::optional<WhitePoint> parseWhitePoint(const std::string& text);

struct DominantWavelength
{
    double wavelengthNm = 0.0;   ///< dominant, or complementary when complementary is set
    bool complementary = false;  ///< the sample lies towards the purple line (CIE 015:2018 §9.1)
    double purity = 0.0;         ///< excitation purity pe = |white→sample| / |white→boundary|
    Chromaticity boundary;       ///< where the line from the white point leaves the diagram
};

/// Dominant (or complementary) wavelength and excitation purity of `sample` against
/// `white` (CIE 015:2018 §9.1–9.2), on the 1 nm spectral locus 360–830 nm closed by the
/// purple line. Throws NumericError if the sample coincides with the white point.
DominantWavelength dominantWavelength(const Chromaticity& sample, const Chromaticity& white);

/// Luminous flux Φv = Km · Σ Φe,λ(λ) V(λ) Δλ with Km = 683 lm/W and V = ȳ of CIE 1931
/// (CIE 015:2018 eq. 7.5) for a spectrum in W/nm; nullopt for a relative spectrum.
std::optional<double> luminousFlux(const Spectrum& source);
inline constexpr double kMaximumLuminousEfficacy = 683.0; ///< Km, lm/W (CIE / CGPM)

} // namespace verstak::lamps
