// The article study (Tables 1–3 re-checked), the F-series comparison study, the
// "analyze" command output and the study validator.
#include "common/error.h"
#include "lamps/figures.h"
#include "lamps/illuminants.h"
#include "lamps/model.h"
#include "lamps/run.h"
#include "lamps/study.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

using namespace verstak;
using namespace verstak::lamps;

namespace {

const std::string kStudies = std::string(VERSTAK_SOURCE_DIR) + "/resources/studies/lamps/";

Study loadStudy(const std::string& file)
{
    const std::string path = kStudies + file;
    return parseStudy(loadJsonFile(path), path);
}

const DerivedCheck& find(const std::vector<DerivedCheck>& checks, const std::string& lamp, const std::string& quantity)
{
    for (const auto& c : checks)
        if (c.lamp == lamp && c.quantity == quantity)
            return c;
    throw std::runtime_error("no check " + lamp + " " + quantity);
}

void expectNoNonFinite(const RunOutput& out)
{
    for (const auto& figure : out.figures)
        EXPECT_NO_THROW(requireFinite(figure)) << figure.id;
}

std::string validationError(Json study)
{
    try
    {
        domain().validate(study, kStudies + "edited.json");
    }
    catch (const InputError& e)
    {
        return e.what();
    }
    return "no error";
}

} // namespace

TEST(LampsArticle, IntervalArithmeticFlagsExactlyTheInconsistentPrintedValues)
{
    const Study study = loadStudy("article.json");
    ASSERT_TRUE(study.article);
    EXPECT_EQ(study.article->declared.size(), 5u);
    EXPECT_EQ(study.article->electrical.size(), 5u);
    EXPECT_EQ(study.article->lighting.size(), 5u);
    const auto checks = checkArticle(*study.article);
    ASSERT_EQ(checks.size(), 10u); // efficacy and cos φ for each of the five lamps

    std::set<std::string> flagged;
    for (const auto& c : checks)
        if (c.flagged)
            flagged.insert(c.lamp + " / " + c.quantity);
    EXPECT_EQ(flagged, (std::set<std::string>{"Hagen Power-Glo / efficacy_lm_per_W", "Hagen Power-Glo / power_factor"}));

    // Power-Glo prints 7.28 lm/W, but 299.8 / 21.19 = 14.15.
    const auto& hagen = find(checks, "Hagen Power-Glo", "efficacy_lm_per_W");
    EXPECT_NEAR(hagen.recomputed, 14.148, 1e-3);
    EXPECT_TRUE(hagen.flagged);
    // Power-Glo cos φ 0.4979, but 21.19 / (219.8 · 0.1882) = 0.5123.
    EXPECT_NEAR(find(checks, "Hagen Power-Glo", "power_factor").recomputed, 0.51226, 1e-4);
    // Aquastar prints 0.8999; 15.27 / (220 · 0.0771) = 0.9002, but the rounding of
    // U = 220 (±0.5 V) alone allows 0.8973…0.9032: not flagged.
    const auto& aquastar = find(checks, "Sylvania Aquastar", "power_factor");
    EXPECT_NEAR(aquastar.recomputed, 0.90022, 1e-4);
    EXPECT_LT(aquastar.allowedLower, 0.8999);
    EXPECT_GT(aquastar.allowedUpper, 0.8999);
    EXPECT_FALSE(aquastar.flagged);
    // Aquastar 271.2 / 15.27 = 17.76 → printed 17.8 is a fair rounding.
    EXPECT_FALSE(find(checks, "Sylvania Aquastar", "efficacy_lm_per_W").flagged);
    for (const std::string lamp : {"Osram Basic L18W/765", "Lisma FL18W/765", "Lisma FL18W/640"})
    {
        EXPECT_FALSE(find(checks, lamp, "efficacy_lm_per_W").flagged) << lamp;
        EXPECT_FALSE(find(checks, lamp, "power_factor").flagged) << lamp;
    }
}

TEST(LampsArticle, PrintedNumberIntervals)
{
    Json j = {{"verstak", 1}, {"domain", "lamps"},
              {"article", {{"electrical", {{{"lamp", "x"}, {"power_W", "15.270"}, {"current_A", "0.0771"},
                                            {"voltage_V", "220"}}}}}}};
    const Study study = parseStudy(j, "inline.json");
    const auto& e = study.article->electrical.front();
    EXPECT_EQ(e.powerW.decimals, 3);
    EXPECT_DOUBLE_EQ(e.powerW.halfUnit(), 0.0005);
    EXPECT_EQ(e.voltageV.decimals, 0);
    EXPECT_DOUBLE_EQ(e.voltageV.lower(), 219.5);
}

TEST(LampsArticle, RunTheArticleStudy)
{
    const Study study = loadStudy("article.json");
    Progress progress;
    const StudyResult result = runStudy(study, progress);
    EXPECT_DOUBLE_EQ(progress.fraction(), 1.0);
    ASSERT_EQ(result.lamps.size(), 5u);
    const RunOutput out = makeRunOutput(study, result);
    expectNoNonFinite(out);
    const Json& flagged = out.result["article"]["flagged"];
    ASSERT_EQ(flagged.size(), 2u);
    EXPECT_EQ(flagged[0], "Hagen Power-Glo efficacy_lm_per_W");
    std::set<std::string> tables;
    for (const auto& t : out.tables)
        tables.insert(t.id);
    for (const char* id : {"comparison", "photosynthetic", "r_values", "test_colours", "article_table1", "article_table2",
                           "article_table3", "article_declared_vs_measured", "article_checks"})
        EXPECT_TRUE(tables.contains(id)) << id;
    std::set<std::string> figures;
    for (const auto& f : out.figures)
        figures.insert(f.id);
    EXPECT_TRUE(figures.contains("spectrum_absolute"));
    EXPECT_TRUE(figures.contains("photon_spectrum"));

    // Every lamp is scaled to its Table 3 flux and carries its Table 2 P, U, I.
    const Json& lamps = out.result["lamps"];
    ASSERT_EQ(lamps.size(), 5u);
    for (std::size_t i = 0; i < lamps.size(); ++i)
    {
        const auto& printedFlux = study.article->lighting[i].fluxLm;
        const auto& electrical = study.article->electrical[i];
        ASSERT_TRUE(printedFlux);
        EXPECT_NEAR(lamps[i]["flux_lm"].get<double>(), printedFlux->value, 1e-9) << i;
        EXPECT_NEAR(lamps[i]["efficacy_lm_per_W"].get<double>(), printedFlux->value / electrical.powerW.value, 1e-9);
        EXPECT_NEAR(lamps[i]["power_factor"].get<double>(),
                    electrical.powerW.value / (electrical.voltageV.value * electrical.currentA.value), 1e-12);
        const double ppf = lamps[i]["ppf_umol_per_s"].get<double>();
        EXPECT_NEAR(lamps[i]["ppf_efficacy_umol_per_J"].get<double>(), ppf / electrical.powerW.value, 1e-12);
        EXPECT_NEAR(ppf, printedFlux->value * lamps[i]["ppfd_per_klx"].get<double>() / 1000.0, 1e-9 * ppf);
    }
    // The two 765 lamps share the CIE F1 shape: the same PPFD per klx, PPF in the ratio of
    // their fluxes.
    EXPECT_NEAR(lamps[2]["ppfd_per_klx"].get<double>(), lamps[3]["ppfd_per_klx"].get<double>(), 1e-12);
    EXPECT_NEAR(lamps[2]["ppf_umol_per_s"].get<double>() / lamps[3]["ppf_umol_per_s"].get<double>(), 609.24 / 602.94,
                1e-12);
    // Blue and red photons carry few lumens: per lux, the blue/red aquarium model gives
    // more photosynthetic photons than the halophosphate lamps.
    EXPECT_GT(lamps[0]["ppfd_per_klx"].get<double>(), lamps[2]["ppfd_per_klx"].get<double>());
    EXPECT_GT(lamps[0]["ppfd_per_klx"].get<double>(), lamps[4]["ppfd_per_klx"].get<double>());
    // The stand-ins are the CIE lamps: their numbers are the published ones (F1: Rf 80.6).
    EXPECT_NEAR(lamps[2]["Rf"].get<double>(), 80.6, 0.05);
    for (std::size_t i : {0u, 1u})
    {
        EXPECT_TRUE(lamps[i]["model"].get<bool>());
        EXPECT_NE(lamps[i]["note"].get<std::string>().find("MODEL"), std::string::npos);
    }
}

TEST(LampsArticle, FSeriesVersusModelStudy)
{
    const Study study = loadStudy("fseries_vs_model.json");
    Progress progress;
    const RunOutput out = makeRunOutput(study, runStudy(study, progress));
    expectNoNonFinite(out);
    const Json& lamps = out.result["lamps"];
    ASSERT_EQ(lamps.size(), 5u);
    EXPECT_NEAR(lamps[0]["x"].get<double>(), 0.3721, 5e-5); // F2
    EXPECT_NEAR(lamps[1]["Ra"].get<double>(), 90.0, 0.5);   // F7
    EXPECT_NEAR(lamps[2]["Ra"].get<double>(), 83.0, 0.5);   // F11
    for (std::size_t i = 3; i < 5; ++i)
    {
        EXPECT_TRUE(lamps[i]["model"].get<bool>());
        EXPECT_TRUE(lamps[i]["Ra"].is_number());
        EXPECT_TRUE(lamps[i]["Rf"].is_number());
    }
    // A tri-band model is placed like F11: a CCT near 4000 K and a gamut above the reference.
    EXPECT_NEAR(lamps[3]["cct_K"].get<double>(), 4000.0, 300.0);
    EXPECT_GT(lamps[3]["Rg"].get<double>(), 100.0);
}

TEST(LampsAnalyze, ResultHasExactlyTheDocumentedFields)
{
    const auto path = std::filesystem::temp_directory_path() / "verstak_lamps_absolute.csv";
    {
        std::ofstream out(path);
        out << "# flat test source\nwavelength [nm];flux [W/nm]\n";
        for (int l = 360; l <= 830; ++l)
            out << l << ";0,01\n";
    }
    const Domain d = domain();
    EXPECT_EQ(d.id, "lamps");
    EXPECT_EQ(d.title, "Lamps — fluorescent lamp spectra and colour rendering");
    const Command* analyze = findCommand(d, "analyze");
    ASSERT_TRUE(analyze);
    EXPECT_FALSE(analyze->inputIsStudy);
    EXPECT_EQ(analyze->usage, "SPECTRUM.csv");
    EXPECT_EQ(analyze->options, (std::vector<std::string>{"power", "voltage", "current", "flux", "radiant-flux",
                                                          "column", "wavelength-unit", "unit"}));
    ASSERT_TRUE(findCommand(d, "run"));
    EXPECT_TRUE(findCommand(d, "run")->inputIsStudy);

    CommandInput input;
    input.path = path.string();
    input.options = {{"power", "10"}, {"voltage", "220"}, {"current", "0.1"}};
    Progress progress;
    const RunOutput out = analyze->run(input, progress);
    std::filesystem::remove(path);

    std::set<std::string> keys;
    for (const auto& item : out.result.items())
        keys.insert(item.key());
    EXPECT_EQ(keys, (std::set<std::string>{"x", "y", "u_prime", "v_prime", "cct_K", "duv", "Ra", "R", "Rf", "Rg",
                                           "dominant_wavelength_nm", "purity", "flux_lm", "efficacy_lm_per_W",
                                           "power_factor", "note", "ppf_umol_per_s", "blue_umol_per_s",
                                           "green_umol_per_s", "red_umol_per_s", "far_red_umol_per_s",
                                           "blue_fraction", "green_fraction", "red_fraction", "far_red_fraction",
                                           "par_fraction", "ppf_efficacy_umol_per_J", "ppfd_per_klx"}));
    const double flux = 683.0 * 0.01 * 106.8569171011719;
    EXPECT_NEAR(out.result["flux_lm"].get<double>(), flux, 1e-6);
    EXPECT_NEAR(out.result["efficacy_lm_per_W"].get<double>(), flux / 10.0, 1e-6);
    EXPECT_NEAR(out.result["power_factor"].get<double>(), 10.0 / 22.0, 1e-12);
    // 0.01 W/nm: PPF = Φ (700² − 400²)/2 nm² · 1e-9 m/nm / (h c N_A) · 1e6 µmol.
    const double ppf = 0.01 * (700.0 * 700.0 - 400.0 * 400.0) / 2.0 * 1e-9 / (6.62607015e-34 * 299792458.0) /
                       6.02214076e23 * 1e6;
    EXPECT_NEAR(out.result["ppf_umol_per_s"].get<double>(), ppf, 1e-12 * ppf);
    EXPECT_NEAR(out.result["ppf_efficacy_umol_per_J"].get<double>(), ppf / 10.0, 1e-12 * ppf);
    EXPECT_EQ(out.result["R"].size(), 14u);
    // Equal-energy light: x ≈ y ≈ 1/3 (the CMF sums differ in the 4th digit), so against
    // E its purity is almost 0.
    EXPECT_NEAR(out.result["x"].get<double>(), 1.0 / 3.0, 1e-3);
    EXPECT_LT(out.result["purity"].get<double>(), 1e-3);

    std::set<std::string> figures;
    for (const auto& f : out.figures)
        figures.insert(f.id);
    EXPECT_EQ(figures, (std::set<std::string>{"spectrum", "spectrum_absolute", "photon_spectrum", "cri_bars",
                                              "chromaticity", "tm30_cvg"}));
    for (const auto& f : out.figures)
    {
        if (f.id == "chromaticity")
        {
            EXPECT_TRUE(f.equalAspect);
        }
    }
    expectNoNonFinite(out);
    std::set<std::string> tables;
    for (const auto& t : out.tables)
        tables.insert(t.id);
    EXPECT_TRUE(tables.contains("summary"));
    EXPECT_TRUE(tables.contains("r_values"));
    EXPECT_TRUE(tables.contains("photosynthetic"));
}

TEST(LampsAnalyze, RelativeSpectrumHasNoFluxAndSaysSo)
{
    const Spectrum f2 = fluorescent(2);
    const LampAnalysis a = analyzeLamp(f2, {15.23, 220.0, 0.1166});
    const Json j = analysisJson(a);
    EXPECT_TRUE(j["flux_lm"].is_null());
    EXPECT_TRUE(j["efficacy_lm_per_W"].is_null());
    EXPECT_NEAR(j["power_factor"].get<double>(), 15.23 / (220.0 * 0.1166), 1e-12);
    EXPECT_NE(j["note"].get<std::string>().find("relative spectrum"), std::string::npos);
    EXPECT_NEAR(j["dominant_wavelength_nm"].get<double>(), 577.0, 1.0); // F2 against E
    EXPECT_THROW(electricalFromOptions({{"power", "abc"}}), InputError);
    EXPECT_THROW(electricalFromOptions({{"current", "-1"}}), InputError);
}

TEST(LampsAnalyze, FarFromThePlanckianLocusEverythingMissingIsNullAndExplained)
{
    // A lamp of mercury lines and one deep-blue band: chromaticity far below the locus.
    LampModel model;
    model.name = "deep blue";
    model.lines = mercuryLines();
    model.bands = {{"blue", 450, 40, 6.0, BandShape::GaussianInEnergy}};
    const LampAnalysis a = analyzeLamp(synthesize(model), {});
    const Json j = analysisJson(a);
    for (const char* key : {"cct_K", "duv", "Ra", "R", "Rf", "Rg", "flux_lm", "efficacy_lm_per_W", "power_factor"})
        EXPECT_TRUE(j[key].is_null()) << key;
    EXPECT_NEAR(j["dominant_wavelength_nm"].get<double>(), 467.7, 0.5);
    const std::string note = j["note"];
    EXPECT_NE(note.find("no CCT"), std::string::npos) << note;
    EXPECT_NE(note.find("MODEL"), std::string::npos) << note;
    const RunOutput out = makeAnalyzeOutput(a, "model");
    expectNoNonFinite(out);
}

TEST(LampsStudy, ValidatorNamesTheField)
{
    Json study = loadJsonFile(kStudies + "fseries_vs_model.json");
    EXPECT_EQ(validationError(study), "no error");

    Json unknownCie = study;
    unknownCie["lamps"][1]["spectrum"]["cie"] = "F13";
    EXPECT_NE(validationError(unknownCie).find("lamps[1].spectrum.cie: unknown illuminant 'F13'"), std::string::npos)
        << validationError(unknownCie);

    Json missingFile = study;
    missingFile["lamps"][0]["spectrum"] = {{"file", "no_such_spectrum.csv"}};
    EXPECT_NE(validationError(missingFile).find("lamps[0].spectrum.file: no such file"), std::string::npos)
        << validationError(missingFile);

    Json badBand = study;
    badBand["lamps"][3]["spectrum"]["model"]["bands"][0]["fwhm_nm"] = -5;
    EXPECT_NE(validationError(badBand).find("lamps[3].spectrum.model.bands[0].fwhm_nm: must be positive"),
              std::string::npos)
        << validationError(badBand);

    Json typo = study;
    typo["lamps"][0]["powr_W"] = 18;
    EXPECT_NE(validationError(typo).find("lamps[0].powr_W: unknown field"), std::string::npos) << validationError(typo);

    Json article = loadJsonFile(kStudies + "article.json");
    article["article"]["electrical"][1]["power_W"] = "21,19";
    EXPECT_NE(validationError(article).find("article.electrical[1].power_W: \"21,19\" is not a plain decimal number"),
              std::string::npos)
        << validationError(article);

    Json wrongDomain = study;
    wrongDomain["domain"] = "sdre";
    EXPECT_NE(validationError(wrongDomain).find("expected 'lamps'"), std::string::npos);
}
