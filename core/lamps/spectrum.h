// Spectral power distributions and their resampling onto the CIE wavelength grids.
//
// A Spectrum holds samples at strictly increasing wavelengths (any step, not necessarily
// uniform) and knows whether its values are relative or absolute spectral radiant flux
// in W/nm. The colorimetry works on regular integer-nanometre grids (the CIE tables are
// at 1 nm and 5 nm), so a spectrum is sampled onto such a grid first: linearly, or by the
// Sprague interpolation CIE 15:2004 §7.2.1.1 recommends for equally spaced smooth data.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace verstak::lamps {

enum class SpectrumUnit
{
    Relative,          ///< arbitrary scale: chromaticity and colour rendering only
    WattsPerNanometre, ///< spectral radiant flux Φe,λ in W/nm: gives luminous flux too
};

enum class Interpolation
{
    Linear,  ///< safe for line spectra (no overshoot); CIE 167 for measured data
    Sprague, ///< 5th-order, for equally spaced smooth data (CIE 15:2004 §7.2.1.1)
};

/// startNm, startNm + stepNm, …, endNm (whole nanometres).
struct WavelengthGrid
{
    int startNm = 380;
    int endNm = 780;
    int stepNm = 5;

    std::size_t size() const { return static_cast<std::size_t>((endNm - startNm) / stepNm + 1); }
    double wavelength(std::size_t index) const { return startNm + stepNm * static_cast<double>(index); }
    bool operator==(const WavelengthGrid&) const = default;
};

/// The CIE 13.3 / CIE 224 evaluation range 380–780 nm at the given step.
inline WavelengthGrid visibleGrid(int stepNm) { return {380, 780, stepNm}; }

class Spectrum
{
public:
    Spectrum() = default;
    /// Throws std::invalid_argument unless there are ≥ 2 points, all finite, with
    /// strictly increasing wavelengths and as many values as wavelengths.
    Spectrum(std::vector<double> wavelengthsNm, std::vector<double> values,
             SpectrumUnit unit = SpectrumUnit::Relative, std::string name = {});
    static Spectrum onGrid(const WavelengthGrid& grid, std::vector<double> values,
                           SpectrumUnit unit = SpectrumUnit::Relative, std::string name = {});

    const std::vector<double>& wavelengths() const { return wavelengths_; }
    const std::vector<double>& values() const { return values_; }
    SpectrumUnit unit() const { return unit_; }
    bool isAbsolute() const { return unit_ == SpectrumUnit::WattsPerNanometre; }
    const std::string& name() const { return name_; }
    void setName(std::string name) { name_ = std::move(name); }
    std::size_t size() const { return values_.size(); }
    bool empty() const { return values_.empty(); }
    double minWavelength() const { return wavelengths_.front(); }
    double maxWavelength() const { return wavelengths_.back(); }
    /// Wavelength of the largest value.
    double peakWavelength() const;
    double maxValue() const;

    /// The grid this spectrum lies on, if its wavelengths are equally spaced whole
    /// nanometres (to 1e-6 nm).
    std::optional<WavelengthGrid> regularGrid() const;

    /// Values on `grid`; zero outside the measured range (no extrapolation, so the
    /// integrals cover only what was measured). Sprague needs a regular grid (≥ 6 points)
    /// and falls back to linear otherwise.
    std::vector<double> sample(const WavelengthGrid& grid, Interpolation interpolation = Interpolation::Linear) const;
    Spectrum resampled(const WavelengthGrid& grid, Interpolation interpolation = Interpolation::Linear) const;
    Spectrum scaled(double factor) const;
    /// The same samples with another unit (e.g. a model given in W/nm).
    Spectrum withUnit(SpectrumUnit unit) const;

    /// Remarks about how the spectrum was obtained (import, clipped noise, model …).
    std::vector<std::string> notes;

private:
    std::vector<double> wavelengths_;
    std::vector<double> values_;
    SpectrumUnit unit_ = SpectrumUnit::Relative;
    std::string name_;
};

/// Values tabulated at startNm + k·stepNm, sampled onto `grid`, zero outside the table.
/// Used for the CIE tables and for regular spectra alike.
std::vector<double> sampleRegular(const std::vector<double>& values, double startNm, double stepNm,
                                  const WavelengthGrid& grid, Interpolation interpolation);

/// The grid the analysis integrates a spectrum on: its own grid when that is a regular
/// 1 nm grid or a 5 nm grid on multiples of 5 nm (as the CIE tables), otherwise 1 nm
/// covering the measured range, reached by linear interpolation.
WavelengthGrid analysisGrid(const Spectrum& spectrum);

/// Intersection of two grids of the same step (empty optional if they do not overlap).
std::optional<WavelengthGrid> intersect(const WavelengthGrid& grid, int fromNm, int toNm);

} // namespace verstak::lamps
