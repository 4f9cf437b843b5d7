// Imported series of the temperature and optical channels (a hardening experiment's
// thermocouple log and the cloud diameters measured per video frame), read from CSV.
//
// Format (both series): one row per sample, cells separated by ',' — or by ';' or a tab,
// and then a decimal comma is accepted too; an optional header row (its first cell is not
// a number); '#' starts a comment; blank lines are skipped.
//   temperature:  time_s, temperature_c
//   diameters:    time_s, d_max_mm [, d_min_mm]
// Times in seconds, strictly increasing. A bad row is refused with the file, the line and
// the column ("drill1.csv:12: temperature_c: expected a number, found '21,5x'").
#pragma once

#include "plasma/study.h"

#include <string>
#include <vector>

namespace verstak::plasma {

struct TemperatureSeries
{
    std::vector<double> t_s;
    std::vector<double> temperature_c;
};

struct DiameterSeries
{
    std::vector<double> t_s;
    std::vector<double> max_mm;
    std::vector<double> min_mm;   ///< empty when the file has no minimum diameter
    /// Frames per second: the median frame step, rounded (the pulsations are summed per second).
    int framesPerSecond() const;
};

/// Rows allowed in one series (a day at 25 frames per second is 2.2 million).
inline constexpr std::size_t kMaxSeriesRows = 5'000'000;

TemperatureSeries parseTemperatureCsv(const std::string& text, const std::string& source);
DiameterSeries parseDiameterCsv(const std::string& text, const std::string& source);

/// The CSV text of a series: inline, or the file (relative to the study's folder) read
/// through readInputFile. `where` names the field for errors ("trials[0].temperature").
/// Returns the text and sets `name` to what errors in it are attributed to (the file, or
/// `where` for inline text).
std::string loadSeriesText(const SeriesSource& source, const std::string& studyPath, const std::string& where,
                           std::string& name);

/// A study-relative path resolved against the study's folder (absolute paths stay).
std::string resolveStudyPath(const std::string& path, const std::string& studyPath);

} // namespace verstak::plasma
