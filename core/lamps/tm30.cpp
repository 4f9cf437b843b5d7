#include "lamps/tm30.h"

#include "common/error.h"
#include "common/output.h"
#include "lamps/cri.h"
#include "lamps/illuminants.h"
#include "lamps/tables.h"

#include <cmath>
#include <numbers>

namespace verstak::lamps {

namespace {

constexpr double kPi = std::numbers::pi;

/// CIECAM02 forward model up to J, M, h with the CIE 224 viewing conditions, for one white.
class Cam02
{
public:
    explicit Cam02(const XYZ& white)
    {
        constexpr double LA = 100.0, Yb = 20.0; // average surround: F = 1 (unused with D = 1)
        c_ = 0.69;
        Nc_ = 1.0;
        const double k = 1.0 / (5.0 * LA + 1.0);
        const double k4 = k * k * k * k;
        FL_ = 0.2 * k4 * (5.0 * LA) + 0.1 * std::pow(1.0 - k4, 2) * std::cbrt(5.0 * LA);
        n_ = Yb / white.Y;
        Nbb_ = 0.725 * std::pow(1.0 / n_, 0.2);
        z_ = 1.48 + std::sqrt(n_);
        const auto rgbW = cat02(white);
        for (int i = 0; i < 3; ++i)
            gain_[i] = white.Y / rgbW[i]; // D = 1 (CIE 224 §4.3: complete adaptation)
        const auto adapted = compress(white);
        Aw_ = achromatic(adapted);
    }

    Cam02Ucs ucs(const XYZ& sample) const
    {
        const auto rgbA = compress(sample);
        const double a = rgbA[0] - 12.0 * rgbA[1] / 11.0 + rgbA[2] / 11.0;
        const double b = (rgbA[0] + rgbA[1] - 2.0 * rgbA[2]) / 9.0;
        double h = std::atan2(b, a);
        if (h < 0)
            h += 2.0 * kPi;
        const double A = achromatic(rgbA);
        const double J = 100.0 * std::pow(A / Aw_, c_ * z_);
        const double et = 0.25 * (std::cos(h + 2.0) + 3.8);
        const double t = (50000.0 / 13.0 * Nc_ * Nbb_ * et * std::hypot(a, b)) /
                         (rgbA[0] + rgbA[1] + 21.0 / 20.0 * rgbA[2]);
        const double C = std::pow(t, 0.9) * std::sqrt(J / 100.0) * std::pow(1.64 - std::pow(0.29, n_), 0.73);
        const double M = C * std::pow(FL_, 0.25);
        // CAM02-UCS (Luo et al. 2006): c1 = 0.007, c2 = 0.0228.
        const double Jp = 1.7 * J / (1.0 + 0.007 * J);
        const double Mp = std::log1p(0.0228 * M) / 0.0228;
        return {Jp, Mp * std::cos(h), Mp * std::sin(h)};
    }

private:
    static std::array<double, 3> cat02(const XYZ& xyz)
    {
        return {0.7328 * xyz.X + 0.4296 * xyz.Y - 0.1624 * xyz.Z, -0.7036 * xyz.X + 1.6975 * xyz.Y + 0.0061 * xyz.Z,
                0.0030 * xyz.X + 0.0136 * xyz.Y + 0.9834 * xyz.Z};
    }

    /// Adapted, Hunt–Pointer–Estévez, post-adaptation compressed responses R'a G'a B'a.
    std::array<double, 3> compress(const XYZ& xyz) const
    {
        const auto rgb = cat02(xyz);
        const std::array<double, 3> rgbC = {gain_[0] * rgb[0], gain_[1] * rgb[1], gain_[2] * rgb[2]};
        // M_HPE · M_CAT02⁻¹, precomputed.
        static constexpr double M[3][3] = {{0.7409792, 0.2180250, 0.0410058},
                                           {0.2853532, 0.6242014, 0.0904454},
                                           {-0.0096280, -0.0056980, 1.0153260}};
        std::array<double, 3> out{};
        for (int i = 0; i < 3; ++i)
        {
            const double p = M[i][0] * rgbC[0] + M[i][1] * rgbC[1] + M[i][2] * rgbC[2];
            const double f = std::pow(FL_ * std::abs(p) / 100.0, 0.42);
            out[i] = std::copysign(400.0 * f / (27.13 + f), p) + 0.1;
        }
        return out;
    }

    double achromatic(const std::array<double, 3>& rgbA) const
    {
        return (2.0 * rgbA[0] + rgbA[1] + rgbA[2] / 20.0 - 0.305) * Nbb_;
    }

    double c_, Nc_, FL_, n_, Nbb_, z_, Aw_;
    std::array<double, 3> gain_{};
};

double fidelityOf(double deltaE)
{
    // CIE 224:2017 eq. (4.10)–(4.11): scale factor 6.73, then the log transform that
    // keeps Rf positive.
    return 10.0 * std::log(std::exp((100.0 - 6.73 * deltaE) / 10.0) + 1.0);
}

double polygonArea(const std::array<Tm30HueBin, 16>& bins, bool test)
{
    double area = 0.0;
    for (std::size_t i = 0; i < bins.size(); ++i)
    {
        const auto& p = bins[i];
        const auto& q = bins[(i + 1) % bins.size()];
        const double px = test ? p.testA : p.referenceA, py = test ? p.testB : p.referenceB;
        const double qx = test ? q.testA : q.referenceA, qy = test ? q.testB : q.referenceB;
        area += 0.5 * (px * qy - py * qx);
    }
    return area;
}

} // namespace

Cam02Ucs xyzToCam02Ucs(const XYZ& sample, const XYZ& white)
{
    return Cam02(white).ucs(sample);
}

Spectrum tm30ReferenceIlluminant(double cctK, const WavelengthGrid& grid)
{
    if (cctK < 4000.0)
        return planckian(cctK, grid);
    if (cctK > 25000.0)
        throw NumericError("CCT " + formatNumber(cctK, 6) +
                           " K is above 25000 K, where CIE daylight (the TM-30 reference) is not defined");
    const Spectrum day = daylight(cctK, grid, false);
    if (cctK > 5000.0)
        return day;
    // 4000–5000 K: both normalised to the same Y (CIE 1931) before mixing, so the blend
    // is not biased towards the brighter one.
    const Spectrum black = planckian(cctK, grid);
    const ObserverSamples& cmf = observerOn(Observer::Cie1931TwoDegree, grid);
    const double yBlack = integrate(black.values(), cmf, grid.stepNm).Y;
    const double yDay = integrate(day.values(), cmf, grid.stepNm).Y;
    const double m = (cctK - 4000.0) / 1000.0;
    std::vector<double> values(grid.size());
    for (std::size_t i = 0; i < values.size(); ++i)
        values[i] = (1.0 - m) * black.values()[i] / yBlack + m * day.values()[i] / yDay;
    return Spectrum::onGrid(grid, std::move(values), SpectrumUnit::Relative,
                            "Planckian/CIE daylight mix " + formatNumber(100.0 * m, 3) + " % daylight at " +
                                formatNumber(cctK, 5) + " K");
}

Tm30Result tm30(const Spectrum& test)
{
    const auto gridOpt = intersect(analysisGrid(test), 380, 780);
    if (!gridOpt)
        throw NumericError(test.name() + ": the spectrum does not reach into 380–780 nm");
    const WavelengthGrid grid = *gridOpt;
    Tm30Result result;
    result.stepNm = grid.stepNm;

    const std::vector<double> spdTest = test.sample(grid);
    const XYZ raw2 = integrate(spdTest, observerOn(Observer::Cie1931TwoDegree, grid), grid.stepNm);
    if (!(raw2.Y > 0))
        throw NumericError(test.name() + ": no visible radiation in 380–780 nm");
    const auto cct = cctOhno2013(uv1960(raw2));
    if (!cct)
        throw NumericError(test.name() + ": the CCT is outside 1000–100000 K, so TM-30 has no reference illuminant");
    result.cctK = cct->cctK;
    result.duv = cct->duv;
    const Spectrum reference = tm30ReferenceIlluminant(cct->cctK, grid);
    result.reference = reference.name();
    const std::vector<double>& spdReference = reference.values();

    const ObserverSamples& cmf10 = observerOn(Observer::Cie1964TenDegree, grid);
    const CieTable& ces = ces99(grid.stepNm);
    const std::size_t offset = static_cast<std::size_t>((grid.startNm - ces.startNm) / ces.stepNm);

    auto colours = [&](const std::vector<double>& spd) {
        const XYZ whiteRaw = integrate(spd, cmf10, grid.stepNm);
        const double k = 100.0 / whiteRaw.Y;
        const XYZ white{whiteRaw.X * k, 100.0, whiteRaw.Z * k};
        const Cam02 model(white);
        // S(λ)·x̄10(λ) etc. once, then one pass per sample.
        const std::size_t n = spd.size();
        std::vector<double> sx(n), sy(n), sz(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            sx[i] = spd[i] * cmf10.x[i];
            sy[i] = spd[i] * cmf10.y[i];
            sz[i] = spd[i] * cmf10.z[i];
        }
        std::vector<Cam02Ucs> out(99);
        for (std::size_t s = 0; s < 99; ++s)
        {
            const double* rho = ces.data[s].data() + offset;
            double X = 0.0, Y = 0.0, Z = 0.0;
            for (std::size_t i = 0; i < n; ++i)
            {
                X += rho[i] * sx[i];
                Y += rho[i] * sy[i];
                Z += rho[i] * sz[i];
            }
            const double scale = k * grid.stepNm;
            out[s] = model.ucs({X * scale, Y * scale, Z * scale});
        }
        return out;
    };
    const auto underTest = colours(spdTest);
    const auto underReference = colours(spdReference);

    std::array<double, 99> deltaE{};
    std::array<double, 16> binDeltaE{};
    double sum = 0.0;
    for (std::size_t s = 0; s < 99; ++s)
    {
        const auto& t = underTest[s];
        const auto& r = underReference[s];
        deltaE[s] = std::sqrt((t.J - r.J) * (t.J - r.J) + (t.a - r.a) * (t.a - r.a) + (t.b - r.b) * (t.b - r.b));
        sum += deltaE[s];
        result.sampleFidelity[s] = fidelityOf(deltaE[s]);
        // Hue bins by the reference hue angle (TM-30-20 §4.5): bin j covers [22.5 j, 22.5 (j + 1))°.
        double h = std::atan2(r.b, r.a);
        if (h < 0)
            h += 2.0 * kPi;
        const auto j = std::min<std::size_t>(15, static_cast<std::size_t>(h / (2.0 * kPi / 16.0)));
        auto& bin = result.bins[j];
        ++bin.samples;
        bin.testA += t.a;
        bin.testB += t.b;
        bin.referenceA += r.a;
        bin.referenceB += r.b;
        binDeltaE[j] += deltaE[s];
    }
    result.Rf = fidelityOf(sum / 99.0);
    for (std::size_t j = 0; j < 16; ++j)
    {
        auto& bin = result.bins[j];
        if (bin.samples == 0)
            throw NumericError("TM-30 hue bin " + std::to_string(j + 1) + " has no sample under the reference");
        const double n = bin.samples;
        bin.testA /= n;
        bin.testB /= n;
        bin.referenceA /= n;
        bin.referenceB /= n;
        bin.fidelity = fidelityOf(binDeltaE[j] / n);
        // Local chroma and hue shifts along and across the bin's bisecting angle
        // (TM-30-20 §4.7, eq. 4.23–4.24).
        const double theta = (22.5 * static_cast<double>(j) + 11.25) * kPi / 180.0;
        const double norm = std::hypot(bin.referenceA, bin.referenceB);
        const double da = bin.testA - bin.referenceA, db = bin.testB - bin.referenceB;
        bin.chromaShift = (da * std::cos(theta) + db * std::sin(theta)) / norm;
        bin.hueShift = (-da * std::sin(theta) + db * std::cos(theta)) / norm;
    }
    result.Rg = 100.0 * polygonArea(result.bins, true) / polygonArea(result.bins, false);
    return result;
}

ColourVectorGraphic colourVectorGraphic(const Tm30Result& result)
{
    ColourVectorGraphic graphic;
    for (const auto& bin : result.bins)
    {
        const double norm = std::hypot(bin.referenceA, bin.referenceB);
        const double c = bin.referenceA / norm, s = bin.referenceB / norm;
        graphic.referenceX.push_back(c);
        graphic.referenceY.push_back(s);
        graphic.testX.push_back(c + (bin.testA - bin.referenceA) / norm);
        graphic.testY.push_back(s + (bin.testB - bin.referenceB) / norm);
    }
    return graphic;
}

} // namespace verstak::lamps
