// ANSI/IES TM-30-20 (= CIE 224:2017 fidelity) colour rendition: fidelity index Rf, gamut
// index Rg, and the 16 hue-bin data behind the colour vector graphic.
#pragma once

#include "lamps/colorimetry.h"
#include "lamps/spectrum.h"

#include <array>
#include <string>
#include <vector>

namespace verstak::lamps {

/// CIECAM02 viewing conditions of CIE 224:2017 §4.3: LA = 100 cd/m², Yb = 20, average
/// surround (F = 1, c = 0.69, Nc = 1), complete adaptation D = 1.
struct Cam02Ucs
{
    double J = 0.0; ///< J' of CAM02-UCS
    double a = 0.0; ///< a'
    double b = 0.0; ///< b'
};

/// CAM02-UCS J'a'b' (Luo, Cui, Li 2006) of a sample XYZ under a white XYZw, both with the
/// white at Y = 100, under the CIE 224 viewing conditions.
Cam02Ucs xyzToCam02Ucs(const XYZ& sample, const XYZ& white);

struct Tm30HueBin
{
    int samples = 0;                ///< CES whose reference hue falls into the bin
    double testA = 0.0, testB = 0.0;           ///< average a', b' under the test source
    double referenceA = 0.0, referenceB = 0.0; ///< average a', b' under the reference
    double fidelity = 0.0;          ///< Rf,hj
    double chromaShift = 0.0;       ///< Rcs,hj as a fraction (−0.12 = −12 %)
    double hueShift = 0.0;          ///< Rhs,hj in radians
};

struct Tm30Result
{
    double cctK = 0.0;
    double duv = 0.0;
    std::string reference;          ///< "Planckian 3000 K", "CIE daylight 6500 K", "mix …"
    double Rf = 0.0;
    double Rg = 0.0;
    std::array<double, 99> sampleFidelity{}; ///< Rf,CESi
    std::array<Tm30HueBin, 16> bins{};
    int stepNm = 5;
};

/// TM-30-20 / CIE 224:2017 on 380–780 nm with the CIE 1964 10° observer and the 99 CES
/// (at 5 nm for 5 nm spectra, else at 1 nm). Reference (CIE 224 §4.2): Planckian below
/// 4000 K, CIE daylight above 5000 K, in between (1 − m)·P/Y_P + m·D/Y_D with
/// m = (T − 4000 K)/1000 K and Y of CIE 1931. Rf = 10 ln(exp((100 − 6.73 ΔE'avg)/10) + 1)
/// (CIE 224 eq. 4.10–4.11); Rg = 100 · A_test/A_reference of the 16 bin-average polygons
/// (TM-30-20 §4.6). Throws NumericError when the CCT is undefined or above 25000 K.
Tm30Result tm30(const Spectrum& test);

/// The TM-30 reference illuminant for a CCT on `grid`.
Spectrum tm30ReferenceIlluminant(double cctK, const WavelengthGrid& grid);

/// Colour vector graphic (TM-30-20 §5.2): the reference bin averages are drawn on the
/// unit circle at their hue angle θj, the test averages at
/// (cos θj + Δa'j / C'ref,j, sin θj + Δb'j / C'ref,j).
struct ColourVectorGraphic
{
    std::vector<double> referenceX, referenceY; ///< 16 points on the unit circle
    std::vector<double> testX, testY;           ///< 16 points of the test polygon
};
ColourVectorGraphic colourVectorGraphic(const Tm30Result& result);

} // namespace verstak::lamps
