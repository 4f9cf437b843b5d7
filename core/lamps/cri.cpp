#include "lamps/cri.h"

#include "common/error.h"
#include "common/output.h"
#include "lamps/illuminants.h"
#include "lamps/tables.h"

#include <cmath>
#include <map>
#include <mutex>
#include <tuple>

namespace verstak::lamps {

const std::array<std::string, 14>& tcsNames()
{
    static const std::array<std::string, 14> names = {
        "TCS01 7.5 R 6/4 light greyish red",  "TCS02 5 Y 6/4 dark greyish yellow", "TCS03 5 GY 6/8 strong yellow green",
        "TCS04 2.5 G 6/6 moderate yellowish green", "TCS05 10 BG 6/4 light bluish green", "TCS06 5 PB 6/8 light blue",
        "TCS07 2.5 P 6/8 light violet",       "TCS08 10 P 6/8 light reddish purple", "TCS09 4.5 R 4/13 strong red",
        "TCS10 5 Y 8/10 strong yellow",       "TCS11 4.5 G 5/8 strong green",      "TCS12 3 PB 3/11 strong blue",
        "TCS13 5 YR 8/4 light yellowish pink (skin)", "TCS14 5 GY 4/4 moderate olive green (leaf)"};
    return names;
}

Spectrum criReferenceIlluminant(double cctK, const WavelengthGrid& grid)
{
    // CIE 13.3 §5.1: Planckian radiator below 5000 K, a phase of daylight from 5000 K on.
    if (cctK < 5000.0)
        return planckian(cctK, grid);
    if (cctK > 25000.0)
        throw NumericError("CCT " + formatNumber(cctK, 6) +
                           " K is above 25000 K, where CIE daylight (the CIE 13.3 reference) is not defined");
    return daylight(cctK, grid, true);
}

namespace {

/// The 14 TCS on `grid` (Sprague from the 5 nm table), cached per grid.
const std::vector<std::vector<double>>& tcsOn(const WavelengthGrid& grid)
{
    static std::mutex mutex;
    static std::map<std::tuple<int, int, int>, std::vector<std::vector<double>>> cache;
    const auto key = std::make_tuple(grid.startNm, grid.endNm, grid.stepNm);
    std::lock_guard<std::mutex> lock(mutex);
    if (const auto it = cache.find(key); it != cache.end())
        return it->second;
    const CieTable& tcs = tcs133();
    std::vector<std::vector<double>> samples;
    for (const auto& column : tcs.data)
        samples.push_back(sampleRegular(column, tcs.startNm, tcs.stepNm, grid, Interpolation::Sprague));
    return cache.emplace(key, std::move(samples)).first->second;
}

struct Source
{
    double u, v, c, d;
};

Source sourceOf(const XYZ& xyz)
{
    const UV uv = uv1960(xyz);
    return {uv.u, uv.v, (4.0 - uv.u - 10.0 * uv.v) / uv.v, (1.708 * uv.v + 0.404 - 1.481 * uv.u) / uv.v};
}

} // namespace

CriResult colourRenderingIndex(const Spectrum& test)
{
    const auto gridOpt = intersect(analysisGrid(test), 380, 780);
    if (!gridOpt)
        throw NumericError(test.name() + ": the spectrum does not reach into 380–780 nm");
    const WavelengthGrid grid = *gridOpt;
    CriResult result;
    result.stepNm = grid.stepNm;

    const std::vector<double> spdTest = test.sample(grid);
    const ObserverSamples& cmf = observerOn(Observer::Cie1931TwoDegree, grid);
    const XYZ rawTest = integrate(spdTest, cmf, grid.stepNm);
    if (!(rawTest.Y > 0))
        throw NumericError(test.name() + ": no visible radiation in 380–780 nm");
    const auto cct = cctOhno2013(uv1960(rawTest));
    if (!cct)
        throw NumericError(test.name() + ": the CCT is outside 1000–100000 K, so CIE 13.3 has no reference illuminant");
    result.cctK = cct->cctK;
    result.duv = cct->duv;
    const Spectrum reference = criReferenceIlluminant(cct->cctK, grid);
    result.reference = reference.name();
    const std::vector<double> spdReference = reference.values();
    const XYZ rawReference = integrate(spdReference, cmf, grid.stepNm);

    const Source k = sourceOf(rawTest);
    const Source r = sourceOf(rawReference);
    result.chromaticityDifference = std::hypot(k.u - r.u, k.v - r.v);
    result.referenceAcceptable = result.chromaticityDifference < 5.4e-3;

    const auto& tcs = tcsOn(grid);
    const double kTest = 100.0 / rawTest.Y, kReference = 100.0 / rawReference.Y;
    std::vector<double> product(grid.size());
    auto sampleXyz = [&](const std::vector<double>& spd, const std::vector<double>& reflectance, double scale) {
        for (std::size_t i = 0; i < product.size(); ++i)
            product[i] = spd[i] * reflectance[i];
        const XYZ raw = integrate(product, cmf, grid.stepNm);
        return XYZ{raw.X * scale, raw.Y * scale, raw.Z * scale};
    };
    // CIE 1964 W*, U*, V* relative to the white (u0, v0); §5.6 eq. (8).
    auto uvw = [](const XYZ& xyz, double u0, double v0, double u, double v) {
        const double W = 25.0 * std::cbrt(xyz.Y) - 17.0;
        return std::array<double, 3>{13.0 * W * (u - u0), 13.0 * W * (v - v0), W};
    };
    double sumR = 0.0;
    for (std::size_t i = 0; i < 14; ++i)
    {
        const std::vector<double>& reflectance = tcs[i];
        const XYZ underTest = sampleXyz(spdTest, reflectance, kTest);
        const XYZ underReference = sampleXyz(spdReference, reflectance, kReference);

        const Source ki = sourceOf(underTest);
        const Source ri = sourceOf(underReference);
        // von Kries in CIE 1960 UCS (§5.5 eq. 5–7); the adapted test white is exactly (u_r, v_r).
        const double cRatio = r.c / k.c * ki.c;
        const double dRatio = r.d / k.d * ki.d;
        const double denominator = 16.518 + 1.481 * cRatio - dRatio;
        const double uAdapted = (10.872 + 0.404 * cRatio - 4.0 * dRatio) / denominator;
        const double vAdapted = 5.520 / denominator;

        const auto test3 = uvw(underTest, r.u, r.v, uAdapted, vAdapted);
        const auto reference3 = uvw(underReference, r.u, r.v, ri.u, ri.v);
        const double dE = std::sqrt(std::pow(test3[0] - reference3[0], 2) + std::pow(test3[1] - reference3[1], 2) +
                                    std::pow(test3[2] - reference3[2], 2));
        result.deltaE[i] = dE;
        result.R[i] = 100.0 - 4.6 * dE; // §5.7 eq. (9)
        if (i < 8)
            sumR += result.R[i];
    }
    result.Ra = sumR / 8.0; // §5.8 eq. (10)
    return result;
}

} // namespace verstak::lamps
