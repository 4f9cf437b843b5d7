// Colorimetry, CIE 13.3 and TM-30 of the Lamps core against published CIE/IES values.
#include "common/error.h"
#include "lamps/colorimetry.h"
#include "lamps/cri.h"
#include "lamps/illuminants.h"
#include "lamps/spectrum.h"
#include "lamps/tables.h"
#include "lamps/tm30.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace verstak::lamps;

namespace {

Spectrum monochromatic(double wavelengthNm)
{
    const WavelengthGrid grid{360, 830, 1};
    std::vector<double> values(grid.size(), 0.0);
    values[static_cast<std::size_t>(wavelengthNm - 360)] = 1.0;
    return Spectrum::onGrid(grid, values);
}

} // namespace

TEST(LampsTables, EmbeddedTablesHaveTheirCieShapeAndChecksums)
{
    EXPECT_EQ(cmf1931().startNm, 360);
    EXPECT_EQ(cmf1931().endNm(), 830);
    EXPECT_EQ(cmf1931().rows(), 471u);
    double sumY = 0.0;
    for (double v : cmf1931().column("y_bar"))
        sumY += v;
    EXPECT_NEAR(sumY, 106.8569171011719, 1e-9); // CIE metadata sumOfColumns
    EXPECT_DOUBLE_EQ(cmf1931().at(cmf1931().columnIndex("y_bar"), 555), 1.0);
    EXPECT_EQ(fluorescentTable().columns.size(), 12u);
    EXPECT_EQ(tcs133().columns.size(), 14u);
    EXPECT_EQ(ces99(5).columns.size(), 99u);
    EXPECT_EQ(ces99(1).rows(), 401u);
    EXPECT_EQ(daylightComponents().stepNm, 5);
}

TEST(LampsColorimetry, D65FromComponentsAt6504K)
{
    const Spectrum d65 = illuminantD65();
    const XYZ xyz = tristimulus(d65);
    EXPECT_NEAR(xyz.X, 95.047, 2e-3); // the shared README: 95.047 / 100 / 108.897
    EXPECT_NEAR(xyz.Z, 108.897, 2e-3);
    const Chromaticity xy = chromaticity(xyz);
    EXPECT_NEAR(xy.x, 0.3127, 1e-4);
    EXPECT_NEAR(xy.y, 0.3290, 1e-4);
    const auto cct = cctOhno2013(uv1960(xyz));
    ASSERT_TRUE(cct);
    EXPECT_NEAR(cct->cctK, 6504.0, 1.0);
    const CriResult cri = colourRenderingIndex(d65);
    EXPECT_NEAR(cri.Ra, 100.0, 0.05);
    for (double r : cri.R)
        EXPECT_NEAR(r, 100.0, 0.1);
    EXPECT_NEAR(tm30(d65).Rf, 100.0, 0.05);
}

TEST(LampsColorimetry, DaylightReproducesTabulatedD50)
{
    // CIE D50 at 540 nm is 100.755 (the CIE 15 method with M1, M2 rounded to 3 decimals).
    const Spectrum d50 = verstak::lamps::daylight(5000.0 * 1.4388 / 1.4380, {300, 830, 5});
    EXPECT_NEAR(d50.values()[(540 - 300) / 5], 100.755, 2e-3);
}

TEST(LampsColorimetry, IlluminantA)
{
    const Spectrum a = illuminantA();
    const XYZ xyz = tristimulus(a);
    EXPECT_NEAR(xyz.X, 109.85, 0.01); // CIE 015:2018 109.85 / 100 / 35.58
    EXPECT_NEAR(xyz.Z, 35.585, 0.01);
    const auto cct = cctOhno2013(uv1960(xyz));
    ASSERT_TRUE(cct);
    EXPECT_NEAR(cct->cctK, 2856.0, 1.0);
    EXPECT_NEAR(cct->duv, 0.0, 1e-4);
    EXPECT_NEAR(colourRenderingIndex(a).Ra, 100.0, 0.05);
    EXPECT_NEAR(tm30(a).Rf, 100.0, 0.05);
}

TEST(LampsColorimetry, PlanckianCctRecoveredWithin1K)
{
    for (double T = 2000.0; T <= 20000.0 * 1.0001; T *= 1.12)
    {
        const auto cct = cctOhno2013(uv1960(tristimulus(planckian(T))));
        ASSERT_TRUE(cct) << T;
        EXPECT_NEAR(cct->cctK, T, 1.0) << T;
        EXPECT_NEAR(cct->duv, 0.0, 1e-6) << T;
    }
    const auto last = cctOhno2013(uv1960(tristimulus(planckian(20000.0))));
    EXPECT_NEAR(last->cctK, 20000.0, 1.0);
}

TEST(LampsColorimetry, DuvSignAndParabolicBranch)
{
    // A point 0.01 above the locus at 4000 K (parabolic branch) and one 0.001 below
    // (triangular branch).
    const auto above = isotemperatureLine(4000.0, 0.01, 3).back();
    const auto cctAbove = cctOhno2013(above);
    ASSERT_TRUE(cctAbove);
    EXPECT_NEAR(cctAbove->duv, 0.01, 2e-5);
    EXPECT_NEAR(cctAbove->cctK, 4000.0, 2.0);
    const auto below = isotemperatureLine(4000.0, 0.001, 3).front();
    const auto cctBelow = cctOhno2013(below);
    ASSERT_TRUE(cctBelow);
    EXPECT_NEAR(cctBelow->duv, -0.001, 1e-6);
    EXPECT_NEAR(cctBelow->cctK, 4000.0, 0.5);
    EXPECT_FALSE(cctOhno2013({0.45, 0.30})); // far red: nearest locus point at the table's end
}

TEST(LampsColorimetry, MonochromaticLineDominantWavelength)
{
    const Chromaticity xy = chromaticity(tristimulus(monochromatic(550.0)));
    for (WhitePoint white : {WhitePoint::E, WhitePoint::D65})
    {
        const DominantWavelength d = dominantWavelength(xy, whitePointChromaticity(white));
        EXPECT_FALSE(d.complementary);
        EXPECT_NEAR(d.wavelengthNm, 550.0, 1e-6);
        EXPECT_NEAR(d.purity, 1.0, 1e-9);
    }
}

TEST(LampsColorimetry, PurpleGivesComplementaryWavelength)
{
    const WavelengthGrid grid{360, 830, 1};
    std::vector<double> values(grid.size(), 0.0);
    values[450 - 360] = 1.0;
    values[650 - 360] = 3.0;
    const Chromaticity xy = chromaticity(tristimulus(Spectrum::onGrid(grid, values)));
    const DominantWavelength d = dominantWavelength(xy, whitePointChromaticity(WhitePoint::E));
    EXPECT_TRUE(d.complementary);
    EXPECT_GT(d.wavelengthNm, 490.0);
    EXPECT_LT(d.wavelengthNm, 570.0);
    EXPECT_GT(d.purity, 0.0);
    EXPECT_LE(d.purity, 1.0 + 1e-12);
    EXPECT_THROW(dominantWavelength({1.0 / 3.0, 1.0 / 3.0}, whitePointChromaticity(WhitePoint::E)), verstak::NumericError);
}

// CIE 015:2004 Table T.7 chromaticities and CIE 13.3 Ra of F1…F12 (CIE 15:2004 Table T.8).
struct PublishedF
{
    double x, y;
    int Ra;
};
static const PublishedF kPublished[12] = {{0.3131, 0.3371, 76}, {0.3721, 0.3751, 64}, {0.4091, 0.3941, 57},
                                          {0.4402, 0.4031, 51}, {0.3138, 0.3452, 72}, {0.3779, 0.3882, 59},
                                          {0.3129, 0.3292, 90}, {0.3458, 0.3586, 95}, {0.3741, 0.3727, 90},
                                          {0.3458, 0.3588, 81}, {0.3805, 0.3769, 83}, {0.4370, 0.4042, 83}};

TEST(LampsColorimetry, FluorescentSeriesChromaticityAndRa)
{
    for (int n = 1; n <= 12; ++n)
    {
        const Spectrum f = fluorescent(n);
        const Chromaticity xy = chromaticity(tristimulus(f));
        const PublishedF& p = kPublished[n - 1];
        EXPECT_NEAR(xy.x, p.x, 5e-5) << "F" << n;
        EXPECT_NEAR(xy.y, p.y, 5e-5) << "F" << n;
        const CriResult cri = colourRenderingIndex(f);
        EXPECT_EQ(cri.stepNm, 5);
        if (n == 8)
        {
            // F8 comes out at 95.50 (CCT 4997 K, Planckian reference, 3 K below the
            // 5000 K switch to daylight); the published integer is 95.
            EXPECT_NEAR(cri.Ra, 95.0, 0.51);
            EXPECT_LT(cri.cctK, 5000.0);
        }
        else
            EXPECT_EQ(static_cast<int>(std::lround(cri.Ra)), p.Ra) << "F" << n << " Ra " << cri.Ra;
    }
}

TEST(LampsTm30, FluorescentF1F2AgainstTheOfficialCalculator)
{
    const Tm30Result f1 = tm30(fluorescent(1));
    const Tm30Result f2 = tm30(fluorescent(2));
    EXPECT_EQ(f1.stepNm, 5);
    EXPECT_NEAR(f1.Rf, 80.6, 0.05);
    EXPECT_NEAR(f2.Rf, 70.1, 0.05);
    EXPECT_NEAR(f2.Rg, 86.0, 0.5);
    // F2 (≈4225 K) uses the Planckian/daylight blend of CIE 224 §4.2.
    EXPECT_NE(f2.reference.find("mix"), std::string::npos) << f2.reference;
    int samples = 0;
    for (const auto& bin : f2.bins)
    {
        EXPECT_GT(bin.samples, 0);
        samples += bin.samples;
        EXPECT_TRUE(std::isfinite(bin.chromaShift) && std::isfinite(bin.hueShift));
    }
    EXPECT_EQ(samples, 99);
    const ColourVectorGraphic cvg = colourVectorGraphic(f2);
    for (std::size_t j = 0; j < 16; ++j)
        EXPECT_NEAR(std::hypot(cvg.referenceX[j], cvg.referenceY[j]), 1.0, 1e-12);
}

TEST(LampsTm30, OneNanometreSpectrumAgreesWithFiveNanometre)
{
    // F2 interpolated to 1 nm is evaluated with the 1 nm CES; it stays close to 5 nm.
    const Spectrum f2 = fluorescent(2).resampled({380, 780, 1}, Interpolation::Sprague);
    const Tm30Result fine = tm30(f2);
    EXPECT_EQ(fine.stepNm, 1);
    EXPECT_NEAR(fine.Rf, 70.1, 0.6);
    EXPECT_NEAR(colourRenderingIndex(f2).Ra, 64.2, 0.6);
}

TEST(LampsSpectrum, SpragueInterpolation)
{
    // Interior intervals reproduce a cubic exactly; tabulated points are copied.
    std::vector<double> cubic;
    for (int k = 0; k < 20; ++k)
    {
        const double l = 400 + 5.0 * k;
        cubic.push_back(1e-6 * (l - 450) * (l - 450) * (l - 470) + 0.01 * l);
    }
    const Spectrum s = Spectrum::onGrid({400, 495, 5}, cubic);
    const auto fine = s.sample({410, 485, 1}, Interpolation::Sprague);
    for (std::size_t i = 0; i < fine.size(); ++i)
    {
        const double l = 410.0 + static_cast<double>(i);
        EXPECT_NEAR(fine[i], 1e-6 * (l - 450) * (l - 450) * (l - 470) + 0.01 * l, 1e-9) << l;
    }
    const auto linear = s.sample({400, 405, 1}, Interpolation::Linear);
    EXPECT_NEAR(linear[2], cubic[0] + 0.4 * (cubic[1] - cubic[0]), 1e-12);
    // Outside the measured range there is no extrapolation.
    EXPECT_EQ(s.sample({390, 395, 5})[0], 0.0);
}

TEST(LampsPhotometry, FluxOfAnAbsoluteSpectrum)
{
    const WavelengthGrid grid{360, 830, 1};
    const Spectrum flat = Spectrum::onGrid(grid, std::vector<double>(grid.size(), 0.01), SpectrumUnit::WattsPerNanometre);
    const auto flux = luminousFlux(flat);
    ASSERT_TRUE(flux);
    EXPECT_NEAR(*flux, 683.0 * 0.01 * 106.8569171011719, 1e-9);
    EXPECT_FALSE(luminousFlux(flat.withUnit(SpectrumUnit::Relative)));
}
