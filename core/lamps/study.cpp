#include "lamps/study.h"

#include "common/error.h"
#include "common/output.h"
#include "common/text.h"
#include "lamps/illuminants.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <set>

namespace verstak::lamps {

double PrintedNumber::halfUnit() const
{
    return 0.5 * std::pow(10.0, -decimals);
}

namespace {

/// "15.27" → 15.27 with 2 decimals. A JSON number is accepted too, read from its
/// shortest text (so 39.80 written as a number counts as 39.8).
PrintedNumber parsePrinted(const JsonField& field)
{
    std::string text;
    if (field.json().is_string())
        text = field.string();
    else if (field.json().is_number())
        text = field.json().dump();
    else
        field.fail(std::string("expected a printed number such as \"15.27\", found ") + field.json().type_name());
    PrintedNumber n;
    n.text = text;
    const char* begin = text.data();
    const char* end = text.data() + text.size();
    const auto [stop, error] = std::from_chars(begin, end, n.value, std::chars_format::fixed);
    if (error != std::errc() || stop != end || text.empty() || !std::isfinite(n.value))
        field.fail("\"" + text + "\" is not a plain decimal number (write it as printed, e.g. \"0.0771\")");
    const auto point = text.find('.');
    n.decimals = point == std::string::npos ? 0 : static_cast<int>(text.size() - point - 1);
    return n;
}

std::optional<PrintedNumber> optionalPrinted(const JsonField& row, const std::string& key)
{
    if (auto f = row.optional(key))
    {
        if (f->json().is_string() && (f->string() == "—" || f->string() == "-" || f->string().empty()))
            return std::nullopt; // "not reported" as printed
        return parsePrinted(*f);
    }
    return std::nullopt;
}

PrintedNumber positivePrinted(const JsonField& row, const std::string& key)
{
    const PrintedNumber n = parsePrinted(row[key]);
    if (!(n.value > 0))
        row[key].fail("must be positive");
    if (n.value > 1e6) // W, V, A, lm of a lamp
        row[key].fail("expected at most 1e+06, found " + clipForMessage(n.text));
    return n;
}

LampSource parseSource(const JsonField& field, const std::filesystem::path& folder)
{
    rejectUnknownFields(field, {"cie", "file", "column", "column_name", "unit", "wavelength_unit", "model",
                                "planckian_K", "daylight_K", "scale_to_flux_lm", "scale_to_radiant_W"});
    int kinds = 0;
    for (const char* key : {"cie", "file", "model", "planckian_K", "daylight_K"})
        kinds += field.has(key) ? 1 : 0;
    if (kinds != 1)
        field.fail("give exactly one of cie, file, model, planckian_K, daylight_K");
    LampSource source;
    if (field.has("cie"))
    {
        source.kind = LampSource::Kind::Cie;
        source.cie = field["cie"].string();
        static const std::set<std::string> known = {"A", "D65", "E", "F1", "F2", "F3", "F4", "F5", "F6",
                                                    "F7", "F8", "F9", "F10", "F11", "F12"};
        if (!known.contains(source.cie))
            field["cie"].fail("unknown illuminant '" + source.cie + "' (known: A, D65, E, F1…F12)");
    }
    else if (field.has("file"))
    {
        source.kind = LampSource::Kind::File;
        source.file = field["file"].string();
        std::filesystem::path path(source.file);
        if (path.is_relative())
            path = folder / path;
        source.resolvedFile = path.lexically_normal().string();
        if (!std::filesystem::is_regular_file(source.resolvedFile))
            field["file"].fail("no such file: " + source.resolvedFile);
        if (auto column = field.optional("column"))
        {
            const int c = column->integer();
            if (c < 1)
                column->fail("the value column is 1 or more (0 holds the wavelengths)");
            source.import.valueColumn = static_cast<std::size_t>(c);
        }
        if (auto name = field.optional("column_name"))
            source.import.valueColumnName = name->string();
        if (auto unit = field.optional("wavelength_unit"))
        {
            const std::string text = unit->string();
            if (text == "um" || text == "µm")
                source.import.wavelengthsInMicrometres = true;
            else if (text != "nm")
                unit->fail("expected \"nm\" or \"um\", found \"" + clipForMessage(text) + "\"");
        }
        if (auto unit = field.optional("unit"))
        {
            const std::string text = unit->string();
            if (text == "relative")
                source.import.unit = SpectrumUnit::Relative;
            else if (text == "W/nm")
                source.import.unit = SpectrumUnit::WattsPerNanometre;
            else
                unit->fail("expected \"relative\" or \"W/nm\"");
        }
        // Read the file now, so that a wrong column or unit is refused as an edit of this
        // field (the editor's validation), not only when the study runs.
        try
        {
            (void)importSpectrum(source.resolvedFile, source.import);
        }
        catch (const InputError& e)
        {
            field.fail(e.what());
        }
    }
    else if (field.has("model"))
    {
        source.kind = LampSource::Kind::Model;
        source.model = parseLampModel(field["model"]);
    }
    else
    {
        const bool planck = field.has("planckian_K");
        source.kind = planck ? LampSource::Kind::Planckian : LampSource::Kind::Daylight;
        const JsonField t = field[planck ? "planckian_K" : "daylight_K"];
        source.temperatureK = t.number();
        if (planck && (source.temperatureK < 500.0 || source.temperatureK > 100000.0))
            t.fail("expected 500…100000 K");
        if (!planck && (source.temperatureK < 4000.0 || source.temperatureK > 25000.0))
            t.fail("CIE daylight is defined for 4000…25000 K");
    }
    if (field.has("scale_to_flux_lm") && field.has("scale_to_radiant_W"))
        field["scale_to_radiant_W"].fail("give scale_to_flux_lm or scale_to_radiant_W, not both");
    if (auto f = field.optional("scale_to_flux_lm"))
        source.scaleToFluxLm = f->numberIn(kLuminousFluxRangeLm.lo, kLuminousFluxRangeLm.hi);
    if (auto f = field.optional("scale_to_radiant_W"))
        source.scaleToRadiantW = f->numberIn(kRadiantFluxRangeW.lo, kRadiantFluxRangeW.hi);
    if (source.kind != LampSource::Kind::File)
        for (const char* key : {"column", "column_name", "unit", "wavelength_unit"})
            if (field.has(key))
                field[key].fail("only applies to a spectrum file");
    return source;
}

ArticleTables parseArticle(const JsonField& field)
{
    rejectUnknownFields(field, {"citation", "declared", "electrical", "lighting"});
    ArticleTables tables;
    tables.citation = field.stringOr("citation", "");
    if (auto declared = field.optional("declared"))
        for (std::size_t i = 0; i < declared->size(); ++i)
        {
            const JsonField row = (*declared)[i];
            rejectUnknownFields(row, {"lamp", "power_W", "flux_lm", "Ra", "cct_K", "life_h", "base"});
            DeclaredRow r;
            r.lamp = row["lamp"].string();
            r.powerW = optionalPrinted(row, "power_W");
            r.fluxLm = optionalPrinted(row, "flux_lm");
            r.cctK = optionalPrinted(row, "cct_K");
            r.lifeH = optionalPrinted(row, "life_h");
            r.ra = row.stringOr("Ra", "");
            r.base = row.stringOr("base", "");
            tables.declared.push_back(std::move(r));
        }
    std::set<std::string> electricalLamps;
    if (auto electrical = field.optional("electrical"))
        for (std::size_t i = 0; i < electrical->size(); ++i)
        {
            const JsonField row = (*electrical)[i];
            rejectUnknownFields(row, {"lamp", "power_W", "current_A", "voltage_V"});
            ElectricalRow r{row["lamp"].string(), positivePrinted(row, "power_W"), positivePrinted(row, "current_A"),
                            positivePrinted(row, "voltage_V")};
            if (!electricalLamps.insert(r.lamp).second)
                row["lamp"].fail("'" + r.lamp + "' appears twice in the electrical table");
            tables.electrical.push_back(std::move(r));
        }
    if (auto lighting = field.optional("lighting"))
        for (std::size_t i = 0; i < lighting->size(); ++i)
        {
            const JsonField row = (*lighting)[i];
            rejectUnknownFields(row, {"lamp", "flux_lm", "efficacy_lm_per_W", "power_factor", "Ra",
                                      "dominant_wavelength_nm", "cct_K"});
            LightingRow r;
            r.lamp = row["lamp"].string();
            r.fluxLm = optionalPrinted(row, "flux_lm");
            r.efficacyLmPerW = optionalPrinted(row, "efficacy_lm_per_W");
            r.powerFactor = optionalPrinted(row, "power_factor");
            r.ra = optionalPrinted(row, "Ra");
            r.dominantNm = optionalPrinted(row, "dominant_wavelength_nm");
            r.cctK = optionalPrinted(row, "cct_K");
            if ((r.efficacyLmPerW || r.powerFactor) && !electricalLamps.contains(r.lamp))
                row["lamp"].fail("'" + r.lamp + "' has derived values but no row in the electrical table");
            tables.lighting.push_back(std::move(r));
        }
    return tables;
}

} // namespace

Study parseStudy(const Json& json, const std::string& source)
{
    checkStudyHeader(json, source, "lamps");
    const JsonField root = JsonField::root(json, source);
    rejectUnknownFields(root, {"verstak", "domain", "name", "description", "white_point", "render_colours", "lamps",
                               "article"});
    Study study;
    study.name = root.stringOr("name", toValidUtf8(std::filesystem::path(source).stem().string()));
    study.description = root.stringOr("description", "");
    if (auto white = root.optional("white_point"))
    {
        const auto parsed = parseWhitePoint(white->string());
        if (!parsed)
            white->fail("expected \"E\" or \"D65\"");
        study.white = *parsed;
    }
    study.renderColours = root.booleanOr("render_colours", true);
    const std::filesystem::path folder = std::filesystem::path(source).parent_path();
    std::set<std::string> names;
    if (auto lamps = root.optional("lamps"))
        for (std::size_t i = 0; i < lamps->size(); ++i)
        {
            const JsonField lamp = (*lamps)[i];
            rejectUnknownFields(lamp, {"name", "spectrum", "power_W", "voltage_V", "current_A"});
            LampEntry entry;
            entry.name = lamp["name"].string();
            if (entry.name.empty())
                lamp["name"].fail("must not be empty");
            if (!names.insert(entry.name).second)
                lamp["name"].fail("'" + entry.name + "' is used by two lamps");
            entry.source = parseSource(lamp["spectrum"], folder);
            if (auto f = lamp.optional("power_W"))
                entry.electrical.powerW = f->numberIn(kPowerRangeW.lo, kPowerRangeW.hi);
            if (auto f = lamp.optional("voltage_V"))
                entry.electrical.voltageV = f->numberIn(kVoltageRangeV.lo, kVoltageRangeV.hi);
            if (auto f = lamp.optional("current_A"))
                entry.electrical.currentA = f->numberIn(kCurrentRangeA.lo, kCurrentRangeA.hi);
            study.lamps.push_back(std::move(entry));
        }
    if (auto article = root.optional("article"))
        study.article = parseArticle(*article);
    if (study.lamps.empty() && !study.article)
        root.fail("the study has neither lamps nor article tables: nothing to do");
    return study;
}

Spectrum loadSpectrum(const LampEntry& lamp)
{
    const LampSource& s = lamp.source;
    Spectrum spectrum;
    switch (s.kind)
    {
    case LampSource::Kind::Cie:
        if (s.cie == "A")
            spectrum = illuminantA();
        else if (s.cie == "D65")
            spectrum = illuminantD65();
        else if (s.cie == "E")
            spectrum = equalEnergy();
        else
            spectrum = fluorescent(std::stoi(s.cie.substr(1)));
        spectrum.notes.push_back("CIE standard data (" + spectrum.name() + ")");
        break;
    case LampSource::Kind::File:
        spectrum = importSpectrum(s.resolvedFile, s.import);
        break;
    case LampSource::Kind::Model:
        spectrum = synthesize(s.model);
        break;
    case LampSource::Kind::Planckian:
        spectrum = planckian(s.temperatureK);
        break;
    case LampSource::Kind::Daylight:
        spectrum = daylight(s.temperatureK);
        break;
    }
    if (s.scaleToFluxLm)
        spectrum = scaledToLuminousFlux(spectrum, *s.scaleToFluxLm);
    else if (s.scaleToRadiantW)
        spectrum = scaledToRadiantFlux(spectrum, *s.scaleToRadiantW);
    spectrum.setName(lamp.name);
    return spectrum;
}

std::vector<DerivedCheck> checkArticle(const ArticleTables& tables)
{
    std::vector<DerivedCheck> checks;
    auto decide = [](DerivedCheck& c) {
        c.flagged = c.printed.upper() < c.allowedLower || c.printed.lower() > c.allowedUpper;
        c.verdict = c.flagged ? "FLAGGED: the printed " + c.printed.text + " cannot come from the printed inputs, which allow " +
                                    formatNumber(c.allowedLower, 5) + "…" + formatNumber(c.allowedUpper, 5)
                              : "consistent with the printed inputs (allowed " + formatNumber(c.allowedLower, 5) + "…" +
                                    formatNumber(c.allowedUpper, 5) + ")";
    };
    for (const auto& row : tables.lighting)
    {
        const ElectricalRow* electrical = nullptr;
        for (const auto& e : tables.electrical)
            if (e.lamp == row.lamp)
                electrical = &e;
        if (!electrical)
            continue;
        const PrintedNumber& P = electrical->powerW;
        if (row.efficacyLmPerW && row.fluxLm)
        {
            DerivedCheck c;
            c.lamp = row.lamp;
            c.quantity = "efficacy_lm_per_W";
            c.formula = "flux / P = " + row.fluxLm->text + " / " + P.text;
            c.printed = *row.efficacyLmPerW;
            c.recomputed = row.fluxLm->value / P.value;
            // Monotonic in each input: the extremes come from the interval ends.
            c.allowedLower = row.fluxLm->lower() / P.upper();
            c.allowedUpper = row.fluxLm->upper() / P.lower();
            decide(c);
            checks.push_back(std::move(c));
        }
        if (row.powerFactor)
        {
            const PrintedNumber& U = electrical->voltageV;
            const PrintedNumber& I = electrical->currentA;
            DerivedCheck c;
            c.lamp = row.lamp;
            c.quantity = "power_factor";
            c.formula = "P / (U·I) = " + P.text + " / (" + U.text + " · " + I.text + ")";
            c.printed = *row.powerFactor;
            c.recomputed = powerFactorOf(P.value, U.value, I.value);
            c.allowedLower = P.lower() / (U.upper() * I.upper());
            c.allowedUpper = P.upper() / (U.lower() * I.lower());
            decide(c);
            checks.push_back(std::move(c));
        }
    }
    return checks;
}

} // namespace verstak::lamps
