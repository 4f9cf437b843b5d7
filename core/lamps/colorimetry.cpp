#include "lamps/colorimetry.h"

#include "common/error.h"
#include "lamps/illuminants.h"
#include "lamps/tables.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <tuple>

namespace verstak::lamps {

const ObserverSamples& observerOn(Observer observer, const WavelengthGrid& grid)
{
    static std::mutex mutex;
    static std::map<std::tuple<int, int, int, int>, ObserverSamples> cache; // nodes never move
    const auto key = std::make_tuple(static_cast<int>(observer), grid.startNm, grid.endNm, grid.stepNm);
    std::lock_guard<std::mutex> lock(mutex);
    if (const auto it = cache.find(key); it != cache.end())
        return it->second;
    const CieTable& table = observer == Observer::Cie1931TwoDegree ? cmf1931() : cmf1964();
    ObserverSamples out;
    out.x = sampleRegular(table.data[0], table.startNm, table.stepNm, grid, Interpolation::Linear);
    out.y = sampleRegular(table.data[1], table.startNm, table.stepNm, grid, Interpolation::Linear);
    out.z = sampleRegular(table.data[2], table.startNm, table.stepNm, grid, Interpolation::Linear);
    return cache.emplace(key, std::move(out)).first->second;
}

XYZ integrate(const std::vector<double>& spd, const ObserverSamples& cmf, double stepNm)
{
    XYZ sum;
    for (std::size_t i = 0; i < spd.size(); ++i)
    {
        sum.X += spd[i] * cmf.x[i];
        sum.Y += spd[i] * cmf.y[i];
        sum.Z += spd[i] * cmf.z[i];
    }
    return {sum.X * stepNm, sum.Y * stepNm, sum.Z * stepNm};
}

namespace {

/// analysisGrid(source) limited to the range of the colour-matching functions.
WavelengthGrid cmfGrid(const Spectrum& source)
{
    const auto grid = intersect(analysisGrid(source), 360, 830);
    if (!grid)
        throw NumericError(source.name() + ": the spectrum lies outside 360–830 nm, where the CIE observers are defined");
    return *grid;
}

} // namespace

XYZ tristimulus(const Spectrum& source, Observer observer)
{
    const WavelengthGrid grid = cmfGrid(source);
    const XYZ raw = integrate(source.sample(grid), observerOn(observer, grid), grid.stepNm);
    if (!(raw.Y > 0) || !std::isfinite(raw.X + raw.Y + raw.Z))
        throw NumericError((source.name().empty() ? std::string("spectrum") : source.name()) +
                           ": no visible radiation (Σ S·ȳ·Δλ is not positive), so there is no colour to compute");
    const double k = 100.0 / raw.Y;
    return {raw.X * k, 100.0, raw.Z * k};
}

Chromaticity chromaticity(const XYZ& xyz)
{
    const double sum = xyz.X + xyz.Y + xyz.Z;
    return {xyz.X / sum, xyz.Y / sum};
}

UV uv1960(const XYZ& xyz)
{
    const double d = xyz.X + 15.0 * xyz.Y + 3.0 * xyz.Z;
    return {4.0 * xyz.X / d, 6.0 * xyz.Y / d};
}

UV uvPrime1976(const XYZ& xyz)
{
    const double d = xyz.X + 15.0 * xyz.Y + 3.0 * xyz.Z;
    return {4.0 * xyz.X / d, 9.0 * xyz.Y / d};
}

UV xyToUv1960(const Chromaticity& xy)
{
    const double d = -2.0 * xy.x + 12.0 * xy.y + 3.0;
    return {4.0 * xy.x / d, 6.0 * xy.y / d};
}

Chromaticity uv1960ToXy(const UV& uv)
{
    const double d = 2.0 * uv.u - 8.0 * uv.v + 4.0;
    return {3.0 * uv.u / d, 2.0 * uv.v / d};
}

namespace {

/// The 2° CMF at 1 nm over 360–830 nm with the wavelengths in metres, for Planck sums.
struct PlanckKernel
{
    std::vector<double> lambda, x, y, z;
    PlanckKernel()
    {
        const CieTable& t = cmf1931();
        for (std::size_t i = 0; i < t.rows(); ++i)
        {
            lambda.push_back((t.startNm + static_cast<int>(i) * t.stepNm) * 1e-9);
            x.push_back(t.data[0][i]);
            y.push_back(t.data[1][i]);
            z.push_back(t.data[2][i]);
        }
    }
};

const PlanckKernel& planckKernel()
{
    static const PlanckKernel kernel;
    return kernel;
}

struct PlanckEntry
{
    double T;
    UV uv;
};

/// The fine Planckian table: T_k = 1000 K · 1.0005^k up to 100000 K (9213 entries,
/// 0.05 % steps), computed once. On this spacing the triangular and parabolic solutions
/// of Ohno's method are within 0.01 K of the exact CCT, so no cascade and no empirical
/// correction factor are needed.
constexpr double kTableRatio = 1.0005;
const std::vector<PlanckEntry>& planckTable()
{
    static const std::vector<PlanckEntry> table = [] {
        std::vector<PlanckEntry> entries;
        for (double T = 1000.0; T < 100000.0 * kTableRatio; T *= kTableRatio)
            entries.push_back({T, planckianUv(T)});
        return entries;
    }();
    return table;
}

double squaredDistance(const UV& a, const UV& b)
{
    return (a.u - b.u) * (a.u - b.u) + (a.v - b.v) * (a.v - b.v);
}

double distance(const UV& a, const UV& b)
{
    return std::sqrt(squaredDistance(a, b));
}

} // namespace

UV planckianUv(double temperatureK)
{
    const PlanckKernel& k = planckKernel();
    double X = 0.0, Y = 0.0, Z = 0.0;
    for (std::size_t i = 0; i < k.lambda.size(); ++i)
    {
        const double l = k.lambda[i];
        const double l2 = l * l;
        const double m = 1.0 / (l2 * l2 * l * std::expm1(kSecondRadiationConstant / (l * temperatureK)));
        X += m * k.x[i];
        Y += m * k.y[i];
        Z += m * k.z[i];
    }
    return uv1960({X, Y, Z});
}

std::optional<CctDuv> cctOhno2013(const UV& uv)
{
    if (!std::isfinite(uv.u) || !std::isfinite(uv.v))
        return std::nullopt;
    const auto& table = planckTable();
    // Nearest table entry: a coarse pass over every 32nd entry (1.6 % steps, where the
    // distance is already unimodal around the minimum), then the neighbourhood.
    constexpr std::size_t kStride = 32;
    std::size_t coarse = 0;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < table.size(); i += kStride)
        if (const double d = squaredDistance(uv, table[i].uv); d < best)
        {
            best = d;
            coarse = i;
        }
    std::size_t nearest = coarse;
    const std::size_t from = coarse > kStride ? coarse - kStride : 0;
    const std::size_t to = std::min(table.size() - 1, coarse + kStride);
    for (std::size_t i = from; i <= to; ++i)
        if (const double d = squaredDistance(uv, table[i].uv); d < best)
        {
            best = d;
            nearest = i;
        }
    if (nearest == 0 || nearest + 1 == table.size())
        return std::nullopt;

    const PlanckEntry& lower = table[nearest - 1];
    const PlanckEntry& middle = table[nearest];
    const PlanckEntry& upper = table[nearest + 1];
    const double d0 = distance(uv, lower.uv), d1 = distance(uv, middle.uv), d2 = distance(uv, upper.uv);
    // Triangular solution (Ohno 2014, LEUKOS 10(1), eq. 4–7).
    const double l = distance(lower.uv, upper.uv);
    const double x = (d0 * d0 - d2 * d2 + l * l) / (2.0 * l);
    const double Tx = lower.T + (upper.T - lower.T) * x / l;
    const double vx = lower.uv.v + (upper.uv.v - lower.uv.v) * x / l;
    const double sign = uv.v - vx >= 0.0 ? 1.0 : -1.0;
    const double duvTriangular = sign * std::sqrt(std::max(0.0, d0 * d0 - x * x));
    if (std::abs(duvTriangular) < 0.002)
        return CctDuv{Tx, duvTriangular};

    // Parabolic solution (Ohno 2014 eq. 8–12) for points farther from the locus.
    const double T0 = lower.T, T1 = middle.T, T2 = upper.T;
    const double X = (T2 - T1) * (T0 - T2) * (T1 - T0);
    const double a = (T0 * (d2 - d1) + T1 * (d0 - d2) + T2 * (d1 - d0)) / X;
    const double b = -(T0 * T0 * (d2 - d1) + T1 * T1 * (d0 - d2) + T2 * T2 * (d1 - d0)) / X;
    const double c = -(d0 * (T2 - T1) * T1 * T2 + d1 * (T0 - T2) * T0 * T2 + d2 * (T1 - T0) * T0 * T1) / X;
    const double Tp = -b / (2.0 * a);
    return CctDuv{Tp, sign * (a * Tp * Tp + b * Tp + c)};
}

std::vector<UV> isotemperatureLine(double temperatureK, double extent, int points)
{
    const UV centre = planckianUv(temperatureK);
    const UV before = planckianUv(temperatureK * (1.0 - 1e-4));
    const UV after = planckianUv(temperatureK * (1.0 + 1e-4));
    const double du = after.u - before.u, dv = after.v - before.v;
    const double norm = std::hypot(du, dv);
    // Normal pointing to positive Duv (above the locus, towards larger v).
    double nu = -dv / norm, nv = du / norm;
    if (nv < 0)
    {
        nu = -nu;
        nv = -nv;
    }
    std::vector<UV> line;
    for (int k = 0; k < points; ++k)
    {
        const double duv = -extent + 2.0 * extent * k / (points - 1);
        line.push_back({centre.u + duv * nu, centre.v + duv * nv});
    }
    return line;
}

const std::vector<LocusPoint>& spectralLocus()
{
    static const std::vector<LocusPoint> locus = [] {
        const CieTable& t = cmf1931();
        std::vector<LocusPoint> points;
        for (std::size_t i = 0; i < t.rows(); ++i)
        {
            const XYZ xyz{t.data[0][i], t.data[1][i], t.data[2][i]};
            points.push_back({static_cast<double>(t.startNm + static_cast<int>(i) * t.stepNm), chromaticity(xyz)});
        }
        return points;
    }();
    return locus;
}

Chromaticity whitePointChromaticity(WhitePoint white)
{
    if (white == WhitePoint::E)
        return {1.0 / 3.0, 1.0 / 3.0};
    static const Chromaticity d65 = chromaticity(tristimulus(illuminantD65()));
    return d65;
}

std::string whitePointName(WhitePoint white)
{
    return white == WhitePoint::E ? "E (equal energy, x = y = 1/3)" : "D65 (CIE daylight 6504 K)";
}

std::optional<WhitePoint> parseWhitePoint(const std::string& text)
{
    std::string lower;
    for (char c : text)
        lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (lower == "e")
        return WhitePoint::E;
    if (lower == "d65")
        return WhitePoint::D65;
    return std::nullopt;
}

namespace {

struct RayHit
{
    double t;        ///< along the ray, in units of |direction|
    double s;        ///< along the segment, 0…1
};

/// Where the ray origin + t·direction (t > 0) crosses the segment a→b, if it does.
std::optional<RayHit> raySegment(const Chromaticity& origin, double dx, double dy, const Chromaticity& a,
                                 const Chromaticity& b)
{
    const double ex = b.x - a.x, ey = b.y - a.y;
    const double det = dx * (-ey) - dy * (-ex);
    if (std::abs(det) < 1e-300)
        return std::nullopt;
    const double rx = a.x - origin.x, ry = a.y - origin.y;
    const double t = (rx * (-ey) - ry * (-ex)) / det;
    const double s = (dx * ry - dy * rx) / det;
    constexpr double slack = 1e-12;
    if (t <= 0.0 || s < -slack || s > 1.0 + slack)
        return std::nullopt;
    return RayHit{t, std::clamp(s, 0.0, 1.0)};
}

struct LocusHit
{
    double t;
    double wavelengthNm; ///< NaN-free: only meaningful when onPurpleLine is false
    bool onPurpleLine;
    Chromaticity point;
};

std::optional<LocusHit> firstBoundaryHit(const Chromaticity& origin, double dx, double dy)
{
    const auto& locus = spectralLocus();
    std::optional<LocusHit> best;
    auto consider = [&](const RayHit& hit, double wavelength, bool purple) {
        if (!best || hit.t < best->t - 1e-12)
            best = LocusHit{hit.t, wavelength, purple, {origin.x + hit.t * dx, origin.y + hit.t * dy}};
    };
    for (std::size_t i = 0; i + 1 < locus.size(); ++i)
        if (const auto hit = raySegment(origin, dx, dy, locus[i].xy, locus[i + 1].xy))
            consider(*hit, locus[i].wavelengthNm + hit->s * (locus[i + 1].wavelengthNm - locus[i].wavelengthNm), false);
    if (const auto hit = raySegment(origin, dx, dy, locus.back().xy, locus.front().xy))
        consider(*hit, 0.0, true);
    return best;
}

} // namespace

DominantWavelength dominantWavelength(const Chromaticity& sample, const Chromaticity& white)
{
    const double dx = sample.x - white.x, dy = sample.y - white.y;
    const double separation = std::hypot(dx, dy);
    if (separation < 1e-9)
        throw NumericError("the chromaticity coincides with the white point: no dominant wavelength");
    const auto forward = firstBoundaryHit(white, dx, dy);
    if (!forward)
        throw NumericError("the chromaticity lies outside the spectral locus");
    DominantWavelength out;
    out.boundary = forward->point;
    out.purity = separation / std::hypot(forward->point.x - white.x, forward->point.y - white.y);
    if (!forward->onPurpleLine)
    {
        out.wavelengthNm = forward->wavelengthNm;
        return out;
    }
    // Towards the purple line: the complementary wavelength lies on the opposite side.
    const auto backward = firstBoundaryHit(white, -dx, -dy);
    if (!backward || backward->onPurpleLine)
        throw NumericError("no complementary wavelength found");
    out.complementary = true;
    out.wavelengthNm = backward->wavelengthNm;
    return out;
}

std::optional<double> luminousFlux(const Spectrum& source)
{
    if (!source.isAbsolute())
        return std::nullopt;
    const WavelengthGrid grid = cmfGrid(source);
    const XYZ raw = integrate(source.sample(grid), observerOn(Observer::Cie1931TwoDegree, grid), grid.stepNm);
    return kMaximumLuminousEfficacy * raw.Y;
}

} // namespace verstak::lamps
