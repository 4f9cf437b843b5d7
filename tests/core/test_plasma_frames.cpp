// The optical channel from images and the imported series: cloud diameters measured by
// thresholding synthetic frames against the ellipse they were drawn from (Feret diameters
// of an ellipse are its axes, its area π·a·b), PNG/JPEG round trips, the frame generator
// read back through measureFrames, damaged frames and series refused with the file and
// line, and the comparison's least-squares lines against the closed form.
#include "plasma/frames.h"
#include "plasma/series.h"
#include "plasma/trials.h"

#include "common/error.h"
#include "common/progress.h"

#include <gtest/gtest.h>

#include "scratch_folder.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>

#include <unistd.h>

using namespace verstak;
using namespace verstak::plasma;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::filesystem::path scratch(const std::string& name)
{
    const auto dir = verstak::test::scratchFolder() / ("frames_" + name);
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

void writeFile(const std::filesystem::path& path, const std::string& bytes)
{
    std::ofstream out(path, std::ios::binary);
    out.write(bytes.data(), std::streamsize(bytes.size()));
}

std::string messageOf(const std::function<void()>& f)
{
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no error)";
}

} // namespace

TEST(PlasmaFrames, ThresholdedCloudGivesTheEllipseAxesAndArea)
{
    std::mt19937_64 rng(3);
    for (double angle : {0.0, 0.3, 1.1, 2.0}) {
        CloudSpec c;
        c.max_px = 46;
        c.min_px = 30;
        c.angle_rad = angle;
        c.cx = 81.3;
        c.cy = 58.7;
        const GrayImage image = renderCloud(160, 120, c, rng);
        const CloudMeasurement m = measureCloud(image, 0.5);
        ASSERT_TRUE(m.found);
        // Sub-pixel edges: a quarter of a pixel on a 46 px cloud.
        EXPECT_NEAR(m.max_px, c.max_px, 0.35) << "angle " << angle;
        EXPECT_NEAR(m.min_px, c.min_px, 0.35) << "angle " << angle;
        EXPECT_NEAR(m.area_px, kPi * 23 * 15, 0.03 * kPi * 23 * 15) << "angle " << angle;
        EXPECT_NEAR(m.cx, c.cx, 0.2);
        EXPECT_NEAR(m.cy, c.cy, 0.2);
        EXPECT_NEAR(m.background, c.background, 0.02);
    }
    // A circle: both diameters equal.
    CloudSpec circle;
    circle.max_px = circle.min_px = 36;
    const CloudMeasurement m = measureCloud(renderCloud(160, 120, circle, rng), 0.5);
    EXPECT_NEAR(m.max_px, 36, 0.35);
    EXPECT_NEAR(m.min_px, 36, 0.35);
    // No cloud: a flat noisy frame has no diameter.
    CloudSpec none;
    none.max_px = none.min_px = 0;
    EXPECT_FALSE(measureCloud(renderCloud(160, 120, none, rng), 0.5).found);
}

TEST(PlasmaFrames, PngIsLosslessAndJpegCloseForEightBitGrey)
{
    std::mt19937_64 rng(5);
    const GrayImage image = renderCloud(97, 61, CloudSpec{30, 20, 0.4, 48, 30, 1.5, 0.08, 0.85, 0.01}, rng);
    const GrayImage png = decodeImage(encodePng(image), "mem.png");
    ASSERT_EQ(png.width, 97);
    ASSERT_EQ(png.height, 61);
    double worst = 0, sum = 0;
    for (std::size_t i = 0; i < image.pixels.size(); ++i)
        worst = std::max(worst, double(std::abs(png.pixels[i] - image.pixels[i])));
    EXPECT_LE(worst, 0.5 / 255 + 1e-6); // 8-bit rounding only
    const GrayImage jpeg = decodeImage(encodeJpeg(image, 90), "mem.jpg");
    ASSERT_EQ(jpeg.width, 97);
    for (std::size_t i = 0; i < image.pixels.size(); ++i)
        sum += std::abs(jpeg.pixels[i] - image.pixels[i]);
    EXPECT_LT(sum / double(image.pixels.size()), 0.02);
}

TEST(PlasmaFrames, GeneratedFramesMeasureBackToTheirDiameters)
{
    // A pulsating cloud at 25 frames per second, written as PNG and as JPEG frames.
    DiameterSeries d;
    for (int i = 0; i < 60; ++i) {
        d.t_s.push_back(i / 25.0);
        d.max_mm.push_back(12.0 + 2.0 * std::sin(2 * kPi * 3.0 * i / 25.0));
        d.min_mm.push_back(0.7 * d.max_mm.back());
    }
    Progress progress;
    for (int quality : {0, 90}) {
        const auto dir = scratch("generated" + std::to_string(quality));
        ASSERT_EQ(writeCloudFrames(d, dir.string(), 0.3, 160, 120, 11, quality), 60u);
        std::string note;
        const DiameterSeries m = measureFrames(dir.string(), 0.3, 0.5, 25.0, progress, &note);
        ASSERT_EQ(m.max_mm.size(), 60u);
        EXPECT_EQ(m.framesPerSecond(), 25);
        for (std::size_t i = 0; i < 60; ++i) {
            EXPECT_NEAR(m.t_s[i], d.t_s[i], 1e-12);
            EXPECT_NEAR(m.max_mm[i], d.max_mm[i], 0.15) << "frame " << i << " quality " << quality;
            EXPECT_NEAR(m.min_mm[i], d.min_mm[i], 0.15) << "frame " << i << " quality " << quality;
        }
        EXPECT_NE(note.find("60 frames of 160 × 120 px, 0 without a cloud"), std::string::npos) << note;
        std::filesystem::remove_all(dir);
    }
}

TEST(PlasmaFrames, FramesAreTakenInNaturalNameOrder)
{
    const auto dir = scratch("order");
    std::mt19937_64 rng(1);
    for (int i : {10, 9, 1, 100})
        writeFile(dir / ("f" + std::to_string(i) + ".png"), encodePng(renderCloud(40, 30, CloudSpec{10, 8, 0, 20, 15, 1, 0.1, 0.8, 0}, rng)));
    writeFile(dir / "notes.txt", "not a frame");
    const std::vector<std::string> files = frameFiles(dir.string());
    ASSERT_EQ(files.size(), 4u);
    EXPECT_EQ(std::filesystem::path(files[0]).filename(), "f1.png");
    EXPECT_EQ(std::filesystem::path(files[1]).filename(), "f9.png");
    EXPECT_EQ(std::filesystem::path(files[2]).filename(), "f10.png");
    EXPECT_EQ(std::filesystem::path(files[3]).filename(), "f100.png");
    std::filesystem::remove_all(dir);
}

TEST(PlasmaFrames, DamagedFramesAreRefusedWithTheFileName)
{
    std::mt19937_64 rng(2);
    const std::string png = encodePng(renderCloud(40, 30, CloudSpec{10, 8, 0, 20, 15, 1, 0.1, 0.8, 0}, rng));
    const std::string jpeg = encodeJpeg(renderCloud(40, 30, CloudSpec{10, 8, 0, 20, 15, 1, 0.1, 0.8, 0}, rng), 80);
    EXPECT_NE(messageOf([&] { decodeImage(png.substr(0, png.size() / 2), "cut.png"); }).find("cut.png"), std::string::npos);
    EXPECT_NE(messageOf([&] { decodeImage(jpeg.substr(0, 40), "cut.jpg"); }).find("cut.jpg"), std::string::npos);
    EXPECT_NE(messageOf([&] { decodeImage("GIF89a....", "x.png"); }).find("not a PNG or JPEG"), std::string::npos);
    // A header that asks for 100 000 × 100 000 pixels is refused before any allocation.
    std::string huge = png;
    const unsigned char dims[8] = {0x00, 0x01, 0x86, 0xa0, 0x00, 0x01, 0x86, 0xa0};
    std::copy(dims, dims + 8, huge.begin() + 16); // IHDR width, height (the CRC is then wrong too)
    const std::string message = messageOf([&] { decodeImage(huge, "huge.png"); });
    EXPECT_NE(message.find("huge.png"), std::string::npos) << message;
    // A folder with frames of two sizes, an empty folder, a missing one.
    const auto dir = scratch("mixed");
    writeFile(dir / "a1.png", png);
    writeFile(dir / "a2.png", encodePng(renderCloud(41, 30, CloudSpec{10, 8, 0, 20, 15, 1, 0.1, 0.8, 0}, rng)));
    Progress progress;
    EXPECT_NE(messageOf([&] { measureFrames(dir.string(), 0.3, 0.5, 25, progress); }).find("a2.png: a frame of 41 × 30 pixels"),
              std::string::npos);
    std::filesystem::remove(dir / "a1.png");
    std::filesystem::remove(dir / "a2.png");
    EXPECT_NE(messageOf([&] { frameFiles(dir.string()); }).find("no PNG or JPEG frames"), std::string::npos);
    EXPECT_NE(messageOf([&] { frameFiles((dir / "nothing").string()); }).find("no such folder"), std::string::npos);
    std::filesystem::remove_all(dir);
}

TEST(PlasmaSeries, CsvWithHeaderCommentsAndDecimalCommas)
{
    const TemperatureSeries t = parseTemperatureCsv("time_s,temperature_c\n# ADAM-4018 log\n0,20.5\n1, 21.0\n\n2,21.75\n", "t.csv");
    EXPECT_EQ(t.t_s, (std::vector<double>{0, 1, 2}));
    EXPECT_EQ(t.temperature_c, (std::vector<double>{20.5, 21.0, 21.75}));
    const DiameterSeries d = parseDiameterCsv("t;d_max;d_min\r\n0;12,5;8,25\r\n0,04;13;9\r\n0,08;12;8\r\n", "d.csv");
    EXPECT_EQ(d.max_mm, (std::vector<double>{12.5, 13, 12}));
    EXPECT_EQ(d.min_mm, (std::vector<double>{8.25, 9, 8}));
    EXPECT_EQ(d.framesPerSecond(), 25);
}

TEST(PlasmaSeries, BadRowsNameTheFileLineAndColumn)
{
    EXPECT_EQ(messageOf([] { parseTemperatureCsv("0,20\n1,21\n2,21.5x\n", "drill.csv"); }),
              "drill.csv:3: temperature_c: expected a number, found '21.5x'");
    EXPECT_NE(messageOf([] { parseTemperatureCsv("0,20\n1,21\n1,22\n", "drill.csv"); }).find("drill.csv:3: time_s: expected times that increase"),
              std::string::npos);
    EXPECT_NE(messageOf([] { parseTemperatureCsv("0,20,3\n", "drill.csv"); }).find("drill.csv:1: expected 2 cells"), std::string::npos);
    EXPECT_NE(messageOf([] { parseDiameterCsv("0,10,8\n0.04,10\n", "d.csv"); }).find("d.csv:2: expected 3 cells like the rows above"),
              std::string::npos);
    EXPECT_NE(messageOf([] { parseDiameterCsv("0,10,12\n", "d.csv"); }).find("d_min_mm is above d_max_mm"), std::string::npos);
    EXPECT_NE(messageOf([] { parseTemperatureCsv("time,T\n", "empty.csv"); }).find("empty.csv: no data rows"), std::string::npos);
    EXPECT_NE(messageOf([] { parseTemperatureCsv("0,20\n1,nan\n2,1\n", "n.csv"); }).find("n.csv:2: temperature_c"), std::string::npos);
    EXPECT_NE(messageOf([] { parseTemperatureCsv("0,20\n1,\xff\n", "u.csv"); }).find("u.csv:2"), std::string::npos);
}

TEST(PlasmaTrials, LineFitIsTheClosedFormAndSkipsMissingPoints)
{
    const double nan = std::nan("");
    const LineFit exact = fitLine({1, 2, 3, nan, 5}, {5, 7, 9, 100, 13});
    EXPECT_TRUE(exact.valid);
    EXPECT_EQ(exact.points, 4u);
    EXPECT_NEAR(exact.slope, 2.0, 1e-12);
    EXPECT_NEAR(exact.intercept, 3.0, 1e-12);
    EXPECT_NEAR(exact.r2, 1.0, 1e-12);
    // x = 0, 1, 2, 3; y = 1, 3, 2, 5: slope = Sxy/Sxx = 5.5/5, R² = Sxy²/(Sxx·Syy) = 30.25/(5·8.75).
    const LineFit noisy = fitLine({0, 1, 2, 3}, {1, 3, 2, 5});
    EXPECT_NEAR(noisy.slope, 1.1, 1e-12);
    EXPECT_NEAR(noisy.intercept, 2.75 - 1.1 * 1.5, 1e-12);
    EXPECT_NEAR(noisy.r2, 30.25 / (5 * 8.75), 1e-12);
    EXPECT_FALSE(fitLine({1, 1}, {2, 3}).valid);
}
