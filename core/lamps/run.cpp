#include "lamps/run.h"

#include "common/error.h"
#include "lamps/figures.h"
#include "lamps/import.h"

#include <charconv>
#include <cmath>

namespace verstak::lamps {

namespace {

std::string fixed(double value, int decimals)
{
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
    return buffer;
}

std::string unitText(const Spectrum& s)
{
    return s.isAbsolute() ? "absolute, W/nm" : "relative";
}

std::string methodsText()
{
    return "CIE 1931 2° (XYZ, CCT, CRI, photometry), CIE 1964 10° (TM-30 samples); CCT/Duv Ohno 2013; CIE 13.3-1995 "
           "Ra/R1–R14; ANSI/IES TM-30-20 (CIE 224:2017) Rf/Rg with CAM02-UCS; Bradford CAT to D65 → sRGB, CIEDE2000";
}

} // namespace

namespace {

/// "--name VALUE" as a number in `range`; nullopt when the option is not given.
std::optional<double> optionNumber(const std::map<std::string, std::string>& options, const std::string& name,
                                   ValueRange range)
{
    const auto it = options.find(name);
    if (it == options.end())
        return std::nullopt;
    const std::string& text = it->second;
    double value = 0.0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
        throw InputError("--" + name, "expected a number, found '" + text + "'");
    if (!(value >= range.lo && value <= range.hi))
        throw InputError("--" + name, "expected " + formatNumber(range.lo) + "…" + formatNumber(range.hi) + ", found " +
                                          formatNumber(value, 17));
    return value;
}

} // namespace

Electrical electricalFromOptions(const std::map<std::string, std::string>& options)
{
    return {optionNumber(options, "power", kPowerRangeW), optionNumber(options, "voltage", kVoltageRangeV),
            optionNumber(options, "current", kCurrentRangeA)};
}

ImportOptions importOptionsFromOptions(const std::map<std::string, std::string>& options)
{
    ImportOptions import;
    if (const auto column = optionNumber(options, "column", {1, 1000}))
    {
        if (*column != std::floor(*column))
            throw InputError("--column", "expected a whole column number, found " + formatNumber(*column));
        import.valueColumn = static_cast<std::size_t>(*column);
    }
    if (const auto it = options.find("wavelength-unit"); it != options.end())
    {
        if (it->second == "um" || it->second == "µm")
            import.wavelengthsInMicrometres = true;
        else if (it->second != "nm")
            throw InputError("--wavelength-unit", "expected nm or um, found '" + it->second + "'");
    }
    if (const auto it = options.find("unit"); it != options.end())
    {
        if (it->second == "relative")
            import.unit = SpectrumUnit::Relative;
        else if (it->second == "W/nm")
            import.unit = SpectrumUnit::WattsPerNanometre;
        else
            throw InputError("--unit", "expected relative or W/nm, found '" + it->second + "'");
    }
    return import;
}

Spectrum scaledByOptions(const Spectrum& spectrum, const std::map<std::string, std::string>& options)
{
    const auto flux = optionNumber(options, "flux", kLuminousFluxRangeLm);
    const auto radiant = optionNumber(options, "radiant-flux", kRadiantFluxRangeW);
    if (flux && radiant)
        throw InputError("--radiant-flux", "give --flux or --radiant-flux, not both");
    if (flux)
        return scaledToLuminousFlux(spectrum, *flux);
    if (radiant)
        return scaledToRadiantFlux(spectrum, *radiant);
    return spectrum;
}

RunOutput makeAnalyzeOutput(const LampAnalysis& a, const std::string& input)
{
    RunOutput out;
    out.title = "Lamps — " + lampLabel(a);
    out.parameters = {
        {"Spectrum", input},
        {"Samples", std::to_string(a.spectrum.size()) + ", " + fixed(a.spectrum.minWavelength(), 1) + "–" +
                        fixed(a.spectrum.maxWavelength(), 1) + " nm, " + unitText(a.spectrum)},
        {"White point (dominant wavelength)", whitePointName(a.white)},
        {"Methods", methodsText()},
    };
    if (!a.colourReference.empty())
        out.parameters.emplace_back("Test colours", "reflectance MODELS of the article's eight colours, compared under " +
                                                        a.colourReference);
    out.result = analysisJson(a);
    out.warnings = a.warnings;
    const std::vector<const LampAnalysis*> one = {&a};
    out.figures = {spectrumFigure(one)};
    if (anyAbsolute(one))
        out.figures.insert(out.figures.end(), {absoluteSpectrumFigure(one), photonSpectrumFigure(one)});
    out.figures.insert(out.figures.end(), {criBarsFigure(one), chromaticityFigure(one), colourVectorFigure(one)});
    out.tables = {summaryTable(a),      photonTable(one),        rValuesTable(one), tm30BinsTable(a),
                  testColoursTable(one), spectrumDataTable(a)};
    return out;
}

StudyResult runStudy(const Study& study, Progress& progress)
{
    StudyResult result;
    const std::size_t stages = study.lamps.size() + 1;
    progress.report(0.0, "lamps: starting");
    for (std::size_t i = 0; i < study.lamps.size(); ++i)
    {
        const LampEntry& lamp = study.lamps[i];
        progress.report(static_cast<double>(i) / static_cast<double>(stages), "analysing " + lamp.name);
        try
        {
            result.lamps.push_back(analyzeLamp(loadSpectrum(lamp), lamp.electrical, {study.white, study.renderColours}));
        }
        catch (const NumericError& e)
        {
            throw NumericError(lamp.name + ": " + e.what());
        }
    }
    if (study.article)
    {
        progress.report(static_cast<double>(study.lamps.size()) / static_cast<double>(stages), "checking the article tables");
        result.checks = checkArticle(*study.article);
    }
    progress.report(1.0, "lamps: done");
    return result;
}

namespace {

std::string printed(const std::optional<PrintedNumber>& n)
{
    return n ? n->text : "—";
}

std::vector<Table> articleTables(const ArticleTables& article, const std::vector<DerivedCheck>& checks)
{
    std::vector<Table> tables;
    Table declared{"article_table1", "Table 1 — declared by the makers (as printed)",
                   {"lamp", "P, W", "flux, lm", "Ra", "CCT, K", "life, h", "base", "declared efficacy, lm/W"}, {}, true};
    for (const auto& r : article.declared)
        declared.rows.push_back({r.lamp, printed(r.powerW), printed(r.fluxLm), r.ra.empty() ? "—" : r.ra,
                                 printed(r.cctK), printed(r.lifeH), r.base.empty() ? "—" : r.base,
                                 r.powerW && r.fluxLm ? fixed(r.fluxLm->value / r.powerW->value, 1) : "—"});
    tables.push_back(std::move(declared));

    Table electrical{"article_table2", "Table 2 — measured electrical characteristics (as printed)",
                     {"lamp", "P, W", "I, A", "U, V", "cos φ = P/(U·I) recomputed"}, {}, true};
    for (const auto& r : article.electrical)
        electrical.rows.push_back({r.lamp, r.powerW.text, r.currentA.text, r.voltageV.text,
                                   fixed(powerFactorOf(r.powerW.value, r.voltageV.value, r.currentA.value), 4)});
    tables.push_back(std::move(electrical));

    Table lighting{"article_table3", "Table 3 — measured lighting characteristics (as printed, — = not reported)",
                   {"lamp", "flux, lm", "efficacy, lm/W", "cos φ", "Ra", "dominant λ, nm", "CCT, K"}, {}, true};
    for (const auto& r : article.lighting)
        lighting.rows.push_back({r.lamp, printed(r.fluxLm), printed(r.efficacyLmPerW), printed(r.powerFactor),
                                 printed(r.ra), printed(r.dominantNm), printed(r.cctK)});
    tables.push_back(std::move(lighting));

    Table comparison{"article_declared_vs_measured", "Declared (Table 1) vs measured (Tables 2–3)",
                     {"lamp", "P measured / declared", "flux measured / declared", "efficacy declared, lm/W",
                      "efficacy measured (flux/P), lm/W"},
                     {},
                     true};
    for (const auto& d : article.declared)
    {
        const ElectricalRow* e = nullptr;
        const LightingRow* l = nullptr;
        for (const auto& row : article.electrical)
            if (row.lamp == d.lamp)
                e = &row;
        for (const auto& row : article.lighting)
            if (row.lamp == d.lamp)
                l = &row;
        comparison.rows.push_back(
            {d.lamp, e && d.powerW ? fixed(100.0 * e->powerW.value / d.powerW->value, 1) + " %" : "—",
             l && l->fluxLm && d.fluxLm ? fixed(100.0 * l->fluxLm->value / d.fluxLm->value, 1) + " %" : "—",
             d.powerW && d.fluxLm ? fixed(d.fluxLm->value / d.powerW->value, 1) : "—",
             e && l && l->fluxLm ? fixed(l->fluxLm->value / e->powerW.value, 2) : "—"});
    }
    tables.push_back(std::move(comparison));

    Table check{"article_checks",
                "Derived columns recomputed from the printed inputs (interval arithmetic on ±½ unit of the last digit)",
                {"lamp", "quantity", "formula", "printed", "recomputed", "allowed range", "verdict"},
                {},
                true};
    for (const auto& c : checks)
        check.rows.push_back({c.lamp, c.quantity == "power_factor" ? "cos φ" : "efficacy, lm/W", c.formula, c.printed.text,
                              fixed(c.recomputed, c.quantity == "power_factor" ? 4 : 2),
                              formatNumber(c.allowedLower, 5) + "…" + formatNumber(c.allowedUpper, 5),
                              c.flagged ? "FLAGGED" : "ok"});
    tables.push_back(std::move(check));
    return tables;
}

Json checkJson(const DerivedCheck& c)
{
    return {{"lamp", c.lamp},
            {"quantity", c.quantity},
            {"formula", c.formula},
            {"printed", c.printed.text},
            {"recomputed", c.recomputed},
            {"allowed", {c.allowedLower, c.allowedUpper}},
            {"flagged", c.flagged},
            {"verdict", c.verdict}};
}

} // namespace

RunOutput makeRunOutput(const Study& study, const StudyResult& result)
{
    RunOutput out;
    out.title = "Lamps — " + study.name;
    out.parameters.emplace_back("Study", study.name);
    if (!study.description.empty())
        out.parameters.emplace_back("Description", study.description);
    for (const auto& lamp : study.lamps)
    {
        std::string source;
        switch (lamp.source.kind)
        {
        case LampSource::Kind::Cie:
            source = "CIE standard illuminant " + lamp.source.cie;
            break;
        case LampSource::Kind::File:
            source = "spectrum file " + lamp.source.file;
            break;
        case LampSource::Kind::Model:
            source = "MODEL (mercury lines + phosphor bands), not a measurement";
            break;
        case LampSource::Kind::Planckian:
            source = "Planckian radiator " + formatNumber(lamp.source.temperatureK) + " K";
            break;
        case LampSource::Kind::Daylight:
            source = "CIE daylight " + formatNumber(lamp.source.temperatureK) + " K";
            break;
        }
        out.parameters.emplace_back("Lamp: " + lamp.name, source);
    }
    out.parameters.emplace_back("White point (dominant wavelength)", whitePointName(study.white));
    out.parameters.emplace_back("Methods", methodsText());
    if (study.article && !study.article->citation.empty())
        out.parameters.emplace_back("Article", study.article->citation);

    Json lamps = Json::array();
    std::vector<const LampAnalysis*> analyses;
    for (std::size_t i = 0; i < result.lamps.size(); ++i)
    {
        Json entry = analysisJson(result.lamps[i]);
        entry["name"] = study.lamps[i].name;
        entry["model"] = study.lamps[i].source.kind == LampSource::Kind::Model;
        lamps.push_back(std::move(entry));
        analyses.push_back(&result.lamps[i]);
    }
    out.result = {{"study", study.name}, {"white_point", whitePointName(study.white)}, {"lamps", lamps}};
    if (study.article)
    {
        Json checks = Json::array();
        std::vector<std::string> flagged;
        for (const auto& c : result.checks)
        {
            checks.push_back(checkJson(c));
            if (c.flagged)
                flagged.push_back(c.lamp + " " + c.quantity);
        }
        out.result["article"] = {{"checks", checks}, {"flagged", flagged}};
    }

    if (!analyses.empty())
    {
        out.figures = {spectrumFigure(analyses)};
        if (anyAbsolute(analyses))
            out.figures.insert(out.figures.end(), {absoluteSpectrumFigure(analyses), photonSpectrumFigure(analyses)});
        out.figures.insert(out.figures.end(),
                           {chromaticityFigure(analyses), criBarsFigure(analyses), colourVectorFigure(analyses)});
        Table comparison{"comparison", "Lamps side by side",
                         {"lamp", "x", "y", "u'", "v'", "CCT, K", "Duv", "Ra", "Rf", "Rg", "dominant λ, nm", "purity",
                          "flux, lm", "efficacy, lm/W", "cos φ"},
                         {},
                         true};
        for (const auto* a : analyses)
        {
            const auto opt = [](const std::optional<double>& v, int d) { return v ? fixed(*v, d) : "—"; };
            comparison.rows.push_back(
                {lampLabel(*a), fixed(a->xy.x, 4), fixed(a->xy.y, 4), fixed(a->uvPrime.u, 4), fixed(a->uvPrime.v, 4),
                 a->cct ? fixed(a->cct->cctK, 0) : "—", a->cct ? fixed(a->cct->duv, 4) : "—",
                 a->cri ? fixed(a->cri->Ra, 1) : "—", a->tm30 ? fixed(a->tm30->Rf, 1) : "—",
                 a->tm30 ? fixed(a->tm30->Rg, 1) : "—",
                 a->dominant ? fixed(a->dominant->wavelengthNm, 1) + (a->dominant->complementary ? " (c)" : "") : "—",
                 a->dominant ? fixed(a->dominant->purity, 3) : "—", opt(a->fluxLm, 1), opt(a->efficacyLmPerW, 2),
                 opt(a->powerFactor, 4)});
        }
        out.tables.push_back(std::move(comparison));
        out.tables.push_back(photonTable(analyses));
        out.tables.push_back(rValuesTable(analyses));
        if (study.renderColours)
            out.tables.push_back(testColoursTable(analyses));
        for (std::size_t i = 0; i < analyses.size(); ++i)
        {
            out.tables.push_back(tm30BinsTable(*analyses[i], "tm30_bins_" + std::to_string(i + 1)));
            out.tables.back().inReport = false;
            out.tables.push_back(spectrumDataTable(*analyses[i], "spectrum_" + std::to_string(i + 1)));
        }
        Table notes{"notes", "Notes", {"lamp", "note"}, {}, true};
        for (const auto* a : analyses)
            for (const auto& n : a->notes)
                notes.rows.push_back({lampLabel(*a), n});
        out.tables.push_back(std::move(notes));
    }
    if (study.article)
        for (auto& t : articleTables(*study.article, result.checks))
            out.tables.push_back(std::move(t));
    return out;
}

Domain domain()
{
    Command analyze;
    analyze.name = "analyze";
    analyze.usage = "SPECTRUM.csv";
    analyze.summary = "import a measured spectrum (CSV/TSV/text, W/nm or relative) and compute x y, u' v', CCT/Duv, "
                      "dominant wavelength, CIE 13.3 Ra/R1–R14, TM-30 Rf/Rg, flux, efficacy (--power), power factor "
                      "(--power --voltage --current) and the photon quantities: PPF 400–700 nm, blue/green/red/far-red "
                      "bands, µmol/J, PPFD per klx (--flux LM or --radiant-flux W scale a relative spectrum; --column N, "
                      "--wavelength-unit nm|um, --unit relative|W/nm for the import, column 1 by default)";
    analyze.inputIsStudy = false;
    analyze.options = {"power", "voltage", "current", "flux", "radiant-flux", "column", "wavelength-unit", "unit"};
    analyze.run = [](const CommandInput& in, Progress& progress) {
        const Electrical electrical = electricalFromOptions(in.options);
        const ImportOptions import = importOptionsFromOptions(in.options);
        progress.report(0.0, "importing " + toValidUtf8(in.path));
        const Spectrum spectrum = scaledByOptions(importSpectrum(in.path, import), in.options);
        progress.report(0.2, "analysing the spectrum");
        const LampAnalysis analysis = analyzeLamp(spectrum, electrical);
        progress.report(0.9, "building figures");
        RunOutput out = makeAnalyzeOutput(analysis, toValidUtf8(in.path));
        progress.report(1.0, "done");
        return out;
    };

    Command run;
    run.name = "run";
    run.usage = "STUDY.json";
    run.summary = "compare lamps side by side (CIE F-series, imported spectra, phosphor models) and re-check an "
                  "article's declared/measured tables";
    run.inputIsStudy = true;
    run.run = [](const CommandInput& in, Progress& progress) {
        const Study study = parseStudy(in.study, in.path);
        return makeRunOutput(study, runStudy(study, progress));
    };

    Domain d;
    d.id = "lamps";
    d.title = "Lamps — fluorescent lamp spectra and colour rendering";
    d.commands = {analyze, run};
    d.validate = [](const Json& study, const std::string& source) { (void)parseStudy(study, source); };
    return d;
}

} // namespace verstak::lamps
