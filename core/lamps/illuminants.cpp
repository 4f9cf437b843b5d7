#include "lamps/illuminants.h"

#include "lamps/tables.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace verstak::lamps {

double planckRelative(double wavelengthNm, double temperatureK)
{
    const double lambda = wavelengthNm * 1e-9;
    return 1.0 / (std::pow(lambda, 5) * std::expm1(kSecondRadiationConstant / (lambda * temperatureK)));
}

Spectrum planckian(double temperatureK, const WavelengthGrid& grid)
{
    if (!(temperatureK > 0) || !std::isfinite(temperatureK))
        throw std::invalid_argument("Planckian radiator: temperature must be positive");
    const double at560 = planckRelative(560.0, temperatureK);
    std::vector<double> values(grid.size());
    for (std::size_t i = 0; i < values.size(); ++i)
        values[i] = 100.0 * planckRelative(grid.wavelength(i), temperatureK) / at560;
    return Spectrum::onGrid(grid, std::move(values), SpectrumUnit::Relative,
                            "Planckian " + std::to_string(static_cast<long>(std::lround(temperatureK))) + " K");
}

std::array<double, 2> daylightChromaticity(double temperatureK)
{
    const double T = temperatureK;
    double x = 0.0;
    if (T >= 4000.0 && T <= 7000.0)
        x = -4.6070e9 / (T * T * T) + 2.9678e6 / (T * T) + 0.09911e3 / T + 0.244063;
    else if (T > 7000.0 && T <= 25000.0)
        x = -2.0064e9 / (T * T * T) + 1.9018e6 / (T * T) + 0.24748e3 / T + 0.237040;
    else
        throw std::invalid_argument("CIE daylight is defined from 4000 K to 25000 K, not at " +
                                    std::to_string(static_cast<long>(std::lround(T))) + " K");
    const double y = -3.000 * x * x + 2.870 * x - 0.275;
    return {x, y};
}

Spectrum daylightFromChromaticity(double x, double y, const WavelengthGrid& grid, bool roundFactors)
{
    const double M = 0.0241 + 0.2562 * x - 0.7341 * y;
    double M1 = (-1.3515 - 1.7703 * x + 5.9114 * y) / M;
    double M2 = (0.0300 - 31.4424 * x + 30.0717 * y) / M;
    if (roundFactors)
    {
        M1 = std::round(M1 * 1000.0) / 1000.0;
        M2 = std::round(M2 * 1000.0) / 1000.0;
    }
    const CieTable& table = daylightComponents();
    const auto S0 = sampleRegular(table.data[0], table.startNm, table.stepNm, grid, Interpolation::Linear);
    const auto S1 = sampleRegular(table.data[1], table.startNm, table.stepNm, grid, Interpolation::Linear);
    const auto S2 = sampleRegular(table.data[2], table.startNm, table.stepNm, grid, Interpolation::Linear);
    std::vector<double> values(grid.size());
    for (std::size_t i = 0; i < values.size(); ++i)
        values[i] = S0[i] + M1 * S1[i] + M2 * S2[i];
    return Spectrum::onGrid(grid, std::move(values), SpectrumUnit::Relative, "CIE daylight");
}

Spectrum daylight(double temperatureK, const WavelengthGrid& grid, bool roundFactors)
{
    const auto [x, y] = daylightChromaticity(temperatureK);
    Spectrum out = daylightFromChromaticity(x, y, grid, roundFactors);
    out.setName("CIE daylight " + std::to_string(static_cast<long>(std::lround(temperatureK))) + " K");
    return out;
}

Spectrum illuminantD65(const WavelengthGrid& grid)
{
    Spectrum out = daylight(6500.0 * 1.4388 / 1.4380, grid, true);
    out.setName("CIE D65");
    return out;
}

Spectrum illuminantA()
{
    const CieTable& table = illuminantATable();
    return Spectrum::onGrid({table.startNm, table.endNm(), table.stepNm}, table.data[0], SpectrumUnit::Relative,
                            "CIE illuminant A");
}

Spectrum fluorescent(int number)
{
    if (number < 1 || number > 12)
        throw std::invalid_argument("CIE fluorescent illuminants are F1…F12, not F" + std::to_string(number));
    const CieTable& table = fluorescentTable();
    std::string name = "F";
    name += std::to_string(number); // (not "F" + to_string(): GCC 12 -Wrestrict false positive)
    return Spectrum::onGrid({table.startNm, table.endNm(), table.stepNm}, table.column(name), SpectrumUnit::Relative,
                            "CIE " + name);
}

Spectrum equalEnergy(const WavelengthGrid& grid)
{
    return Spectrum::onGrid(grid, std::vector<double>(grid.size(), 100.0), SpectrumUnit::Relative, "CIE illuminant E");
}

} // namespace verstak::lamps
