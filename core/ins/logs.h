// Recorded IMU and GNSS logs: the RTKLIB-style files of rtklibexplorer's GNSS_IMU walk
// data (raw IMU CSV with its RTKLIB time-tag file, the converted _sf.csv, the .pos
// solution) and a documented plain CSV for each. Every parser takes the text (so the fuzz
// targets call it directly) and names the file and the line of what is wrong: a wrong
// column count, a value that is not a finite number, time that does not increase, a gap
// in the IMU samples, an empty log. Times are GPST seconds since 1970-01-01 (no leap
// seconds), the convention of the _sf.csv files.
#pragma once

#include "ins/strapdown.h"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace verstak::ins {

struct ImuLog
{
    std::string source;
    std::vector<ImuSample> samples; ///< SI units, body axes of the IMU
};

struct GnssFix
{
    double t = 0.0;                                   ///< GPST s since 1970
    double lat = 0.0, lon = 0.0, h = 0.0;             ///< rad, rad, m
    Eigen::Vector3d v = Eigen::Vector3d::Zero();      ///< NED, m/s
    Eigen::Vector3d sigmaPosition{1.0, 1.0, 1.0};     ///< 1σ north, east, down, m
    Eigen::Vector3d sigmaVelocity{0.1, 0.1, 0.1};     ///< 1σ north, east, down, m/s
    int quality = 0;                                  ///< RTKLIB Q: 1 fix, 2 float, … (0 = not given)
};

struct GnssLog
{
    std::string source;
    std::vector<GnssFix> fixes;
};

/// The raw IMU CSV (acc x y z in g, gyro x y z in °/s, the IMU's millisecond counter) with
/// its RTKLIB time-tag file: the tag's start time is the first full line, and the counter
/// is scaled so that its span equals the tag's last tick (the receiver's clock, which
/// keeps GPST, is the reference; the IMU's oscillator differs by some 100 ppm). The first
/// and the last line may be partial (the logger cut them) and are skipped; a partial line
/// anywhere else is an error.
ImuLog parseRawImuCsv(std::string_view csv, std::string_view tag, const std::string& csvSource,
                      const std::string& tagSource);

struct TimeTag
{
    double start = 0.0;              ///< GPST s since 1970 of the file's start
    std::uint32_t lastTick = 0;      ///< ms after the start of the last record
    std::size_t records = 0;
};
/// RTKLIB time-tag file: a 64-byte header "TIMETAG RTKLIB …", the start time (uint32 s +
/// double fraction) and records of (uint32 tick ms, uint32 file position).
TimeTag parseTimeTag(std::string_view bytes, const std::string& source);

/// The converted _sf.csv: GPST s, acc x y z in g, gyro x y z in rad/s, four unused columns.
ImuLog parseSfCsv(std::string_view text, const std::string& source);

/// RTKLIB .pos solution in "yyyy/mm/dd hh:mm:ss.sss" GPST with latitude/longitude/height,
/// Q, ns, sdn sde sdu sdne sdeu sdun, age, ratio, vn ve vu and their sd (north-east-up).
GnssLog parsePos(std::string_view text, const std::string& source);

/// Plain IMU CSV, one header line then one sample a line:
///   t_s,gyro_x_radps,gyro_y_radps,gyro_z_radps,accel_x_mps2,accel_y_mps2,accel_z_mps2
/// Lines starting with '#' are comments.
ImuLog parsePlainImuCsv(std::string_view text, const std::string& source);
inline constexpr const char* kPlainImuHeader =
    "t_s,gyro_x_radps,gyro_y_radps,gyro_z_radps,accel_x_mps2,accel_y_mps2,accel_z_mps2";

/// Plain GNSS CSV, one header line then one fix a line (σ columns optional as a pair):
///   t_s,lat_deg,lon_deg,h_m,vn_mps,ve_mps,vd_mps[,sigma_pos_m,sigma_vel_mps]
GnssLog parsePlainGnssCsv(std::string_view text, const std::string& source);
inline constexpr const char* kPlainGnssHeader = "t_s,lat_deg,lon_deg,h_m,vn_mps,ve_mps,vd_mps";

enum class ImuFormat
{
    RawWithTag, ///< imu.csv + imu.csv.tag
    Sf,         ///< _sf.csv
    Plain
};
enum class GnssFormat
{
    Pos,
    Plain
};

/// Read and parse a log file (through readInputFile: size limit, regular files only).
/// RawWithTag reads `path` and `path + ".tag"`.
ImuLog readImuLog(const std::string& path, ImuFormat format);
GnssLog readGnssLog(const std::string& path, GnssFormat format);

/// Largest IMU step accepted as continuous: this many times the median step.
inline constexpr double kImuGapFactor = 5.0;

} // namespace verstak::ins
