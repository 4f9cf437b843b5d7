#include "lamps/appearance.h"

#include "common/error.h"
#include "common/output.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace verstak::lamps {

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

double labF(double t)
{
    constexpr double epsilon = 216.0 / 24389.0; // (6/29)³
    constexpr double kappa = 24389.0 / 27.0;
    return t > epsilon ? std::cbrt(t) : (kappa * t + 16.0) / 116.0;
}

} // namespace

Lab xyzToLab(const XYZ& xyz, const XYZ& white)
{
    const double fx = labF(xyz.X / white.X), fy = labF(xyz.Y / white.Y), fz = labF(xyz.Z / white.Z);
    return {116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}

double ciede2000(const Lab& first, const Lab& second)
{
    // Sharma et al. (2005) eq. (1)–(16).
    const double C1 = std::hypot(first.a, first.b), C2 = std::hypot(second.a, second.b);
    const double Cmean = 0.5 * (C1 + C2);
    const double C7 = std::pow(Cmean, 7);
    const double G = 0.5 * (1.0 - std::sqrt(C7 / (C7 + std::pow(25.0, 7))));
    const double a1 = (1.0 + G) * first.a, a2 = (1.0 + G) * second.a;
    const double c1 = std::hypot(a1, first.b), c2 = std::hypot(a2, second.b);
    auto hue = [](double b, double a) {
        if (a == 0.0 && b == 0.0)
            return 0.0;
        double h = std::atan2(b, a) / kDegree;
        return h < 0 ? h + 360.0 : h;
    };
    const double h1 = hue(first.b, a1), h2 = hue(second.b, a2);

    const double dL = second.L - first.L;
    const double dC = c2 - c1;
    double dh = 0.0;
    if (c1 * c2 != 0.0)
    {
        dh = h2 - h1;
        if (dh > 180.0)
            dh -= 360.0;
        else if (dh < -180.0)
            dh += 360.0;
    }
    const double dH = 2.0 * std::sqrt(c1 * c2) * std::sin(0.5 * dh * kDegree);

    const double Lmean = 0.5 * (first.L + second.L);
    const double cMean = 0.5 * (c1 + c2);
    double hMean = h1 + h2;
    if (c1 * c2 != 0.0)
    {
        if (std::abs(h1 - h2) <= 180.0)
            hMean = 0.5 * (h1 + h2);
        else
            hMean = h1 + h2 < 360.0 ? 0.5 * (h1 + h2 + 360.0) : 0.5 * (h1 + h2 - 360.0);
    }
    const double T = 1.0 - 0.17 * std::cos((hMean - 30.0) * kDegree) + 0.24 * std::cos(2.0 * hMean * kDegree) +
                     0.32 * std::cos((3.0 * hMean + 6.0) * kDegree) - 0.20 * std::cos((4.0 * hMean - 63.0) * kDegree);
    const double dTheta = 30.0 * std::exp(-std::pow((hMean - 275.0) / 25.0, 2));
    const double c7 = std::pow(cMean, 7);
    const double RC = 2.0 * std::sqrt(c7 / (c7 + std::pow(25.0, 7)));
    const double L50 = (Lmean - 50.0) * (Lmean - 50.0);
    const double SL = 1.0 + 0.015 * L50 / std::sqrt(20.0 + L50);
    const double SC = 1.0 + 0.045 * cMean;
    const double SH = 1.0 + 0.015 * cMean * T;
    const double RT = -std::sin(2.0 * dTheta * kDegree) * RC;
    const double l = dL / SL, c = dC / SC, h = dH / SH;
    return std::sqrt(l * l + c * c + h * h + RT * c * h);
}

XYZ adaptBradford(const XYZ& xyz, const XYZ& sourceWhite, const XYZ& targetWhite)
{
    static constexpr double M[3][3] = {
        {0.8951, 0.2664, -0.1614}, {-0.7502, 1.7135, 0.0367}, {0.0389, -0.0685, 1.0296}};
    static constexpr double Minv[3][3] = {{0.9869929, -0.1470543, 0.1599627},
                                          {0.4323053, 0.5183603, 0.0492912},
                                          {-0.0085287, 0.0400428, 0.9684867}};
    auto cone = [](const XYZ& v) {
        std::array<double, 3> out{};
        for (int i = 0; i < 3; ++i)
            out[i] = M[i][0] * v.X + M[i][1] * v.Y + M[i][2] * v.Z;
        return out;
    };
    const auto s = cone(sourceWhite), t = cone(targetWhite), c = cone(xyz);
    const std::array<double, 3> adapted = {c[0] * t[0] / s[0], c[1] * t[1] / s[1], c[2] * t[2] / s[2]};
    return {Minv[0][0] * adapted[0] + Minv[0][1] * adapted[1] + Minv[0][2] * adapted[2],
            Minv[1][0] * adapted[0] + Minv[1][1] * adapted[1] + Minv[1][2] * adapted[2],
            Minv[2][0] * adapted[0] + Minv[2][1] * adapted[1] + Minv[2][2] * adapted[2]};
}

XYZ srgbWhite()
{
    constexpr double x = 0.3127, y = 0.3290;
    return {x / y, 1.0, (1.0 - x - y) / y};
}

SrgbColour xyzToSrgb(const XYZ& xyz)
{
    // IEC 61966-2-1:1999 eq. (7) and (8).
    static constexpr double M[3][3] = {
        {3.2406, -1.5372, -0.4986}, {-0.9689, 1.8758, 0.0415}, {0.0557, -0.2040, 1.0570}};
    SrgbColour out;
    static const char* const channel[3] = {"R", "G", "B"};
    constexpr double tolerance = 5e-4; // rounding of the matrix: white must not count as clipped
    for (int i = 0; i < 3; ++i)
    {
        const double v = M[i][0] * xyz.X + M[i][1] * xyz.Y + M[i][2] * xyz.Z;
        out.linear[static_cast<std::size_t>(i)] = v;
        if (v < -tolerance || v > 1.0 + tolerance)
        {
            out.clipped = true;
            out.clippedChannels += (out.clippedChannels.empty() ? "" : ", ") + std::string(channel[i]) +
                                   (v < 0 ? "<0" : ">1");
        }
        const double clippedValue = std::clamp(v, 0.0, 1.0);
        const double encoded = clippedValue <= 0.0031308 ? 12.92 * clippedValue
                                                         : 1.055 * std::pow(clippedValue, 1.0 / 2.4) - 0.055;
        out.encoded[static_cast<std::size_t>(i)] = static_cast<int>(std::lround(encoded * 255.0));
    }
    char buffer[8];
    std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", out.encoded[0], out.encoded[1], out.encoded[2]);
    out.hex = buffer;
    return out;
}

namespace {

double logistic(double wavelength, double centre, double width)
{
    return 1.0 / (1.0 + std::exp(-(wavelength - centre) / width));
}

double gaussian(double wavelength, double centre, double sigma)
{
    const double z = (wavelength - centre) / sigma;
    return std::exp(-0.5 * z * z);
}

TestColour makeColour(std::string id, std::string name, std::string model, double (*reflectance)(double))
{
    const WavelengthGrid grid{360, 830, 5};
    std::vector<double> values(grid.size());
    for (std::size_t i = 0; i < values.size(); ++i)
        values[i] = std::clamp(reflectance(grid.wavelength(i)), 0.0, 1.0);
    return {std::move(id), name, std::move(model),
            Spectrum::onGrid(grid, std::move(values), SpectrumUnit::Relative, name + " (reflectance model)")};
}

} // namespace

const std::vector<TestColour>& articleTestColours()
{
    // Parameters chosen so that under D65 each model shows the named hue; they are not
    // fitted to the article's pyramid (which was not measured spectrally).
    static const std::vector<TestColour> colours = {
        makeColour("red", "red", "model: 0.05 + 0.70·L(λ; 600 nm, 12 nm), L = logistic edge",
                   [](double l) { return 0.05 + 0.70 * logistic(l, 600, 12); }),
        makeColour("orange", "orange", "model: 0.05 + 0.78·L(λ; 575 nm, 12 nm)",
                   [](double l) { return 0.05 + 0.78 * logistic(l, 575, 12); }),
        makeColour("yellow", "yellow", "model: 0.06 + 0.78·L(λ; 515 nm, 12 nm)",
                   [](double l) { return 0.06 + 0.78 * logistic(l, 515, 12); }),
        makeColour("green", "green", "model: 0.05 + 0.45·G(λ; 530 nm, σ 28 nm), G = Gaussian band",
                   [](double l) { return 0.05 + 0.45 * gaussian(l, 530, 28); }),
        makeColour("blue", "blue", "model: 0.05 + 0.50·G(λ; 460 nm, σ 30 nm)",
                   [](double l) { return 0.05 + 0.50 * gaussian(l, 460, 30); }),
        makeColour("violet", "violet", "model: 0.05 + 0.40·G(λ; 420 nm, σ 30 nm) + 0.35·L(λ; 650 nm, 15 nm)",
                   [](double l) { return 0.05 + 0.40 * gaussian(l, 420, 30) + 0.35 * logistic(l, 650, 15); }),
        makeColour("gold_foil", "gold foil", "model: metallic 0.35 + 0.57·L(λ; 530 nm, 22 nm) (gold-like edge)",
                   [](double l) { return 0.35 + 0.57 * logistic(l, 530, 22); }),
        makeColour("silver_foil", "silver foil", "model: metallic 0.86 + 0.10·L(λ; 420 nm, 40 nm) (nearly flat)",
                   [](double l) { return 0.86 + 0.10 * logistic(l, 420, 40); }),
    };
    return colours;
}

std::vector<RenderedColour> renderColours(const Spectrum& lamp, const Spectrum& reference,
                                          const std::vector<TestColour>& colours)
{
    const XYZ d65 = srgbWhite();
    const XYZ d65Lab{100.0 * d65.X, 100.0, 100.0 * d65.Z};
    struct Lighting
    {
        WavelengthGrid grid;
        std::vector<double> spd;
        ObserverSamples cmf;
        double k;
        XYZ white;
    };
    auto lighting = [](const Spectrum& source) {
        const auto grid = intersect(analysisGrid(source), 360, 830);
        if (!grid)
            throw NumericError(source.name() + ": no radiation in 360–830 nm to render colours with");
        Lighting out{*grid, source.sample(*grid), observerOn(Observer::Cie1931TwoDegree, *grid), 0.0, {}};
        const XYZ raw = integrate(out.spd, out.cmf, grid->stepNm);
        if (!(raw.Y > 0))
            throw NumericError(source.name() + ": no visible radiation to render colours with");
        out.k = 1.0 / raw.Y;
        out.white = {raw.X * out.k, 1.0, raw.Z * out.k};
        return out;
    };
    const Lighting underLamp = lighting(lamp), underReference = lighting(reference);
    auto seen = [&](const Lighting& light, const Spectrum& reflectance) {
        std::vector<double> product = reflectance.sample(light.grid, Interpolation::Linear);
        for (std::size_t i = 0; i < product.size(); ++i)
            product[i] *= light.spd[i];
        const XYZ raw = integrate(product, light.cmf, light.grid.stepNm);
        return adaptBradford({raw.X * light.k, raw.Y * light.k, raw.Z * light.k}, light.white, d65);
    };
    std::vector<RenderedColour> out;
    for (const auto& colour : colours)
    {
        RenderedColour r;
        r.id = colour.id;
        r.name = colour.name;
        const XYZ lampXyz = seen(underLamp, colour.reflectance);
        const XYZ referenceXyz = seen(underReference, colour.reflectance);
        r.underLamp = {100.0 * lampXyz.X, 100.0 * lampXyz.Y, 100.0 * lampXyz.Z};
        r.underReference = {100.0 * referenceXyz.X, 100.0 * referenceXyz.Y, 100.0 * referenceXyz.Z};
        r.labLamp = xyzToLab(r.underLamp, d65Lab);
        r.labReference = xyzToLab(r.underReference, d65Lab);
        r.srgbLamp = xyzToSrgb(lampXyz);
        r.srgbReference = xyzToSrgb(referenceXyz);
        r.deltaE00 = ciede2000(r.labReference, r.labLamp);
        out.push_back(std::move(r));
    }
    return out;
}

} // namespace verstak::lamps
