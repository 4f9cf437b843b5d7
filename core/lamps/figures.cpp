#include "lamps/figures.h"

#include "common/error.h"
#include "lamps/tables.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace verstak::lamps {

namespace {

const char* const kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2", "#17becf"};

std::string colourFor(std::size_t index)
{
    return kPalette[index % (sizeof kPalette / sizeof kPalette[0])];
}

std::string fixed(double value, int decimals)
{
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
    return buffer;
}

std::string orDash(const std::optional<double>& value, int decimals)
{
    return value ? fixed(*value, decimals) : "—";
}

/// "F2 · B 19 % G 50 % R 29 % FR 2 %": the photon shares of the 400–780 nm flux.
std::string labelWithFractions(const LampAnalysis& lamp)
{
    std::string label = lampLabel(lamp);
    if (!lamp.photon)
        return label;
    static const char* const shortNames[4] = {"B", "G", "R", "FR"};
    label += " ·";
    for (std::size_t b = 0; b < 4; ++b)
        label += std::string(" ") + shortNames[b] + " " + fixed(100.0 * lamp.photon->bandFraction[b], 0) + " %";
    return label;
}

} // namespace

std::string lampLabel(const LampAnalysis& lamp)
{
    return lamp.spectrum.name().empty() ? "lamp" : lamp.spectrum.name();
}

void requireFinite(const Figure& figure)
{
    for (const auto& series : figure.series)
    {
        if (series.x.size() != series.y.size())
            throw NumericError(figure.id + ": series '" + series.name + "' has " + std::to_string(series.x.size()) +
                               " x but " + std::to_string(series.y.size()) + " y values");
        for (std::size_t i = 0; i < series.x.size(); ++i)
            if (!std::isfinite(series.x[i]) || !std::isfinite(series.y[i]))
                throw NumericError(figure.id + ": series '" + series.name + "' has a non-finite value at point " +
                                   std::to_string(i));
    }
}

Figure spectrumFigure(const std::vector<const LampAnalysis*>& lamps)
{
    Figure figure{"spectrum", "Spectral power distribution (peak = 1) and CIE 1931 colour-matching functions",
                  "wavelength λ, nm", "relative spectral power", {}, false, false};
    const CieTable& cmf = cmf1931();
    const double zMax = *std::max_element(cmf.data[2].begin(), cmf.data[2].end());
    const char* const names[3] = {"x̄(λ) / max z̄", "ȳ(λ) / max z̄", "z̄(λ) / max z̄"};
    const char* const colours[3] = {"#c44e52", "#55a868", "#4c72b0"};
    for (std::size_t c = 0; c < 3; ++c)
    {
        Series series{names[c], {}, {}, colours[c], true, false};
        for (std::size_t i = 0; i < cmf.rows(); ++i)
        {
            series.x.push_back(cmf.startNm + static_cast<double>(i) * cmf.stepNm);
            series.y.push_back(cmf.data[c][i] / zMax);
        }
        figure.series.push_back(std::move(series));
    }
    for (std::size_t k = 0; k < lamps.size(); ++k)
    {
        const Spectrum& s = lamps[k]->spectrum;
        const double peak = s.maxValue();
        Series series{labelWithFractions(*lamps[k]), s.wavelengths(), {}, colourFor(k), false, false};
        for (double v : s.values())
            series.y.push_back(v / peak);
        figure.series.push_back(std::move(series));
    }
    requireFinite(figure);
    return figure;
}

bool anyAbsolute(const std::vector<const LampAnalysis*>& lamps)
{
    return std::any_of(lamps.begin(), lamps.end(), [](const LampAnalysis* a) { return a->spectrum.isAbsolute(); });
}

namespace {

/// One series per absolute lamp (in the lamps' colours), values from `value(W/nm, λ)`.
template <typename Value>
Figure absoluteFigure(const std::vector<const LampAnalysis*>& lamps, Figure figure, Value value)
{
    for (std::size_t k = 0; k < lamps.size(); ++k)
    {
        const Spectrum& s = lamps[k]->spectrum;
        if (!s.isAbsolute())
            continue;
        Series series{labelWithFractions(*lamps[k]), s.wavelengths(), {}, colourFor(k), false, false};
        for (std::size_t i = 0; i < s.size(); ++i)
            series.y.push_back(value(s.values()[i], s.wavelengths()[i]));
        figure.series.push_back(std::move(series));
    }
    requireFinite(figure);
    return figure;
}

} // namespace

Figure absoluteSpectrumFigure(const std::vector<const LampAnalysis*>& lamps)
{
    return absoluteFigure(lamps,
                          {"spectrum_absolute", "Spectral radiant flux of the lamps with an absolute spectrum",
                           "wavelength λ, nm", "Φe,λ, W/nm", {}, false, false},
                          [](double watts, double) { return watts; });
}

Figure photonSpectrumFigure(const std::vector<const LampAnalysis*>& lamps)
{
    return absoluteFigure(lamps,
                          {"photon_spectrum", "Spectral photon flux of the lamps with an absolute spectrum", "wavelength λ, nm",
                           "photon flux, µmol s⁻¹ nm⁻¹", {}, false, false},
                          [](double watts, double nm) { return spectralPhotonFlux(watts, nm); });
}

Table photonTable(const std::vector<const LampAnalysis*>& lamps)
{
    // Headers without digits, so that the GUI can translate them (the ranges are in the README
    // and the summary table).
    Table table{"photosynthetic",
                "Photosynthetic photon quantities (PPF: the photon flux of the PAR range)",
                {"lamp", "PPF, µmol/s", "B : G : R : FR, %", "PPF efficacy, µmol/J", "PPFD per klx, µmol m⁻² s⁻¹",
                 "flux, lm", "efficacy, lm/W", "Ra"},
                {},
                true};
    for (const auto* lamp : lamps)
    {
        std::vector<std::string> row = {lampLabel(*lamp)};
        const PhotonQuantities* q = lamp->photon ? &*lamp->photon : nullptr;
        row.push_back(q ? orDash(q->ppfUmolPerS, 2) : "—");
        std::string shares = "—";
        if (q)
        {
            shares.clear();
            for (std::size_t b = 0; b < 4; ++b)
                shares += (b ? " : " : "") + fixed(100.0 * q->bandFraction[b], 1);
        }
        row.push_back(shares);
        row.push_back(q ? orDash(q->ppfEfficacyUmolPerJ, 3) : "—");
        row.push_back(q ? orDash(q->ppfdPerKlx, 2) : "—");
        row.push_back(orDash(lamp->fluxLm, 1));
        row.push_back(orDash(lamp->efficacyLmPerW, 2));
        row.push_back(lamp->cri ? fixed(lamp->cri->Ra, 1) : "—");
        table.rows.push_back(std::move(row));
    }
    return table;
}

Figure criBarsFigure(const std::vector<const LampAnalysis*>& lamps)
{
    Figure figure{"cri_bars", "CIE 13.3 special colour rendering indices R1…R14", "test colour sample i", "Ri", {},
                  false, false};
    std::vector<const LampAnalysis*> withCri;
    for (const auto* lamp : lamps)
        if (lamp->cri)
            withCri.push_back(lamp);
    const double groupWidth = 0.8;
    const double barWidth = withCri.empty() ? groupWidth : groupWidth / static_cast<double>(withCri.size());
    for (std::size_t k = 0; k < withCri.size(); ++k)
    {
        const auto& R = withCri[k]->cri->R;
        // One outline polyline per lamp: along R = 0 between bars, up, across, down.
        Series bars{lampLabel(*withCri[k]) + " (Ra " + fixed(withCri[k]->cri->Ra, 1) + ")", {}, {}, colourFor(k), false,
                    false};
        // The markers repeat the bars' values: unnamed, so the legend has one entry per lamp.
        Series values{"", {}, {}, colourFor(k), false, true};
        for (std::size_t i = 0; i < R.size(); ++i)
        {
            const double left = static_cast<double>(i + 1) - groupWidth / 2 + barWidth * static_cast<double>(k);
            const double right = left + barWidth;
            bars.x.insert(bars.x.end(), {left, left, right, right});
            bars.y.insert(bars.y.end(), {0.0, R[i], R[i], 0.0});
            values.x.push_back(0.5 * (left + right));
            values.y.push_back(R[i]);
        }
        figure.series.push_back(std::move(bars));
        figure.series.push_back(std::move(values));
    }
    requireFinite(figure);
    return figure;
}

Figure chromaticityFigure(const std::vector<const LampAnalysis*>& lamps)
{
    Figure figure{"chromaticity", "CIE 1931 chromaticity diagram", "x", "y", {}, true, false};
    Series locus{"spectral locus 360–830 nm and purple line", {}, {}, "#000000", false, false};
    for (const auto& point : spectralLocus())
    {
        locus.x.push_back(point.xy.x);
        locus.y.push_back(point.xy.y);
    }
    locus.x.push_back(spectralLocus().front().xy.x);
    locus.y.push_back(spectralLocus().front().xy.y);
    figure.series.push_back(std::move(locus));

    Series wavelengths{"locus 400, 450, …, 700 nm", {}, {}, "#000000", false, true};
    for (const auto& point : spectralLocus())
        if (static_cast<int>(point.wavelengthNm) % 50 == 0 && point.wavelengthNm >= 400 && point.wavelengthNm <= 700)
        {
            wavelengths.x.push_back(point.xy.x);
            wavelengths.y.push_back(point.xy.y);
        }
    figure.series.push_back(std::move(wavelengths));

    Series planck{"Planckian locus 1000–20000 K", {}, {}, "#7f7f7f", false, false};
    for (int k = 0; k <= 120; ++k)
    {
        const double T = 1000.0 * std::pow(20.0, k / 120.0);
        const Chromaticity xy = uv1960ToXy(planckianUv(T));
        planck.x.push_back(xy.x);
        planck.y.push_back(xy.y);
    }
    figure.series.push_back(std::move(planck));
    // All isotemperature lines in one series (one legend entry): each line is drawn
    // centre → +0.05 → −0.05 → centre, and the path then follows the Planckian locus
    // itself to the next temperature, so the connecting pieces lie on the locus.
    const std::vector<double> isotemperatures = {2000.0, 2500.0, 3000.0, 4000.0, 5000.0, 6500.0, 10000.0, 20000.0};
    Series iso{"isotemperature lines 2000, 2500, 3000, 4000, 5000, 6500, 10000, 20000 K (Duv ±0.05)", {}, {}, "#b0b0b0",
               true, false};
    auto addUv = [&](const UV& uv) {
        const Chromaticity xy = uv1960ToXy(uv);
        iso.x.push_back(xy.x);
        iso.y.push_back(xy.y);
    };
    for (std::size_t k = 0; k < isotemperatures.size(); ++k)
    {
        const double T = isotemperatures[k];
        const auto line = isotemperatureLine(T, 0.05, 3); // −0.05, 0, +0.05
        addUv(line[1]);
        addUv(line[2]);
        addUv(line[0]);
        addUv(line[1]);
        if (k + 1 < isotemperatures.size())
            for (int step = 1; step < 10; ++step)
                addUv(planckianUv(T * std::pow(isotemperatures[k + 1] / T, step / 10.0)));
    }
    figure.series.push_back(std::move(iso));
    if (!lamps.empty())
    {
        const Chromaticity white = whitePointChromaticity(lamps.front()->white);
        figure.series.push_back(Series{"white point " + whitePointName(lamps.front()->white), {white.x}, {white.y},
                                       "#000000", false, true});
        for (std::size_t k = 0; k < lamps.size(); ++k)
        {
            const LampAnalysis& lamp = *lamps[k];
            if (lamp.dominant)
            {
                const Chromaticity w = whitePointChromaticity(lamp.white);
                const std::string what = lamp.dominant->complementary ? "complementary λc " : "dominant λd ";
                figure.series.push_back(Series{lampLabel(lamp) + ": " + what + fixed(lamp.dominant->wavelengthNm, 1) +
                                                   " nm",
                                               {w.x, lamp.dominant->boundary.x},
                                               {w.y, lamp.dominant->boundary.y},
                                               colourFor(k),
                                               true,
                                               false});
            }
            figure.series.push_back(Series{lampLabel(lamp) + " (x " + fixed(lamp.xy.x, 4) + ", y " + fixed(lamp.xy.y, 4) +
                                               ")",
                                           {lamp.xy.x},
                                           {lamp.xy.y},
                                           colourFor(k),
                                           false,
                                           true});
        }
    }
    requireFinite(figure);
    return figure;
}

Figure colourVectorFigure(const std::vector<const LampAnalysis*>& lamps, const std::string& id)
{
    Figure figure{id, "TM-30-20 colour vector graphic (reference = unit circle)", "a' / C'ref (normalised)",
                  "b' / C'ref (normalised)", {}, true, false};
    Series circle{"reference", {}, {}, "#000000", false, false};
    for (int k = 0; k <= 96; ++k)
    {
        const double t = 2.0 * std::numbers::pi * k / 96.0;
        circle.x.push_back(std::cos(t));
        circle.y.push_back(std::sin(t));
    }
    figure.series.push_back(std::move(circle));
    for (std::size_t k = 0; k < lamps.size(); ++k)
    {
        if (!lamps[k]->tm30)
            continue;
        const auto graphic = colourVectorGraphic(*lamps[k]->tm30);
        Series polygon{lampLabel(*lamps[k]) + " (Rf " + fixed(lamps[k]->tm30->Rf, 1) + ", Rg " +
                           fixed(lamps[k]->tm30->Rg, 1) + ")",
                       graphic.testX, graphic.testY, colourFor(k), false, false};
        polygon.x.push_back(graphic.testX.front());
        polygon.y.push_back(graphic.testY.front());
        figure.series.push_back(std::move(polygon));
        // Bin markers and shift arrows belong to the polygon's legend entry (unnamed).
        figure.series.push_back(Series{"", graphic.testX, graphic.testY, colourFor(k), false, true});
        // The shift arrows reference → test of all bins in one dashed series: out to the
        // test point and back, then along the 16-gon of reference points (which lies on
        // the circle within 2 %) to the next bin.
        Series shifts{"", {}, {}, colourFor(k), true, false};
        for (std::size_t j = 0; j <= graphic.testX.size(); ++j)
        {
            const std::size_t b = j % graphic.testX.size();
            shifts.x.push_back(graphic.referenceX[b]);
            shifts.y.push_back(graphic.referenceY[b]);
            if (j == graphic.testX.size())
                break;
            shifts.x.insert(shifts.x.end(), {graphic.testX[b], graphic.referenceX[b]});
            shifts.y.insert(shifts.y.end(), {graphic.testY[b], graphic.referenceY[b]});
        }
        figure.series.push_back(std::move(shifts));
    }
    requireFinite(figure);
    return figure;
}

Table summaryTable(const LampAnalysis& lamp)
{
    Table table{"summary", "Summary — " + lampLabel(lamp), {"quantity", "value", "method / note"}, {}, true};
    auto row = [&](std::string name, std::string value, std::string note) {
        table.rows.push_back({std::move(name), std::move(value), std::move(note)});
    };
    row("X, Y, Z", fixed(lamp.xyz.X, 3) + ", " + fixed(lamp.xyz.Y, 3) + ", " + fixed(lamp.xyz.Z, 3),
        "CIE 1931 2°, Y normalised to 100");
    row("x, y", fixed(lamp.xy.x, 5) + ", " + fixed(lamp.xy.y, 5), "CIE 1931");
    row("u, v", fixed(lamp.uv.u, 5) + ", " + fixed(lamp.uv.v, 5), "CIE 1960 UCS");
    row("u', v'", fixed(lamp.uvPrime.u, 5) + ", " + fixed(lamp.uvPrime.v, 5), "CIE 1976 UCS");
    row("CCT", lamp.cct ? fixed(lamp.cct->cctK, 1) + " K" : "—", "Ohno 2013 (fine Planckian table, triangular/parabolic)");
    row("Duv", lamp.cct ? fixed(lamp.cct->duv, 5) : "—", "> 0 above the Planckian locus");
    if (lamp.dominant)
        row(lamp.dominant->complementary ? "complementary wavelength" : "dominant wavelength",
            fixed(lamp.dominant->wavelengthNm, 1) + " nm", "against " + whitePointName(lamp.white));
    else
        row("dominant wavelength", "—", "against " + whitePointName(lamp.white));
    row("excitation purity", lamp.dominant ? fixed(lamp.dominant->purity, 4) : "—", "CIE 015:2018 §9.2");
    row("Ra", lamp.cri ? fixed(lamp.cri->Ra, 1) : "—",
        lamp.cri ? "CIE 13.3, reference " + lamp.cri->reference + ", DC = " + formatNumber(lamp.cri->chromaticityDifference, 3)
                 : "CIE 13.3");
    row("Rf", lamp.tm30 ? fixed(lamp.tm30->Rf, 1) : "—",
        lamp.tm30 ? "ANSI/IES TM-30-20, reference " + lamp.tm30->reference : "ANSI/IES TM-30-20");
    row("Rg", lamp.tm30 ? fixed(lamp.tm30->Rg, 1) : "—", "ANSI/IES TM-30-20 gamut index");
    row("luminous flux", lamp.fluxLm ? fixed(*lamp.fluxLm, 1) + " lm" : "—",
        lamp.spectrum.isAbsolute() ? "683 lm/W · Σ Φe,λ V(λ) Δλ" : "relative spectrum: no flux");
    row("efficacy", lamp.efficacyLmPerW ? fixed(*lamp.efficacyLmPerW, 2) + " lm/W" : "—", "flux / measured P");
    row("power factor", orDash(lamp.powerFactor, 4), "P / (U·I)");
    const PhotonQuantities* q = lamp.photon ? &*lamp.photon : nullptr;
    row("PPF", q && q->ppfUmolPerS ? fixed(*q->ppfUmolPerS, 3) + " µmol/s" : "—",
        "photon flux 400–700 nm (E = h·c/λ, CODATA 2018)");
    for (std::size_t b = 0; b < photonBands().size(); ++b)
        row(photonBands()[b].label,
            q ? (q->bandUmolPerS[b] ? fixed(*q->bandUmolPerS[b], 3) + " µmol/s, " : std::string()) +
                    fixed(100.0 * q->bandFraction[b], 1) + " %"
              : "—",
            "share of the 400–780 nm photon flux");
    row("PPF efficacy", q && q->ppfEfficacyUmolPerJ ? fixed(*q->ppfEfficacyUmolPerJ, 3) + " µmol/J" : "—",
        "PPF / measured P");
    row("PPFD per klx", q && q->ppfdPerKlx ? fixed(*q->ppfdPerKlx, 2) + " µmol m⁻² s⁻¹" : "—",
        "a lux meter reading E_v in klx × this = PPFD under this lamp");
    row("peak wavelength", fixed(lamp.spectrum.peakWavelength(), 1) + " nm", "");
    for (const auto& note : lamp.notes)
        row("note", "", note);
    return table;
}

Table rValuesTable(const std::vector<const LampAnalysis*>& lamps)
{
    Table table{"r_values", "CIE 13.3 special colour rendering indices", {"i", "test colour sample"}, {}, true};
    for (const auto* lamp : lamps)
        table.columns.push_back(lampLabel(*lamp));
    for (std::size_t i = 0; i < 14; ++i)
    {
        std::string index = "R";
        index += std::to_string(i + 1); // (not "R" + to_string(): GCC 12 -Wrestrict false positive)
        std::vector<std::string> row = {index, tcsNames()[i]};
        for (const auto* lamp : lamps)
            row.push_back(lamp->cri ? fixed(lamp->cri->R[i], 1) : "—");
        table.rows.push_back(std::move(row));
    }
    std::vector<std::string> ra = {"Ra", "mean of R1…R8"};
    for (const auto* lamp : lamps)
        ra.push_back(lamp->cri ? fixed(lamp->cri->Ra, 1) : "—");
    table.rows.push_back(std::move(ra));
    return table;
}

Table tm30BinsTable(const LampAnalysis& lamp, const std::string& id)
{
    Table table{id,
                "TM-30-20 hue bins — " + lampLabel(lamp),
                {"bin", "hue angle", "CES", "a' test", "b' test", "a' ref", "b' ref", "Rf,hj", "Rcs,hj", "Rhs,hj (rad)"},
                {},
                true};
    if (!lamp.tm30)
        return table;
    for (std::size_t j = 0; j < 16; ++j)
    {
        const auto& b = lamp.tm30->bins[j];
        table.rows.push_back({std::to_string(j + 1),
                              fixed(22.5 * static_cast<double>(j), 1) + "–" + fixed(22.5 * static_cast<double>(j + 1), 1) + "°",
                              std::to_string(b.samples), fixed(b.testA, 2), fixed(b.testB, 2), fixed(b.referenceA, 2),
                              fixed(b.referenceB, 2), fixed(b.fidelity, 1), fixed(100.0 * b.chromaShift, 1) + " %",
                              fixed(b.hueShift, 3)});
    }
    return table;
}

Table testColoursTable(const std::vector<const LampAnalysis*>& lamps)
{
    Table table{"test_colours",
                "Test colours under the lamp vs its reference (reflectance MODELS; XYZ → Bradford to D65 → sRGB)",
                {"lamp", "colour", "sRGB under lamp", "sRGB under reference", "out of sRGB gamut", "ΔE00", "model"},
                {},
                true};
    for (const auto* lamp : lamps)
        for (const auto& c : lamp->colours)
        {
            std::string gamut;
            if (c.srgbLamp.clipped)
                gamut += "lamp: clipped " + c.srgbLamp.clippedChannels;
            if (c.srgbReference.clipped)
                gamut += (gamut.empty() ? "" : "; ") + std::string("reference: clipped ") + c.srgbReference.clippedChannels;
            std::string model;
            for (const auto& colour : articleTestColours())
                if (colour.id == c.id)
                    model = colour.model;
            table.rows.push_back({lampLabel(*lamp), c.name, c.srgbLamp.hex, c.srgbReference.hex,
                                  gamut.empty() ? "no" : gamut, fixed(c.deltaE00, 2), model});
        }
    return table;
}

Table spectrumDataTable(const LampAnalysis& lamp, const std::string& id)
{
    Table table{id, "Spectrum — " + lampLabel(lamp),
                {"wavelength_nm", lamp.spectrum.isAbsolute() ? "W_per_nm" : "relative"}, {}, false};
    for (std::size_t i = 0; i < lamp.spectrum.size(); ++i)
        table.rows.push_back({formatNumber(lamp.spectrum.wavelengths()[i], 8), formatNumber(lamp.spectrum.values()[i], 8)});
    return table;
}

} // namespace verstak::lamps
