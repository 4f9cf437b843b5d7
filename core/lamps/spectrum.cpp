#include "lamps/spectrum.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace verstak::lamps {

Spectrum::Spectrum(std::vector<double> wavelengthsNm, std::vector<double> values, SpectrumUnit unit, std::string name)
    : wavelengths_(std::move(wavelengthsNm)), values_(std::move(values)), unit_(unit), name_(std::move(name))
{
    if (wavelengths_.size() != values_.size())
        throw std::invalid_argument("spectrum: " + std::to_string(wavelengths_.size()) + " wavelengths but " +
                                    std::to_string(values_.size()) + " values");
    if (wavelengths_.size() < 2)
        throw std::invalid_argument("spectrum: fewer than two samples");
    for (std::size_t i = 0; i < wavelengths_.size(); ++i)
    {
        if (!std::isfinite(wavelengths_[i]) || !std::isfinite(values_[i]))
            throw std::invalid_argument("spectrum: non-finite sample at index " + std::to_string(i));
        if (i > 0 && !(wavelengths_[i] > wavelengths_[i - 1]))
            throw std::invalid_argument("spectrum: wavelengths are not strictly increasing at index " +
                                        std::to_string(i));
    }
}

Spectrum Spectrum::onGrid(const WavelengthGrid& grid, std::vector<double> values, SpectrumUnit unit, std::string name)
{
    std::vector<double> wavelengths(grid.size());
    for (std::size_t i = 0; i < wavelengths.size(); ++i)
        wavelengths[i] = grid.wavelength(i);
    return Spectrum(std::move(wavelengths), std::move(values), unit, std::move(name));
}

double Spectrum::peakWavelength() const
{
    return wavelengths_[static_cast<std::size_t>(std::max_element(values_.begin(), values_.end()) - values_.begin())];
}

double Spectrum::maxValue() const
{
    return *std::max_element(values_.begin(), values_.end());
}

std::optional<WavelengthGrid> Spectrum::regularGrid() const
{
    const double start = wavelengths_.front();
    const double step = wavelengths_[1] - wavelengths_[0];
    if (std::abs(start - std::round(start)) > 1e-6 || std::abs(step - std::round(step)) > 1e-6 || std::round(step) < 1)
        return std::nullopt;
    for (std::size_t i = 0; i < wavelengths_.size(); ++i)
        if (std::abs(wavelengths_[i] - (start + step * static_cast<double>(i))) > 1e-6)
            return std::nullopt;
    const int startNm = static_cast<int>(std::lround(start));
    const int stepNm = static_cast<int>(std::lround(step));
    return WavelengthGrid{startNm, startNm + stepNm * static_cast<int>(wavelengths_.size() - 1), stepNm};
}

namespace {

/// Sprague's boundary extension (CIE 15:2004 Table 7.2 coefficients, /209): two extra
/// points on each side so that the quintic is defined up to the ends of the table.
std::vector<double> spragueExtended(const std::vector<double>& values)
{
    static constexpr std::array<std::array<double, 6>, 4> C = {{
        {884, -1960, 3033, -2648, 1080, -180}, // two steps before the first value
        {508, -540, 488, -367, 144, -24},      // one step before
        {-24, 144, -367, 488, -540, 508},      // one step after the last value
        {-180, 1080, -2648, 3033, -1960, 884}, // two steps after
    }};
    const std::size_t n = values.size();
    auto combine = [&](const std::array<double, 6>& c, std::size_t first) {
        double sum = 0.0;
        for (std::size_t k = 0; k < 6; ++k)
            sum += c[k] * values[first + k];
        return sum / 209.0;
    };
    std::vector<double> extended;
    extended.reserve(n + 4);
    extended.push_back(combine(C[0], 0));
    extended.push_back(combine(C[1], 0));
    extended.insert(extended.end(), values.begin(), values.end());
    extended.push_back(combine(C[2], n - 6));
    extended.push_back(combine(C[3], n - 6));
    return extended;
}

/// Sprague quintic between p[2] and p[3] at fraction x ∈ [0, 1] (CIE 15:2004 eq. 7.1).
double spragueAt(const double* p, double x)
{
    const double a0 = p[2];
    const double a1 = (2 * p[0] - 16 * p[1] + 16 * p[3] - 2 * p[4]) / 24;
    const double a2 = (-p[0] + 16 * p[1] - 30 * p[2] + 16 * p[3] - p[4]) / 24;
    const double a3 = (-9 * p[0] + 39 * p[1] - 70 * p[2] + 66 * p[3] - 33 * p[4] + 7 * p[5]) / 24;
    const double a4 = (13 * p[0] - 64 * p[1] + 126 * p[2] - 124 * p[3] + 61 * p[4] - 12 * p[5]) / 24;
    const double a5 = (-5 * p[0] + 25 * p[1] - 50 * p[2] + 50 * p[3] - 25 * p[4] + 5 * p[5]) / 24;
    return a0 + x * (a1 + x * (a2 + x * (a3 + x * (a4 + x * a5))));
}

} // namespace

std::vector<double> sampleRegular(const std::vector<double>& values, double startNm, double stepNm,
                                  const WavelengthGrid& grid, Interpolation interpolation)
{
    const std::size_t n = values.size();
    const double endNm = startNm + stepNm * static_cast<double>(n - 1);
    const bool sprague = interpolation == Interpolation::Sprague && n >= 6;
    const std::vector<double> extended = sprague ? spragueExtended(values) : std::vector<double>{};
    std::vector<double> out(grid.size(), 0.0);
    // Fast path: every grid point is a tabulated point (e.g. 5 nm out of a 1 nm table).
    const double offset = (grid.startNm - startNm) / stepNm;
    const double stride = grid.stepNm / stepNm;
    if (offset == std::round(offset) && stride == std::round(stride))
    {
        for (std::size_t i = 0; i < out.size(); ++i)
        {
            const double index = offset + stride * static_cast<double>(i);
            if (index >= 0 && index <= static_cast<double>(n - 1))
                out[i] = values[static_cast<std::size_t>(index)];
        }
        return out;
    }
    for (std::size_t i = 0; i < out.size(); ++i)
    {
        const double wavelength = grid.wavelength(i);
        if (wavelength < startNm - 1e-9 || wavelength > endNm + 1e-9)
            continue;
        const double position = (wavelength - startNm) / stepNm;
        const double nearest = std::round(position);
        if (std::abs(position - nearest) < 1e-9)
        {
            out[i] = values[static_cast<std::size_t>(nearest)]; // a tabulated point: copy exactly
            continue;
        }
        const std::size_t k = std::min(static_cast<std::size_t>(position), n - 2);
        const double fraction = position - static_cast<double>(k);
        out[i] = sprague ? spragueAt(extended.data() + k, fraction)
                         : values[k] + (values[k + 1] - values[k]) * fraction;
    }
    return out;
}

std::vector<double> Spectrum::sample(const WavelengthGrid& grid, Interpolation interpolation) const
{
    if (const auto own = regularGrid())
        return sampleRegular(values_, own->startNm, own->stepNm, grid, interpolation);
    std::vector<double> out(grid.size(), 0.0);
    for (std::size_t i = 0; i < out.size(); ++i)
    {
        const double wavelength = grid.wavelength(i);
        if (wavelength < wavelengths_.front() || wavelength > wavelengths_.back())
            continue;
        const auto upper = std::lower_bound(wavelengths_.begin(), wavelengths_.end(), wavelength);
        const std::size_t k = static_cast<std::size_t>(upper - wavelengths_.begin());
        if (wavelengths_[k] == wavelength)
        {
            out[i] = values_[k];
            continue;
        }
        const double fraction = (wavelength - wavelengths_[k - 1]) / (wavelengths_[k] - wavelengths_[k - 1]);
        out[i] = values_[k - 1] + (values_[k] - values_[k - 1]) * fraction;
    }
    return out;
}

Spectrum Spectrum::resampled(const WavelengthGrid& grid, Interpolation interpolation) const
{
    Spectrum out = onGrid(grid, sample(grid, interpolation), unit_, name_);
    out.notes = notes;
    return out;
}

Spectrum Spectrum::scaled(double factor) const
{
    Spectrum out = *this;
    for (double& v : out.values_)
        v *= factor;
    return out;
}

Spectrum Spectrum::withUnit(SpectrumUnit unit) const
{
    Spectrum out = *this;
    out.unit_ = unit;
    return out;
}

WavelengthGrid analysisGrid(const Spectrum& spectrum)
{
    if (const auto own = spectrum.regularGrid())
    {
        if (own->stepNm == 1)
            return *own;
        if (own->stepNm == 5 && own->startNm % 5 == 0)
            return *own;
    }
    const int start = static_cast<int>(std::ceil(spectrum.minWavelength() - 1e-9));
    const int end = static_cast<int>(std::floor(spectrum.maxWavelength() + 1e-9));
    return WavelengthGrid{start, end, 1};
}

std::optional<WavelengthGrid> intersect(const WavelengthGrid& grid, int fromNm, int toNm)
{
    // Snap the limits onto the grid's own points.
    auto ceilOnGrid = [&](int nm) {
        const int offset = nm - grid.startNm;
        const int steps = offset <= 0 ? 0 : (offset + grid.stepNm - 1) / grid.stepNm;
        return grid.startNm + steps * grid.stepNm;
    };
    if (toNm < grid.startNm || fromNm > grid.endNm)
        return std::nullopt;
    const int start = std::max(grid.startNm, ceilOnGrid(fromNm));
    int end = std::min(grid.endNm, toNm);
    end = grid.startNm + (end - grid.startNm) / grid.stepNm * grid.stepNm;
    if (end < start)
        return std::nullopt;
    return WavelengthGrid{start, end, grid.stepNm};
}

} // namespace verstak::lamps
