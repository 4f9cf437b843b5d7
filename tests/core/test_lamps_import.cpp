// Importing measured spectra: the formats spectroradiometers write, and clear errors
// with the file and line for bad files.
#include "common/error.h"
#include "lamps/colorimetry.h"
#include "lamps/cri.h"
#include "lamps/illuminants.h"
#include "lamps/import.h"

#include <gtest/gtest.h>

#include "scratch_folder.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

using namespace verstak;
using namespace verstak::lamps;

namespace {

/// F2 written as text lines "<λ><separator><value>" with optional decimal comma.
std::string f2Text(const std::string& separator, bool decimalComma, const std::string& header = {})
{
    const Spectrum f2 = fluorescent(2);
    std::string text = header;
    for (std::size_t i = 0; i < f2.size(); ++i)
    {
        char value[32];
        std::snprintf(value, sizeof value, "%.4f", f2.values()[i]);
        std::string v = value;
        if (decimalComma)
            for (char& c : v)
                if (c == '.')
                    c = ',';
        text += std::to_string(static_cast<int>(f2.wavelengths()[i])) + separator + v + "\n";
    }
    return text;
}

/// A spectrum text of `n` lines 380, 385, … with value 1 except where overridden.
std::string gridText(int firstNm, int lastNm, int stepNm)
{
    std::string text;
    for (int l = firstNm; l <= lastNm; l += stepNm)
        text += std::to_string(l) + ";1.0\n";
    return text;
}

std::string messageOf(const std::string& text, const std::string& source = "bad.csv")
{
    try
    {
        parseSpectrumText(text, source);
    }
    catch (const InputError& e)
    {
        return e.what();
    }
    return "no error";
}

void expectSameAsF2(const Spectrum& s)
{
    ASSERT_EQ(s.size(), 81u);
    EXPECT_DOUBLE_EQ(s.minWavelength(), 380.0);
    const Chromaticity xy = chromaticity(tristimulus(s));
    EXPECT_NEAR(xy.x, 0.3721, 5e-5);
    EXPECT_NEAR(xy.y, 0.3751, 5e-5);
}

} // namespace

TEST(LampsImport, SpaceSeparatedDecimalCommaWithMetadata)
{
    const std::string header = "Specbos 1211 export\nDate: 12.03.2019 10:15\nIntegration time [ms]: 120\n\n"
                               "Wavelength [nm]\tvalue\n";
    const std::string text = header + f2Text(" ", true);
    const Spectrum s = parseSpectrumText(text, "lamp.txt");
    expectSameAsF2(s);
    EXPECT_FALSE(s.isAbsolute());
    EXPECT_EQ(s.name(), "lamp");
    EXPECT_NE(s.notes.front().find("data from line 6"), std::string::npos) << s.notes.front();
}

TEST(LampsImport, SemicolonCommaTabAndCommaSpaceVariants)
{
    expectSameAsF2(parseSpectrumText(f2Text(";", false), "a.csv"));
    expectSameAsF2(parseSpectrumText(f2Text(";", true), "b.csv"));
    expectSameAsF2(parseSpectrumText(f2Text(",", false, "wavelength_nm,F2\n"), "c.csv"));
    expectSameAsF2(parseSpectrumText(f2Text("\t", true, "# comment line\nnm\tW\n"), "d.tsv"));
    expectSameAsF2(parseSpectrumText(f2Text(", ", false), "e.csv"));
    expectSameAsF2(parseSpectrumText("\xef\xbb\xbf" + f2Text("  ", false), "bom.txt"));
}

TEST(LampsImport, DescendingFileAndSecondValueColumn)
{
    std::string text = "lambda;dark;signal\n";
    for (int l = 780; l >= 380; l -= 2)
        text += std::to_string(l) + ";0.0;" + std::to_string(l) + "e-3\n";
    ImportOptions options;
    options.valueColumnName = "signal";
    const Spectrum s = parseSpectrumText(text, "desc.csv", options);
    EXPECT_DOUBLE_EQ(s.minWavelength(), 380.0);
    EXPECT_DOUBLE_EQ(s.values().front(), 0.38);
    ASSERT_TRUE(s.regularGrid());
    EXPECT_EQ(s.regularGrid()->stepNm, 2);
    options = {};
    options.valueColumn = 2;
    EXPECT_DOUBLE_EQ(parseSpectrumText(text, "desc.csv", options).values().back(), 0.78);
}

TEST(LampsImport, AbsoluteUnitsAreRecognisedAndScaled)
{
    std::string text = "Spectral radiant flux [mW/nm]\n";
    for (int l = 360; l <= 830; ++l)
        text += std::to_string(l) + " 10\n";
    const Spectrum s = parseSpectrumText(text, "abs.txt");
    EXPECT_TRUE(s.isAbsolute());
    EXPECT_DOUBLE_EQ(s.values().front(), 0.01);
    EXPECT_NEAR(*luminousFlux(s), 683.0 * 0.01 * 106.8569171011719, 1e-9);
    EXPECT_DOUBLE_EQ(parseSpectrumText("value, \xc2\xb5W/nm\n" + gridText(380, 780, 5), "u.csv").values()[0], 1e-6);
    EXPECT_DOUBLE_EQ(parseSpectrumText("flux (W / nm)\n" + gridText(380, 780, 5), "w.csv").values()[0], 1.0);
    EXPECT_TRUE(parseSpectrumText("flux (W / nm)\n" + gridText(380, 780, 5), "w.csv").isAbsolute());
    // Irradiance units are not spectral flux: relative.
    std::string irradiance = "W/(m2 nm)\n" + gridText(380, 780, 5);
    EXPECT_FALSE(parseSpectrumText(irradiance, "irr.csv").isAbsolute());
}

TEST(LampsImport, SmallNegativeNoiseIsZeroedAndSaid)
{
    std::string text = gridText(380, 780, 5);
    text.replace(text.find("400;1.0"), 7, "400;-0.005");
    const Spectrum s = parseSpectrumText(text, "noise.csv");
    EXPECT_EQ(s.values()[4], 0.0);
    bool said = false;
    for (const auto& n : s.notes)
        said = said || n.find("small negative") != std::string::npos;
    EXPECT_TRUE(said);
}

TEST(LampsImport, ErrorsNameFileAndLine)
{
    std::string nan = gridText(380, 780, 5);
    nan.replace(nan.find("450;1.0"), 7, "450;NaN");
    EXPECT_EQ(messageOf(nan), "bad.csv:15: the value is not a finite number (\"NaN\")");

    std::string negative = gridText(380, 780, 5);
    negative.replace(negative.find("500;1.0"), 7, "500;-0.5");
    EXPECT_NE(messageOf(negative).find("bad.csv:25: negative value -0.5 at 500 nm"), std::string::npos)
        << messageOf(negative);

    std::string repeated = gridText(380, 780, 5);
    repeated.replace(repeated.find("410;1.0"), 7, "400;1.0");
    EXPECT_NE(messageOf(repeated).find("bad.csv:7: wavelength 400 nm after 405 nm"), std::string::npos)
        << messageOf(repeated);

    std::string interrupted = gridText(380, 780, 5);
    interrupted.replace(interrupted.find("600;1.0"), 7, "600;oops");
    EXPECT_NE(messageOf(interrupted).find("bad.csv:45: expected a wavelength and a value"), std::string::npos)
        << messageOf(interrupted);

    std::string gap = gridText(380, 780, 5);
    gap.insert(gap.find("600;1.0"), "\n");
    EXPECT_NE(messageOf(gap).find("bad.csv:45: empty line inside the data"), std::string::npos) << messageOf(gap);

    EXPECT_NE(messageOf(gridText(450, 780, 5)).find("bad.csv: the wavelength range 450–780 nm is too narrow"),
              std::string::npos)
        << messageOf(gridText(450, 780, 5));
    EXPECT_NE(messageOf("just text\nno numbers here\n").find("bad.csv: no data found"), std::string::npos);
    EXPECT_NE(messageOf("380;1\n385;2\n").find("only 2 data lines"), std::string::npos);

    std::string micrometres;
    for (int k = 0; k <= 40; ++k)
        micrometres += "0." + std::to_string(380 + 10 * k) + " 1\n";
    EXPECT_NE(messageOf(micrometres).find("look like µm"), std::string::npos) << messageOf(micrometres);

    std::string shortLine = gridText(380, 780, 5);
    shortLine.replace(shortLine.find("420;1.0"), 7, "420");
    EXPECT_NE(messageOf(shortLine).find("bad.csv:9:"), std::string::npos) << messageOf(shortLine);

    try
    {
        importSpectrum("/nonexistent/lamp.csv");
        FAIL() << "no error";
    }
    catch (const InputError& e)
    {
        EXPECT_EQ(e.where(), "/nonexistent/lamp.csv");
    }
}

TEST(LampsImport, FileRoundTripGivesTheSameCri)
{
    const auto path = verstak::test::scratchPath("f7.txt");
    {
        std::ofstream out(path);
        out << "Title: F7\n" << f2Text(" ", true).size() << "\n"; // a metadata line that is a lone number
        const Spectrum f7 = fluorescent(7);
        for (std::size_t i = 0; i < f7.size(); ++i)
            out << f7.wavelengths()[i] << "\t" << f7.values()[i] << "\n";
    }
    const Spectrum imported = importSpectrum(path.string());
    std::filesystem::remove(path);
    EXPECT_NEAR(colourRenderingIndex(imported).Ra, colourRenderingIndex(fluorescent(7)).Ra, 1e-9);
}
