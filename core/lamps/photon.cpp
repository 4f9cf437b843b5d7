#include "lamps/photon.h"

#include "common/error.h"
#include "common/output.h"
#include "lamps/colorimetry.h"

#include <algorithm>
#include <cmath>

namespace verstak::lamps {

const std::array<PhotonBand, 4>& photonBands()
{
    static const std::array<PhotonBand, 4> bands = {{
        {"blue", "blue 400–500 nm", 400.0, 500.0},
        {"green", "green 500–600 nm", 500.0, 600.0},
        {"red", "red 600–700 nm", 600.0, 700.0},
        {"far_red", "far-red 700–780 nm", 700.0, 780.0},
    }};
    return bands;
}

namespace {

/// Σ over the sample intervals clipped to [fromNm, toNm] of integrand(a, Φa, b, Φb), with
/// Φ interpolated linearly at the clipped ends.
template <typename Integrand>
double integrateClipped(const Spectrum& spectrum, double fromNm, double toNm, Integrand integrand)
{
    const auto& w = spectrum.wavelengths();
    const auto& v = spectrum.values();
    double sum = 0.0;
    for (std::size_t i = 1; i < w.size(); ++i)
    {
        const double a = std::max(w[i - 1], fromNm);
        const double b = std::min(w[i], toNm);
        if (!(b > a))
            continue;
        const double slope = (v[i] - v[i - 1]) / (w[i] - w[i - 1]);
        sum += integrand(a, v[i - 1] + slope * (a - w[i - 1]), b, v[i - 1] + slope * (b - w[i - 1]));
    }
    return sum;
}

/// Photons s⁻¹ per (W/nm · nm²): λ in nm → m, divided by h·c; then → µmol.
constexpr double kUmolPerWattNm2 = 1e-9 / (kPlanckConstant * kSpeedOfLight) / kAvogadroConstant * 1e6;

} // namespace

double wavelengthWeightedIntegral(const Spectrum& spectrum, double fromNm, double toNm)
{
    // Φ·λ is quadratic on each interval, so Simpson's rule is exact there.
    return integrateClipped(spectrum, fromNm, toNm, [](double a, double fa, double b, double fb) {
        const double m = 0.5 * (a + b);
        return (b - a) / 6.0 * (fa * a + 4.0 * (0.5 * (fa + fb)) * m + fb * b);
    });
}

double radiantIntegral(const Spectrum& spectrum, double fromNm, double toNm)
{
    return integrateClipped(spectrum, fromNm, toNm,
                            [](double a, double fa, double b, double fb) { return 0.5 * (b - a) * (fa + fb); });
}

double photonFluxUmolPerS(const Spectrum& spectrum, double fromNm, double toNm)
{
    return kUmolPerWattNm2 * wavelengthWeightedIntegral(spectrum, fromNm, toNm);
}

double spectralPhotonFlux(double wattsPerNm, double wavelengthNm)
{
    return kUmolPerWattNm2 * wattsPerNm * wavelengthNm;
}

PhotonQuantities photonQuantities(const Spectrum& spectrum, std::optional<double> electricalPowerW)
{
    PhotonQuantities q;
    const auto& bands = photonBands();
    std::array<double, 4> flux{};
    double total = 0.0;
    for (std::size_t b = 0; b < bands.size(); ++b)
    {
        flux[b] = photonFluxUmolPerS(spectrum, bands[b].fromNm, bands[b].toNm);
        total += flux[b];
    }
    if (!(total > 0.0))
        throw NumericError("no photons between 400 and 780 nm: the photon quantities are not defined");
    const double ppf = flux[0] + flux[1] + flux[2];
    for (std::size_t b = 0; b < bands.size(); ++b)
        q.bandFraction[b] = flux[b] / total;
    q.parFraction = ppf / total;

    // PPFD / E_v = PPF / Φv for any geometry that takes the same share of both; scale-free.
    const auto lumens = luminousFlux(spectrum.withUnit(SpectrumUnit::WattsPerNanometre));
    if (!lumens || !(*lumens > 0.0))
        throw NumericError("no luminous flux: PPFD per klx is not defined");
    q.ppfdPerKlx = 1000.0 * ppf / *lumens;

    if (spectrum.isAbsolute())
    {
        q.ppfUmolPerS = ppf;
        for (std::size_t b = 0; b < bands.size(); ++b)
            q.bandUmolPerS[b] = flux[b];
        if (electricalPowerW && *electricalPowerW > 0.0)
            q.ppfEfficacyUmolPerJ = ppf / *electricalPowerW;
    }
    return q;
}

namespace {

Spectrum scaledTo(const Spectrum& spectrum, double factor, const std::string& what)
{
    if (!(factor > 0.0) || !std::isfinite(factor))
        throw NumericError("cannot scale the spectrum to " + what + ": it has no such flux to scale");
    Spectrum out = spectrum.scaled(factor).withUnit(SpectrumUnit::WattsPerNanometre);
    out.notes.push_back(std::string(spectrum.isAbsolute() ? "absolute spectrum rescaled" : "relative spectrum scaled") +
                        " to W/nm by the measured " + what + " (factor " + formatNumber(factor, 6) + ")");
    return out;
}

} // namespace

Spectrum scaledToLuminousFlux(const Spectrum& spectrum, double fluxLm)
{
    const auto lumens = luminousFlux(spectrum.withUnit(SpectrumUnit::WattsPerNanometre));
    return scaledTo(spectrum, fluxLm / lumens.value_or(0.0), "luminous flux " + formatNumber(fluxLm) + " lm");
}

Spectrum scaledToRadiantFlux(const Spectrum& spectrum, double watts)
{
    const double radiant = radiantIntegral(spectrum, spectrum.minWavelength(), spectrum.maxWavelength());
    return scaledTo(spectrum, watts / radiant, "radiant flux " + formatNumber(watts) + " W");
}

} // namespace verstak::lamps
