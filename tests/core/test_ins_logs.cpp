// The log importers on the real walking log (resources/recordings/ins/walk-0827, copied
// from rtklibexplorer/GNSS_IMU with its BSD licence) against what its README states and
// against the authors' own conversion (_sf.csv), and bad logs that must fail naming the
// file and the line.
#include "common/error.h"
#include "ins/earth.h"
#include "ins/logs.h"
#include "io/files.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

using namespace verstak;
using namespace verstak::ins;

namespace {

const std::string kDir = std::string(VERSTAK_SOURCE_DIR) + "/resources/recordings/ins/walk-0827/";

std::string errorOf(auto&& f)
{
    try
    {
        f();
    }
    catch (const InputError& e)
    {
        return e.what();
    }
    return "(no error)";
}

std::string tagBytes(std::uint32_t seconds, double fraction, std::initializer_list<std::uint32_t> ticks)
{
    std::string b(64, '\0');
    std::memcpy(b.data(), "TIMETAG RTKLIB EX", 17);
    b.append(reinterpret_cast<const char*>(&seconds), 4);
    b.append(reinterpret_cast<const char*>(&fraction), 8);
    for (std::uint32_t t : ticks)
    {
        const std::uint32_t position = 0;
        b.append(reinterpret_cast<const char*>(&t), 4);
        b.append(reinterpret_cast<const char*>(&position), 4);
    }
    return b;
}

} // namespace

TEST(InsLogs, RawImuWithTimeTagsMatchesTheAuthorsConversion)
{
    const ImuLog raw = readImuLog(kDir + "imu_1730.csv", ImuFormat::RawWithTag);
    const ImuLog sf = readImuLog(kDir + "imu_1730_sf.csv", ImuFormat::Sf);
    // README: 20 456 lines, the first and the last partial; 20 455 converted rows.
    ASSERT_EQ(raw.samples.size(), 20455u); // 20 457 lines of which the two cut ones are skipped
    ASSERT_EQ(sf.samples.size(), 20455u);
    // Start 1756402240 + 0.961 s (the tag header); last tick 134 271 ms.
    EXPECT_NEAR(raw.samples.front().t, 1756402240.961, 1e-6);
    EXPECT_NEAR(raw.samples.back().t - raw.samples.front().t, 134.271, 1e-6);
    // The authors' times for the same lines (their first row is our first): within 1 ms.
    double worst = 0.0;
    for (std::size_t i = 0; i < raw.samples.size(); ++i)
        worst = std::max(worst, std::abs(raw.samples[i].t - sf.samples[i].t));
    EXPECT_LT(worst, 1e-3);
    // Units: the raw file has g and °/s, the converted one g and rad/s (low-passed); the means
    // over the first 10 s at rest agree.
    Eigen::Vector3d gRaw = Eigen::Vector3d::Zero(), gSf = Eigen::Vector3d::Zero(), aRaw = gRaw, aSf = gRaw;
    int n = 0;
    for (std::size_t i = 0; raw.samples[i].t < raw.samples.front().t + 10.0; ++i, ++n)
    {
        gRaw += raw.samples[i].gyro;
        gSf += sf.samples[i].gyro;
        aRaw += raw.samples[i].accel;
        aSf += sf.samples[i].accel;
    }
    EXPECT_LT((gRaw - gSf).norm() / n, 2e-5);
    EXPECT_LT((aRaw - aSf).norm() / n, 1e-3);
    EXPECT_NEAR(aRaw.norm() / n, 1.012 * kStandardGravity, 0.002 * kStandardGravity); // the z axis reads 1.011–1.012 g at rest
}

TEST(InsLogs, PosSolutionHasTheStatedEpochsQualityAndSpeed)
{
    const GnssLog pos = readGnssLog(kDir + "gnss_1730_sf.pos", GnssFormat::Pos);
    ASSERT_EQ(pos.fixes.size(), 536u);
    int fixed = 0, floating = 0;
    double speedSum = 0.0, speedMax = 0.0;
    for (const GnssFix& f : pos.fixes)
    {
        fixed += f.quality == 1;
        floating += f.quality == 2;
        const double speed = f.v.head<2>().norm();
        speedSum += speed;
        speedMax = std::max(speedMax, speed);
    }
    EXPECT_EQ(fixed, 349);
    EXPECT_EQ(floating, 187);
    EXPECT_NEAR(speedSum / 536.0, 0.95, 0.01);
    EXPECT_NEAR(speedMax, 1.8, 0.05);
    // 2025/08/28 17:30:39.749 GPST: 20 328 days after 1970-01-01.
    EXPECT_NEAR(pos.fixes.front().t, 20328.0 * 86400.0 + 17 * 3600 + 30 * 60 + 39.749, 1e-6);
    EXPECT_NEAR(pos.fixes.back().t - pos.fixes.front().t, 133.75, 1e-6);
    EXPECT_NEAR(pos.fixes.front().lat / kDegree, 40.0966916, 1e-9);
    EXPECT_NEAR(pos.fixes.front().lon / kDegree, -105.1471665, 1e-9);
    // Up is negated into down: the first epoch's vu = 0.027.
    EXPECT_NEAR(pos.fixes.front().v.z(), -0.027, 1e-12);
}

TEST(InsLogs, PlainCsvsRoundTripTheirDocumentedColumns)
{
    const std::string imu = std::string("# recorded by hand\n") + kPlainImuHeader +
                            "\n0.00,0.001,0.002,0.003,0.1,0.2,-9.8\n0.01,0.001,0.002,0.003,0.1,0.2,-9.8\n"
                            "0.02,0.001,0.002,0.003,0.1,0.2,-9.8\r\n";
    const ImuLog log = parsePlainImuCsv(imu, "imu.csv");
    ASSERT_EQ(log.samples.size(), 3u);
    EXPECT_DOUBLE_EQ(log.samples[2].t, 0.02);
    EXPECT_DOUBLE_EQ(log.samples[1].gyro.z(), 0.003);
    EXPECT_DOUBLE_EQ(log.samples[1].accel.z(), -9.8);
    const std::string gnss = std::string(kPlainGnssHeader) + ",sigma_pos_m,sigma_vel_mps\n" +
                             "0.0,55.75,37.6,150,1,2,0,0.5,0.05\n1.0,55.75001,37.6,150,1,2,0,0.5,0.05\n";
    const GnssLog g = parsePlainGnssCsv(gnss, "gnss.csv");
    ASSERT_EQ(g.fixes.size(), 2u);
    EXPECT_NEAR(g.fixes[1].lat, 55.75001 * kDegree, 1e-15);
    EXPECT_DOUBLE_EQ(g.fixes[0].sigmaPosition.x(), 0.5);
    EXPECT_DOUBLE_EQ(g.fixes[0].v.y(), 2.0);
}

TEST(InsLogs, BadLogsNameTheFileAndTheLine)
{
    const std::string h = std::string(kPlainImuHeader) + "\n";
    const std::string row = ",0,0,0,0,0,-9.8\n";
    auto imu = [&](const std::string& text) { return errorOf([&] { parsePlainImuCsv(text, "walk.csv"); }); };
    // Non-monotonic time.
    EXPECT_EQ(imu(h + "0.00" + row + "0.01" + row + "0.005" + row),
              "walk.csv: line 4: time 0.005 s does not increase (the line before has 0.01 s)");
    // A gap: steps of 0.01 s, then 0.5 s.
    EXPECT_EQ(imu(h + "0.00" + row + "0.01" + row + "0.02" + row + "0.52" + row + "0.53" + row),
              "walk.csv: line 5: a gap of 0.5 s in the IMU samples (the median step is 0.01 s)");
    // NaN and a word.
    EXPECT_EQ(imu(h + "0.00" + row + "0.01,0,nan,0,0,0,-9.8\n"), "walk.csv: line 3: column 3: nan is not a finite number");
    EXPECT_EQ(imu(h + "0.00" + row + "0.01,0,x,0,0,0,-9.8\n"),
              "walk.csv: line 3: column 3: expected a number, found \"x\"");
    // Wrong column count.
    EXPECT_EQ(imu(h + "0.00" + row + "0.01,0,0,0,0,0\n"), "walk.csv: line 3: expected 7 columns, found 6");
    // Empty file, header only, wrong header.
    EXPECT_EQ(imu(""), "walk.csv: the file is empty (not even the header line: " + std::string(kPlainImuHeader) + ")");
    EXPECT_EQ(imu(h), "walk.csv: the log has no samples");
    EXPECT_EQ(imu("t,gx\n"), "walk.csv: line 1: expected the header line (" + std::string(kPlainImuHeader) +
                                 "), found \"t,gx\"");

    // The _sf.csv and .pos formats.
    EXPECT_EQ(errorOf([] { parseSfCsv("1,0,0,1,0,0,0,0,0,0,0\n2,0,0,1,0,0,0,0,0,0\n", "x_sf.csv"); }),
              "x_sf.csv: line 2: expected 11 columns, found 10");
    EXPECT_EQ(errorOf([] { parseSfCsv("\n\n", "x_sf.csv"); }), "x_sf.csv: the log has no samples");
    const std::string posLine = " 40.1 -105.1 1601 1 25 0.01 0.01 0.01 0 0 0 0 0 0.1 0.2 0.0 0.05 0.05 0.05 0 0 0\n";
    EXPECT_EQ(errorOf([&] { parsePos("% header\n2025/08/28 17:30:39.749" + posLine + "2025/08/28 17:30:39.5" + posLine, "g.pos"); }),
              "g.pos: line 3: time 1756402239.5 s does not increase (the line before has 1756402239.75 s)");
    EXPECT_EQ(errorOf([&] { parsePos("2025/13/28 17:30:39.749" + posLine, "g.pos"); }),
              "g.pos: line 1: expected the time as yyyy/mm/dd hh:mm:ss.sss, found \"2025/13/28 17:30:39.749\"");

    // The raw CSV: a cut line inside the file is an error, at the ends it is skipped.
    const std::string tag = tagBytes(1756402240, 0.5, {10, 20});
    const std::string good = "0.0,0.0,1.0,0.1,0.1,0.1,1000\n";
    EXPECT_EQ(errorOf([&] {
                  parseRawImuCsv("1.0,0.1,0.1,0.1,1000\n" + good + "0.0,0.0,1.0,0.1,0.1,0.1,1010\n0.0,0.0,1.0,0.1\n"
                                 "0.0,0.0,1.0,0.1,0.1,0.1,1020\n0.1,0.1,1020\n",
                                 tag, "imu.csv", "imu.csv.tag");
              }),
              "imu.csv: line 4: expected 7 columns, found 4");
    // The tag file.
    EXPECT_EQ(errorOf([&] { parseRawImuCsv(good, "garbage", "imu.csv", "imu.csv.tag"); }),
              "imu.csv.tag: not an RTKLIB time-tag file (it does not start with \"TIMETAG RTKLIB\")");
    EXPECT_EQ(errorOf([&] { parseTimeTag(tag.substr(0, 70), "t.tag"); }),
              "t.tag: the time-tag file is cut short (70 bytes, the header alone has 76)");
    EXPECT_EQ(errorOf([&] { parseTimeTag(tag + "abc", "t.tag"); }),
              "t.tag: the time-tag records are not whole (19 bytes after the header, not a multiple of 8)");
    EXPECT_EQ(errorOf([&] { parseTimeTag(tagBytes(1, 0.0, {20, 10}), "t.tag"); }),
              "t.tag: record 2: the tick 10 ms is before the one before it (20 ms)");
    EXPECT_EQ(errorOf([&] { parseTimeTag(tagBytes(1, 0.0, {}), "t.tag"); }), "t.tag: the time-tag file has no records");
    // A tag of another log: its span disagrees with the counter's.
    EXPECT_EQ(errorOf([&] {
                  parseRawImuCsv(good + "0.0,0.0,1.0,0.1,0.1,0.1,2000\n0.0,0.0,1.0,0.1,0.1,0.1,3000\n", tag,
                                 "imu.csv", "imu.csv.tag");
              }),
              "imu.csv.tag: the time tags span 0.02 s but the IMU counter 2 s (more than 1 % apart: not this log's tag "
              "file?)");
    // A missing file names itself.
    EXPECT_NE(errorOf([] { readImuLog("/nonexistent/imu.csv", ImuFormat::Plain); }).find("/nonexistent/imu.csv"),
              std::string::npos);
}
