// How surface colours look under a lamp: reflectance × SPD → XYZ (CIE 1931 2°) →
// Bradford chromatic adaptation to D65 → sRGB (IEC 61966-2-1), next to the same colours
// under the reference illuminant, with the CIEDE2000 difference between the two.
#pragma once

#include "lamps/colorimetry.h"
#include "lamps/spectrum.h"

#include <array>
#include <string>
#include <vector>

namespace verstak::lamps {

struct Lab
{
    double L = 0.0;
    double a = 0.0;
    double b = 0.0;
};

/// CIE 1976 L*a*b* of xyz relative to the white (same scale), CIE 015:2018 §8.2.1.
Lab xyzToLab(const XYZ& xyz, const XYZ& white);

/// CIEDE2000 colour difference ΔE00 (CIE 142-2001; implemented as in Sharma, Wu, Dalal,
/// Color Res. Appl. 30 (2005) 21–30), kL = kC = kH = 1.
double ciede2000(const Lab& first, const Lab& second);

/// Bradford chromatic adaptation (Lam 1985, linearised as in CIECAM97s / ICC): the
/// colour seen under sourceWhite mapped to the corresponding colour under targetWhite.
/// Chosen over CAT02 because it is the transform ICC workflows and most spectro software
/// use for rendering to sRGB; CAT02 appears inside CIECAM02 for TM-30 only.
XYZ adaptBradford(const XYZ& xyz, const XYZ& sourceWhite, const XYZ& targetWhite);

/// The sRGB white, D65 at x = 0.3127, y = 0.3290 with Y = 1 (IEC 61966-2-1).
XYZ srgbWhite();

struct SrgbColour
{
    std::array<double, 3> linear{};   ///< linear R, G, B before clipping (may be < 0 or > 1)
    std::array<int, 3> encoded{};     ///< gamma-encoded 0…255 after clipping to [0, 1]
    std::string hex;                  ///< "#rrggbb" of `encoded`
    bool clipped = false;             ///< outside the sRGB gamut: the colour shown is not exact
    std::string clippedChannels;      ///< e.g. "B<0" or "R>1, G<0"
};

/// D65-relative XYZ (white Y = 1) to sRGB. Out-of-gamut colours are clipped for display
/// but FLAGGED (clipped, clippedChannels), never silently.
SrgbColour xyzToSrgb(const XYZ& xyzD65);

/// A reflectance model standing in for a physical test object. These are MODELS, not
/// measurements: the article's colour pyramid was not measured spectrally.
struct TestColour
{
    std::string id;          ///< "red", "gold_foil", …
    std::string name;        ///< "red", "gold foil", …
    std::string model;       ///< the formula and parameters, for tables and reports
    Spectrum reflectance;    ///< 360–830 nm, 5 nm, values in [0, 1]
};

/// The article's eight test colours (red, orange, yellow, green, blue, violet, gold foil,
/// silver foil) modelled as smooth reflectance curves: logistic edges for red, orange,
/// yellow and the foils, Gaussian bands for green and blue, a blue band plus a red
/// logistic tail for violet; the foils as high-reflectance metallic curves (gold: rising
/// from 0.35 to 0.92 around 530 nm; silver: 0.86–0.96, nearly flat).
const std::vector<TestColour>& articleTestColours();

struct RenderedColour
{
    std::string id;
    std::string name;
    XYZ underLamp;           ///< adapted to D65, white Y = 100
    XYZ underReference;      ///< adapted to D65, white Y = 100
    Lab labLamp;
    Lab labReference;
    SrgbColour srgbLamp;
    SrgbColour srgbReference;
    double deltaE00 = 0.0;   ///< CIEDE2000 between the two (D65 white)
};

/// Render each reflectance under the lamp and under the reference illuminant, each
/// adapted (Bradford) from its own white to D65, and compare them with CIEDE2000.
std::vector<RenderedColour> renderColours(const Spectrum& lamp, const Spectrum& reference,
                                          const std::vector<TestColour>& colours);

} // namespace verstak::lamps
