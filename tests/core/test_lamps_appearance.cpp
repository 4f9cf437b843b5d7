// CIEDE2000 against Sharma, Wu, Dalal (2005) Table 1; Bradford, sRGB, test colours.
#include "lamps/appearance.h"
#include "lamps/illuminants.h"
#include "lamps/model.h"
#include "lamps/colorimetry.h"

#include <gtest/gtest.h>

using namespace verstak::lamps;

TEST(LampsCiede2000, SharmaWuDalalTestPairs)
{
    struct Pair
    {
        Lab first, second;
        double dE;
    };
    // Pairs 1–6, 17–20, 25, 26, 34 of Table 1 (Color Res. Appl. 30 (2005) p. 24).
    const Pair pairs[] = {
        {{50.0000, 2.6772, -79.7751}, {50.0000, 0.0000, -82.7485}, 2.0425},
        {{50.0000, 3.1571, -77.2803}, {50.0000, 0.0000, -82.7485}, 2.8615},
        {{50.0000, 2.8361, -74.0200}, {50.0000, 0.0000, -82.7485}, 3.4412},
        {{50.0000, -1.3802, -84.2814}, {50.0000, 0.0000, -82.7485}, 1.0000},
        {{50.0000, -1.1848, -84.8006}, {50.0000, 0.0000, -82.7485}, 1.0000},
        {{50.0000, -0.9009, -85.5211}, {50.0000, 0.0000, -82.7485}, 1.0000},
        {{50.0000, 2.5000, 0.0000}, {73.0000, 25.0000, -18.0000}, 27.1492},
        {{50.0000, 2.5000, 0.0000}, {61.0000, -5.0000, 29.0000}, 22.8977},
        {{50.0000, 2.5000, 0.0000}, {56.0000, -27.0000, -3.0000}, 31.9030},
        {{50.0000, 2.5000, 0.0000}, {58.0000, 24.0000, 15.0000}, 19.4535},
        {{60.2574, -34.0099, 36.2677}, {60.4626, -34.1751, 39.4387}, 1.2644},
        {{63.0109, -31.0961, -5.8663}, {62.8187, -29.7946, -4.0864}, 1.2630},
        {{2.0776, 0.0795, -1.1350}, {0.9033, -0.0636, -0.5514}, 0.9082},
    };
    for (const auto& p : pairs)
    {
        EXPECT_NEAR(ciede2000(p.first, p.second), p.dE, 5e-5) << p.first.L << " " << p.first.a << " " << p.first.b;
        EXPECT_NEAR(ciede2000(p.second, p.first), p.dE, 5e-5); // symmetric
    }
    EXPECT_EQ(ciede2000({50, 10, 10}, {50, 10, 10}), 0.0);
}

TEST(LampsAppearance, BradfordMapsWhiteToWhite)
{
    const XYZ a = tristimulus(illuminantA());
    const XYZ source{a.X / 100.0, 1.0, a.Z / 100.0};
    const XYZ mapped = adaptBradford(source, source, srgbWhite());
    EXPECT_NEAR(mapped.X, srgbWhite().X, 1e-6);
    EXPECT_NEAR(mapped.Y, 1.0, 1e-6);
    EXPECT_NEAR(mapped.Z, srgbWhite().Z, 1e-6);
}

TEST(LampsAppearance, SrgbEncodingAndClippingFlag)
{
    const SrgbColour white = xyzToSrgb(srgbWhite());
    EXPECT_EQ(white.hex, "#ffffff");
    EXPECT_FALSE(white.clipped);
    const SrgbColour grey = xyzToSrgb({0.2 * srgbWhite().X, 0.2, 0.2 * srgbWhite().Z});
    EXPECT_EQ(grey.encoded[0], 124); // 1.055·0.2^(1/2.4) − 0.055 = 0.4845 → 124
    EXPECT_FALSE(grey.clipped);
    // A saturated spectral green lies outside sRGB: flagged, not silently clipped.
    const Chromaticity g = spectralLocus()[520 - 360].xy;
    const SrgbColour green = xyzToSrgb({0.3 * g.x / g.y, 0.3, 0.3 * (1 - g.x - g.y) / g.y});
    EXPECT_TRUE(green.clipped);
    EXPECT_NE(green.clippedChannels.find("<0"), std::string::npos);
}

TEST(LampsAppearance, TestColoursAreModelsAndRenderIdenticallyUnderTheReference)
{
    const auto& colours = articleTestColours();
    ASSERT_EQ(colours.size(), 8u);
    for (const auto& c : colours)
    {
        EXPECT_NE(c.model.find("model"), std::string::npos) << c.id;
        for (double r : c.reflectance.values())
        {
            EXPECT_GE(r, 0.0);
            EXPECT_LE(r, 1.0);
        }
    }
    const Spectrum d65 = illuminantD65({360, 830, 1});
    for (const auto& r : renderColours(d65, d65, colours))
        EXPECT_NEAR(r.deltaE00, 0.0, 1e-9) << r.id;
    // Under D65 the models show their named hues: red has R as its largest channel, blue B.
    const auto underD65 = renderColours(d65, d65, colours);
    EXPECT_GT(underD65[0].srgbLamp.encoded[0], underD65[0].srgbLamp.encoded[2]);
    EXPECT_GT(underD65[4].srgbLamp.encoded[2], underD65[4].srgbLamp.encoded[0]);
    // Under a blue-heavy aquarium-type model the colours shift measurably.
    LampModel model;
    model.name = "blue";
    model.lines = mercuryLines();
    model.bands = {{"blue", 450, 50, 4.0, BandShape::GaussianInEnergy}, {"orange", 600, 45, 1.0, BandShape::GaussianInEnergy}};
    const Spectrum lamp = synthesize(model);
    double largest = 0.0;
    for (const auto& r : renderColours(lamp, d65, colours))
        largest = std::max(largest, r.deltaE00);
    EXPECT_GT(largest, 3.0);
}

TEST(LampsModel, ComponentsCarryTheirPower)
{
    LampModel model;
    model.name = "test";
    model.lines = {{546.1, 2.0}};
    model.bands = {{"red", 611, 10, 3.0, BandShape::GaussianInWavelength},
                   {"blue", 450, 50, 5.0, BandShape::GaussianInEnergy}};
    model.absolute = true;
    const Spectrum s = synthesize(model);
    double total = 0.0;
    for (double v : s.values())
        total += v; // 1 nm grid
    EXPECT_NEAR(total, 10.0, 1e-9);
    EXPECT_TRUE(s.isAbsolute());
    EXPECT_NE(s.name().find("(model)"), std::string::npos);
    EXPECT_NE(s.notes.front().find("MODEL"), std::string::npos);
    EXPECT_NEAR(s.peakWavelength(), 546.0, 0.5); // the 2 nm wide line outshines the 10 nm band
}
