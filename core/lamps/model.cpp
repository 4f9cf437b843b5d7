#include "lamps/model.h"

#include "common/error.h"
#include "common/output.h"

#include <cmath>
#include <set>

namespace verstak::lamps {

std::vector<MercuryLine> mercuryLines()
{
    // Relative visible-line powers of a low-pressure Hg discharge seen through the
    // phosphor coat (order of magnitude only; scale them with mercury_scale).
    return {{404.7, 0.35}, {435.8, 1.0}, {546.1, 1.2}, {577.0, 0.15}, {579.1, 0.17}};
}

namespace {

constexpr double kFwhmToSigma = 0.42466090014400953; // 1 / (2 √(2 ln 2))

/// Adds power · shape(λ)/∫shape to `values` (∫ by the same sum the colorimetry uses).
void addComponent(std::vector<double>& values, const WavelengthGrid& grid, double power,
                  const std::vector<double>& shape)
{
    double area = 0.0;
    for (double s : shape)
        area += s * grid.stepNm;
    if (!(area > 0.0))
        return; // entirely outside the grid
    for (std::size_t i = 0; i < values.size(); ++i)
        values[i] += power * shape[i] / area;
}

} // namespace

Spectrum synthesize(const LampModel& model, const WavelengthGrid& grid)
{
    std::vector<double> values(grid.size(), 0.0);
    std::vector<double> shape(grid.size());
    for (const auto& line : model.lines)
    {
        const double sigma = model.lineFwhmNm * kFwhmToSigma;
        for (std::size_t i = 0; i < shape.size(); ++i)
        {
            const double z = (grid.wavelength(i) - line.wavelengthNm) / sigma;
            shape[i] = std::exp(-0.5 * z * z);
        }
        addComponent(values, grid, line.power, shape);
    }
    for (const auto& band : model.bands)
    {
        if (band.shape == BandShape::GaussianInWavelength)
        {
            const double sigma = band.fwhmNm * kFwhmToSigma;
            for (std::size_t i = 0; i < shape.size(); ++i)
            {
                const double z = (grid.wavelength(i) - band.peakNm) / sigma;
                shape[i] = std::exp(-0.5 * z * z);
            }
        }
        else
        {
            // Gaussian in E ∝ 1/λ with the width that gives the stated FWHM at the peak
            // (ΔE/E = Δλ/λ), converted to a density per nm by |dE/dλ| ∝ 1/λ².
            const double peakEnergy = 1.0 / band.peakNm;
            const double sigmaEnergy = band.fwhmNm * kFwhmToSigma / (band.peakNm * band.peakNm);
            for (std::size_t i = 0; i < shape.size(); ++i)
            {
                const double lambda = grid.wavelength(i);
                const double z = (1.0 / lambda - peakEnergy) / sigmaEnergy;
                shape[i] = std::exp(-0.5 * z * z) / (lambda * lambda);
            }
        }
        addComponent(values, grid, band.power, shape);
    }
    Spectrum spectrum = Spectrum::onGrid(grid, std::move(values),
                                         model.absolute ? SpectrumUnit::WattsPerNanometre : SpectrumUnit::Relative,
                                         model.name + " (model)");
    spectrum.notes.push_back("MODEL, not a measurement: " + std::to_string(model.lines.size()) +
                             " mercury lines (FWHM " + formatNumber(model.lineFwhmNm, 3) + " nm) + " +
                             std::to_string(model.bands.size()) + " phosphor bands");
    return spectrum;
}

namespace {

double positive(const JsonField& field, bool allowZero = false)
{
    const double v = field.number();
    if (allowZero ? v < 0.0 : v <= 0.0)
        field.fail(allowZero ? "must not be negative" : "must be positive");
    return v;
}

} // namespace

LampModel parseLampModel(const JsonField& field)
{
    rejectUnknownFields(field, {"name", "mercury_lines", "mercury_scale", "line_fwhm_nm", "absolute", "bands"});
    LampModel model;
    model.name = field.stringOr("name", "phosphor model");
    model.absolute = field.booleanOr("absolute", false);
    if (auto f = field.optional("line_fwhm_nm"))
    {
        model.lineFwhmNm = positive(*f);
        if (model.lineFwhmNm > 20.0)
            f->fail("a line width above 20 nm is not a mercury line");
    }
    const double scale = field.has("mercury_scale") ? positive(field["mercury_scale"], true) : 1.0;
    const auto lines = field.optional("mercury_lines");
    if (!lines || (lines->json().is_string() && lines->string() == "default"))
        model.lines = mercuryLines();
    else if (lines->json().is_string())
        lines->fail("expected \"default\" or an array of {wavelength_nm, power}");
    else
        for (std::size_t i = 0; i < lines->size(); ++i)
        {
            const JsonField line = (*lines)[i];
            rejectUnknownFields(line, {"wavelength_nm", "power"});
            const double wavelength = line["wavelength_nm"].number();
            if (wavelength < 360.0 || wavelength > 830.0)
                line["wavelength_nm"].fail("outside 360–830 nm");
            model.lines.push_back({wavelength, positive(line["power"], true)});
        }
    for (auto& line : model.lines)
        line.power *= scale;

    if (auto bands = field.optional("bands"))
        for (std::size_t i = 0; i < bands->size(); ++i)
        {
            const JsonField band = (*bands)[i];
            rejectUnknownFields(band, {"name", "peak_nm", "fwhm_nm", "power", "shape"});
            PhosphorBand b;
            b.name = band.stringOr("name", "band " + std::to_string(i + 1));
            b.peakNm = band["peak_nm"].number();
            if (b.peakNm < 360.0 || b.peakNm > 830.0)
                band["peak_nm"].fail("outside 360–830 nm");
            b.fwhmNm = positive(band["fwhm_nm"]);
            if (b.fwhmNm > 300.0)
                band["fwhm_nm"].fail("wider than 300 nm");
            b.power = positive(band["power"], true);
            const std::string shape = band.stringOr("shape", "wavelength");
            if (shape == "wavelength")
                b.shape = BandShape::GaussianInWavelength;
            else if (shape == "energy")
                b.shape = BandShape::GaussianInEnergy;
            else
                band["shape"].fail("expected \"wavelength\" or \"energy\"");
            model.bands.push_back(std::move(b));
        }
    double total = 0.0;
    for (const auto& line : model.lines)
        total += line.power;
    for (const auto& band : model.bands)
        total += band.power;
    if (!(total > 0.0))
        field.fail("the model emits nothing: give at least one line or band a positive power");
    return model;
}

Json toJson(const LampModel& model)
{
    Json lines = Json::array();
    for (const auto& line : model.lines)
        lines.push_back({{"wavelength_nm", line.wavelengthNm}, {"power", line.power}});
    Json bands = Json::array();
    for (const auto& band : model.bands)
        bands.push_back({{"name", band.name},
                         {"peak_nm", band.peakNm},
                         {"fwhm_nm", band.fwhmNm},
                         {"power", band.power},
                         {"shape", band.shape == BandShape::GaussianInEnergy ? "energy" : "wavelength"}});
    return {{"name", model.name}, {"mercury_lines", lines},   {"line_fwhm_nm", model.lineFwhmNm},
            {"absolute", model.absolute}, {"bands", bands}};
}

} // namespace verstak::lamps
