// CIE 13.3-1995 colour rendering index: special indices R1…R14 and the general index Ra.
#pragma once

#include "lamps/colorimetry.h"
#include "lamps/spectrum.h"

#include <array>
#include <string>

namespace verstak::lamps {

struct CriResult
{
    double cctK = 0.0;              ///< of the test source (Ohno 2013, CIE 1931 2°)
    double duv = 0.0;
    std::string reference;          ///< "Planckian 4224 K" or "CIE daylight 6504 K"
    double chromaticityDifference = 0.0; ///< DC in CIE 1960 (u, v) between test and reference (§5.3)
    bool referenceAcceptable = true;///< DC < 5.4e-3, the limit of CIE 13.3 §5.3
    std::array<double, 14> R{};     ///< special colour rendering indices Ri = 100 − 4.6 ΔEi
    std::array<double, 14> deltaE{};///< ΔEi in CIE 1964 U*V*W*
    double Ra = 0.0;                ///< mean of R1…R8
    int stepNm = 5;                 ///< evaluation grid step (5 nm for 5 nm data, else 1 nm)
};

/// CIE 13.3 on 380–780 nm: reference illuminant of the test source's CCT (Planckian below
/// 5000 K, CIE daylight at and above 5000 K, §5.1), both normalised to Y = 100, von Kries
/// adaptation in CIE 1960 UCS (§5.5, eq. 5–7), colour differences in CIE 1964 U*V*W*
/// (§5.6). 5 nm spectra use the 5 nm TCS tables directly; other spectra are evaluated at
/// 1 nm with the TCS interpolated by Sprague. Throws NumericError when the CCT is
/// undefined or above 25000 K (no CIE daylight there).
CriResult colourRenderingIndex(const Spectrum& test);

/// The CIE 13.3 reference illuminant for a CCT on `grid` (relative).
Spectrum criReferenceIlluminant(double cctK, const WavelengthGrid& grid);

/// Names of the 14 CIE 13.3 test colour samples (Munsell notations of §3).
const std::array<std::string, 14>& tcsNames();

} // namespace verstak::lamps
