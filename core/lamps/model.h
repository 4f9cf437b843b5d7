// Spectral MODEL of a fluorescent lamp: the low-pressure mercury lines that pass the
// glass plus phosphor emission bands, to explore what a phosphor mix does to the
// colorimetric numbers. A model is not a measurement, and every output says so.
#pragma once

#include "io/json.h"
#include "lamps/spectrum.h"

#include <string>
#include <vector>

namespace verstak::lamps {

struct MercuryLine
{
    double wavelengthNm = 0.0;
    double power = 0.0;      ///< radiant power of the line (area under it), same unit as band power
};

enum class BandShape
{
    GaussianInWavelength, ///< exp(−½((λ − λ0)/σ)²), σ = FWHM / (2√(2 ln 2))
    GaussianInEnergy,     ///< Gaussian in photon energy E = hc/λ (phosphor bands are nearly so), per nm
};

struct PhosphorBand
{
    std::string name;           ///< "halophosphate blue", "YOX red", …
    double peakNm = 0.0;
    double fwhmNm = 0.0;        ///< full width at half maximum, in nm at the peak
    double power = 0.0;         ///< radiant power of the band (area under it)
    BandShape shape = BandShape::GaussianInWavelength;
};

struct LampModel
{
    std::string name;
    std::vector<MercuryLine> lines;
    double lineFwhmNm = 2.0;    ///< instrument bandwidth the lines are drawn with
    std::vector<PhosphorBand> bands;
    bool absolute = false;      ///< powers in W (spectrum in W/nm), else relative
};

/// The visible low-pressure mercury lines 404.7, 435.8, 546.1, 577.0 and 579.1 nm with
/// relative powers typical of a fluorescent tube's visible line output.
std::vector<MercuryLine> mercuryLines();

/// Σ lines + Σ bands on `grid` (default 360–830 nm at 1 nm). Each component is
/// normalised numerically on the grid so that its area equals its power. The spectrum
/// is named "<name> (model)" and carries a note that it is a model.
Spectrum synthesize(const LampModel& model, const WavelengthGrid& grid = {360, 830, 1});

/// Read a model from a study:
/// {"name": "...", "mercury_lines": "default" | [{"wavelength_nm": 435.8, "power": 1}, …],
///  "mercury_scale": 1, "line_fwhm_nm": 2, "absolute": false,
///  "bands": [{"name": "...", "peak_nm": 450, "fwhm_nm": 50, "power": 3,
///             "shape": "wavelength" | "energy"}]}
LampModel parseLampModel(const JsonField& field);
Json toJson(const LampModel& model);

} // namespace verstak::lamps
