// Photon quantities of the Lamps core (PPF, bands, µmol/J, PPFD per klx) against closed
// forms: an equal-energy spectrum, a blackbody (Planck's law integrated by its series),
// a single line from E = h·c/λ; the absolute scaling and the new study fields.
#include "common/error.h"
#include "lamps/analysis.h"
#include "lamps/colorimetry.h"
#include "lamps/illuminants.h"
#include "lamps/import.h"
#include "lamps/photon.h"
#include "lamps/run.h"
#include "lamps/study.h"
#include "lamps/tables.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace verstak;
using namespace verstak::lamps;

namespace {

// µmol per joule of photons at 1 nm: 1e-9 m / (h c) photons per J·nm, / N_A, × 1e6.
// Written out from the CODATA values, not taken from the code under test.
const double kUmolPerJnm = 1e-9 / (6.62607015e-34 * 299792458.0) / 6.02214076e23 * 1e6;

Spectrum flat(double wattsPerNm, int stepNm)
{
    const WavelengthGrid grid{380, 780, stepNm};
    return Spectrum::onGrid(grid, std::vector<double>(grid.size(), wattsPerNm), SpectrumUnit::WattsPerNanometre, "flat");
}

/// A triangle of height 1 W/nm and base ±1 nm around `centreNm` (1 W), on a 1 nm grid.
Spectrum line(int centreNm)
{
    const WavelengthGrid grid{380, 780, 1};
    std::vector<double> values(grid.size(), 0.0);
    values[static_cast<std::size_t>(centreNm - 380)] = 1.0;
    return Spectrum::onGrid(grid, values, SpectrumUnit::WattsPerNanometre, "line");
}

// Planck's law in W/nm up to a constant: λ⁻⁵ / (exp(c2/(λT)) − 1), λ in nm, c2 = h c / k.
constexpr double kC2nmK = 1.438776877e7;
double planckShape(double nm, double T)
{
    return std::pow(nm, -5.0) / std::expm1(kC2nmK / (nm * T));
}

/// ∫ λ·planckShape dλ over [a, b] nm in closed form: with x = c2/(λT) it is
/// (T/c2)³ ∫ x²/(eˣ − 1) dx, and ∫ x² e^(−kx) dx = −e^(−kx)(x²/k + 2x/k² + 2/k³).
double planckPhotonIntegral(double a, double b, double T)
{
    const double x1 = kC2nmK / (b * T), x2 = kC2nmK / (a * T); // x1 < x2
    auto antiderivative = [](double x, int k) {
        const double kk = k;
        return -std::exp(-kk * x) * (x * x / kk + 2.0 * x / (kk * kk) + 2.0 / (kk * kk * kk));
    };
    double sum = 0.0;
    for (int k = 1; k < 60; ++k)
        sum += antiderivative(x2, k) - antiderivative(x1, k);
    return std::pow(T / kC2nmK, 3.0) * sum;
}

std::string studyError(Json study)
{
    try
    {
        (void)parseStudy(study, std::string(VERSTAK_SOURCE_DIR) + "/resources/studies/lamps/edited.json");
    }
    catch (const InputError& e)
    {
        return e.what();
    }
    return "no error";
}

} // namespace

TEST(LampsPhoton, CodataConstantsAreTheExactSiValues)
{
    EXPECT_EQ(kPlanckConstant, 6.62607015e-34);
    EXPECT_EQ(kSpeedOfLight, 299792458.0);
    EXPECT_EQ(kAvogadroConstant, 6.02214076e23);
}

TEST(LampsPhoton, EqualEnergySpectrumMatchesTheClosedForm)
{
    // Φ = 0.01 W/nm: N(a, b) = Φ (b² − a²)/2 · 1e-9/(h c N_A) · 1e6 µmol/s.
    const double phi = 0.01;
    auto closed = [&](double a, double b) { return phi * (b * b - a * a) / 2.0 * kUmolPerJnm; };
    for (int step : {1, 5})
    {
        const PhotonQuantities q = photonQuantities(flat(phi, step), 18.0);
        ASSERT_TRUE(q.ppfUmolPerS);
        EXPECT_NEAR(*q.ppfUmolPerS / closed(400, 700), 1.0, 1e-12);
        EXPECT_NEAR(*q.bandUmolPerS[0] / closed(400, 500), 1.0, 1e-12);
        EXPECT_NEAR(*q.bandUmolPerS[1] / closed(500, 600), 1.0, 1e-12);
        EXPECT_NEAR(*q.bandUmolPerS[2] / closed(600, 700), 1.0, 1e-12);
        EXPECT_NEAR(*q.bandUmolPerS[3] / closed(700, 780), 1.0, 1e-12);
        EXPECT_NEAR(q.bandFraction[0], (500.0 * 500 - 400.0 * 400) / (780.0 * 780 - 400.0 * 400), 1e-12);
        EXPECT_NEAR(q.parFraction, (700.0 * 700 - 400.0 * 400) / (780.0 * 780 - 400.0 * 400), 1e-12);
        EXPECT_NEAR(*q.ppfEfficacyUmolPerJ, closed(400, 700) / 18.0, 1e-12);
        // 3 W of light between 400 and 700 nm: 1 W at 550 nm would be 4.598 µmol/s.
        EXPECT_NEAR(*q.ppfUmolPerS, 13.79, 0.01);
    }
}

TEST(LampsPhoton, BlackbodyMatchesPlancksLawIntegratedBySeries)
{
    for (double T : {2856.0, 6500.0})
    {
        std::vector<double> nm, values;
        for (double w = 380.0; w <= 780.0 + 1e-9; w += 0.5)
        {
            nm.push_back(w);
            values.push_back(1e15 * planckShape(w, T));
        }
        const Spectrum body(nm, values, SpectrumUnit::WattsPerNanometre, "blackbody");
        // The spectrum is read as linear between its 0.5 nm samples: an error ~ h²·Φ''/12.
        EXPECT_NEAR(photonFluxUmolPerS(body, 400, 700) / (1e15 * kUmolPerJnm * planckPhotonIntegral(400, 700, T)), 1.0,
                    5e-5)
            << T;
        EXPECT_NEAR(photonFluxUmolPerS(body, 700, 780) / (1e15 * kUmolPerJnm * planckPhotonIntegral(700, 780, T)), 1.0,
                    5e-5)
            << T;
        // Ratios do not depend on the scale: a relative blackbody gives the same fractions.
        const PhotonQuantities q = photonQuantities(body.withUnit(SpectrumUnit::Relative), std::nullopt);
        EXPECT_FALSE(q.ppfUmolPerS);
        EXPECT_NEAR(q.parFraction, planckPhotonIntegral(400, 700, T) / planckPhotonIntegral(400, 780, T), 5e-5);
    }
}

TEST(LampsPhoton, OneWattAt550nmIsLambdaOverHc)
{
    // E = h c / λ: 1 W at 550 nm is 550e-9 / (h c) photons/s = 4.5977 µmol/s, all green.
    const PhotonQuantities q = photonQuantities(line(550), 1.0);
    const double expected = 550e-9 / (6.62607015e-34 * 299792458.0) / 6.02214076e23 * 1e6;
    EXPECT_NEAR(expected, 4.5977, 1e-4);
    EXPECT_NEAR(*q.ppfUmolPerS, expected, 1e-12 * expected);
    EXPECT_NEAR(*q.bandUmolPerS[1], expected, 1e-12 * expected);
    EXPECT_DOUBLE_EQ(q.bandFraction[1], 1.0);
    EXPECT_DOUBLE_EQ(q.bandFraction[0] + q.bandFraction[2] + q.bandFraction[3], 0.0);
    EXPECT_NEAR(*q.ppfEfficacyUmolPerJ, expected, 1e-12 * expected);
    // Its luminous flux is 683 lm/W · ȳ(550) = 683 · 0.994950 (CIE 1931 table) · 1 W.
    EXPECT_NEAR(*q.ppfdPerKlx, 1000.0 * expected / (683.0 * 0.994950), 1e-6);
    EXPECT_NEAR(spectralPhotonFlux(1.0, 550.0), expected, 1e-12 * expected);
}

TEST(LampsPhoton, ALineOnABandEdgeIsSplitInTheRatioOfItsHalves)
{
    // Triangle 499–501 nm: the halves hold 1/2 W each, at mean wavelengths 500 ∓ 1/3 nm.
    const PhotonQuantities q = photonQuantities(line(500), std::nullopt);
    const double blue = 0.5 * (500.0 - 1.0 / 3.0), green = 0.5 * (500.0 + 1.0 / 3.0);
    EXPECT_NEAR(q.bandFraction[0], blue / (blue + green), 1e-12);
    EXPECT_NEAR(q.bandFraction[1], green / (blue + green), 1e-12);
}

TEST(LampsPhoton, ScalingToAMeasuredFluxMakesTheSpectrumAbsolute)
{
    const Spectrum f2 = fluorescent(2);
    const Spectrum scaled = scaledToLuminousFlux(f2, 643.66);
    EXPECT_TRUE(scaled.isAbsolute());
    EXPECT_NEAR(*luminousFlux(scaled), 643.66, 1e-9);
    EXPECT_NE(scaled.notes.back().find("luminous flux 643.66 lm"), std::string::npos);
    // PPFD per klx is a property of the shape: the same before and after scaling.
    const PhotonQuantities relative = photonQuantities(f2, std::nullopt);
    const PhotonQuantities absolute = photonQuantities(scaled, 15.23);
    EXPECT_NEAR(*relative.ppfdPerKlx, *absolute.ppfdPerKlx, 1e-9 * *absolute.ppfdPerKlx);
    EXPECT_NEAR(*absolute.ppfUmolPerS, 643.66 * *absolute.ppfdPerKlx / 1000.0, 1e-9);
    // A cool-white halophosphate lamp gives about 13 µmol m⁻² s⁻¹ per klx.
    EXPECT_GT(*absolute.ppfdPerKlx, 12.0);
    EXPECT_LT(*absolute.ppfdPerKlx, 15.0);

    const Spectrum watts = scaledToRadiantFlux(flat(1.0, 5), 4.0);
    EXPECT_NEAR(radiantIntegral(watts, 380, 780), 4.0, 1e-12);
    EXPECT_THROW(scaledToLuminousFlux(Spectrum({900, 1000}, {1, 1}, SpectrumUnit::Relative), 100.0), NumericError);
}

TEST(LampsPhoton, AnalyzeReportsThePhotonQuantities)
{
    const LampAnalysis a = analyzeLamp(scaledToLuminousFlux(fluorescent(1), 609.24), {15.37, 220.0, 0.1177});
    const Json j = analysisJson(a);
    const double ppf = j["ppf_umol_per_s"].get<double>();
    EXPECT_NEAR(j["ppf_efficacy_umol_per_J"].get<double>(), ppf / 15.37, 1e-12);
    EXPECT_NEAR(j["blue_umol_per_s"].get<double>() + j["green_umol_per_s"].get<double>() +
                    j["red_umol_per_s"].get<double>(),
                ppf, 1e-9 * ppf);
    EXPECT_NEAR(j["blue_fraction"].get<double>() + j["green_fraction"].get<double>() + j["red_fraction"].get<double>() +
                    j["far_red_fraction"].get<double>(),
                1.0, 1e-12);
    EXPECT_NEAR(j["par_fraction"].get<double>(), 1.0 - j["far_red_fraction"].get<double>(), 1e-12);

    const Json relative = analysisJson(analyzeLamp(fluorescent(1), {15.37, 220.0, 0.1177}));
    EXPECT_TRUE(relative["ppf_umol_per_s"].is_null());
    EXPECT_TRUE(relative["ppf_efficacy_umol_per_J"].is_null());
    EXPECT_NEAR(relative["ppfd_per_klx"].get<double>(), j["ppfd_per_klx"].get<double>(), 1e-9);
    EXPECT_NE(relative["note"].get<std::string>().find("PPF"), std::string::npos);
}

TEST(LampsPhoton, CommandLineOptionsAreRangeChecked)
{
    EXPECT_NEAR(*electricalFromOptions({{"power", "15.37"}}).powerW, 15.37, 1e-12);
    try
    {
        (void)electricalFromOptions({{"voltage", "1e9"}});
        ADD_FAILURE() << "no error";
    }
    catch (const InputError& e)
    {
        EXPECT_NE(std::string(e.what()).find("--voltage: expected 0.1…100000, found 1000000000"), std::string::npos)
            << e.what();
    }
    EXPECT_THROW(scaledByOptions(fluorescent(2), {{"flux", "600"}, {"radiant-flux", "2"}}), InputError);
    EXPECT_NEAR(*luminousFlux(scaledByOptions(fluorescent(2), {{"flux", "600"}})), 600.0, 1e-9);
    EXPECT_TRUE(importOptionsFromOptions({{"wavelength-unit", "um"}}).wavelengthsInMicrometres);
    EXPECT_THROW(importOptionsFromOptions({{"wavelength-unit", "inch"}}), InputError);
    EXPECT_THROW(importOptionsFromOptions({{"column", "1.5"}}), InputError);
    EXPECT_EQ(importOptionsFromOptions({{"column", "3"}}).valueColumn, 3u);
}

TEST(LampsPhoton, WavelengthsInMicrometresAreConverted)
{
    std::string nm = "wavelength,value\n", um = nm;
    for (int w = 380; w <= 780; w += 5)
    {
        nm += std::to_string(w) + "," + std::to_string(1.0 + w / 1000.0) + "\n";
        um += std::to_string(w / 1000.0) + "," + std::to_string(1.0 + w / 1000.0) + "\n";
    }
    ImportOptions micro;
    micro.wavelengthsInMicrometres = true;
    const Spectrum a = parseSpectrumText(nm, "a.csv"), b = parseSpectrumText(um, "b.csv", micro);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i)
        EXPECT_NEAR(a.wavelengths()[i], b.wavelengths()[i], 1e-9);
    try
    {
        (void)parseSpectrumText(um, "b.csv");
        ADD_FAILURE() << "µm not detected";
    }
    catch (const InputError& e)
    {
        EXPECT_NE(std::string(e.what()).find("look like µm"), std::string::npos) << e.what();
    }
}

TEST(LampsPhoton, StudyFieldsAreValidatedAndNamed)
{
    const Json base = Json::parse(R"({"verstak": 1, "domain": "lamps",
        "lamps": [{"name": "a", "spectrum": {"cie": "F2", "scale_to_flux_lm": 643.66},
                   "power_W": 15.23, "voltage_V": 220, "current_A": 0.1166}]})");
    EXPECT_EQ(studyError(base), "no error");
    const Study study = parseStudy(base, "s.json");
    const Spectrum s = loadSpectrum(study.lamps[0]);
    EXPECT_NEAR(*luminousFlux(s), 643.66, 1e-9);

    auto withLamp = [&](const std::string& key, const Json& value) {
        Json edited = base;
        edited["lamps"][0][key] = value;
        return studyError(edited);
    };
    EXPECT_NE(withLamp("power_W", -1).find("lamps[0].power_W: expected 0.001…100000, found -1"), std::string::npos)
        << withLamp("power_W", -1);
    EXPECT_NE(withLamp("voltage_V", 0).find("lamps[0].voltage_V: expected 0.1…100000"), std::string::npos);
    EXPECT_NE(withLamp("current_A", 1e6).find("lamps[0].current_A: expected 1e-06…10000"), std::string::npos)
        << withLamp("current_A", 1e6);
    EXPECT_NE(withLamp("power_W", "15").find("lamps[0].power_W"), std::string::npos);

    auto withSpectrum = [&](const std::string& key, const Json& value) {
        Json edited = base;
        edited["lamps"][0]["spectrum"][key] = value;
        return studyError(edited);
    };
    EXPECT_NE(withSpectrum("scale_to_flux_lm", 0).find("lamps[0].spectrum.scale_to_flux_lm: expected 0.001…1e+07"),
              std::string::npos)
        << withSpectrum("scale_to_flux_lm", 0);
    EXPECT_NE(withSpectrum("scale_to_radiant_W", 2.0).find("not both"), std::string::npos);
    EXPECT_NE(withSpectrum("wavelength_unit", "um").find("lamps[0].spectrum.wavelength_unit: only applies to a spectrum file"),
              std::string::npos)
        << withSpectrum("wavelength_unit", "um");
    // A file's import options are checked against the file when the study is read.
    const auto path = std::filesystem::temp_directory_path() / "verstak_photon_study_spectrum.csv";
    {
        std::ofstream out(path);
        out << "wavelength,value\n";
        for (int w = 380; w <= 780; w += 5)
            out << w << ",1\n";
    }
    Json file = base;
    file["lamps"][0]["spectrum"] = {{"file", path.string()}, {"column", 2}};
    EXPECT_NE(studyError(file).find("lamps[0].spectrum: " + path.string() + ":2: no value column 2"), std::string::npos)
        << studyError(file);
    file["lamps"][0]["spectrum"] = {{"file", path.string()}, {"unit", "W/nm"}, {"scale_to_radiant_W", 2.0}};
    EXPECT_EQ(studyError(file), "no error");
    EXPECT_NEAR(radiantIntegral(loadSpectrum(parseStudy(file, "s.json").lamps[0]), 380, 780), 2.0, 1e-12);
    std::filesystem::remove(path);
}
