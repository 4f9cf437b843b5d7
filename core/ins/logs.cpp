#include "ins/logs.h"

#include "common/error.h"
#include "common/output.h"
#include "common/text.h"
#include "ins/earth.h"
#include "io/files.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>

namespace verstak::ins {

namespace {

/// "file: line N".
std::string lineWhere(const std::string& source, std::size_t line)
{
    return source + ": line " + std::to_string(line);
}

/// Calls f(lineNumber, text) for every line that is not blank, without the line ending.
template <class F>
void forEachLine(std::string_view text, F f)
{
    std::size_t line = 0, pos = 0;
    while (pos < text.size())
    {
        ++line;
        std::size_t end = text.find('\n', pos);
        if (end == std::string_view::npos)
            end = text.size();
        std::string_view s = text.substr(pos, end - pos);
        if (!s.empty() && s.back() == '\r')
            s.remove_suffix(1);
        pos = end + 1;
        if (s.find_first_not_of(" \t") != std::string_view::npos)
            f(line, s);
    }
}

std::vector<std::string_view> splitComma(std::string_view s)
{
    std::vector<std::string_view> fields;
    std::size_t pos = 0;
    while (true)
    {
        const std::size_t comma = s.find(',', pos);
        fields.push_back(s.substr(pos, comma == std::string_view::npos ? std::string_view::npos : comma - pos));
        if (comma == std::string_view::npos)
            return fields;
        pos = comma + 1;
    }
}

std::vector<std::string_view> splitBlank(std::string_view s)
{
    std::vector<std::string_view> fields;
    std::size_t pos = 0;
    while ((pos = s.find_first_not_of(" \t", pos)) != std::string_view::npos)
    {
        const std::size_t end = std::min(s.find_first_of(" \t", pos), s.size());
        fields.push_back(s.substr(pos, end - pos));
        pos = end;
    }
    return fields;
}

std::string_view trimmed(std::string_view s)
{
    const std::size_t a = s.find_first_not_of(" \t");
    if (a == std::string_view::npos)
        return {};
    return s.substr(a, s.find_last_not_of(" \t") - a + 1);
}

/// A finite number filling the whole field; the error names the column.
double finiteNumber(std::string_view field, const std::string& where, std::size_t column)
{
    const std::string_view s = trimmed(field);
    double value = 0.0;
    const char* end = s.data() + s.size();
    const auto [ptr, ec] = std::from_chars(s.data() + (!s.empty() && s.front() == '+' ? 1 : 0), end, value);
    if (s.empty() || ec != std::errc() || ptr != end)
        throw InputError(where, "column " + std::to_string(column) + ": expected a number, found \"" +
                                    clipForMessage(s) + "\"");
    if (!std::isfinite(value))
        throw InputError(where, "column " + std::to_string(column) + ": " + std::string(s) + " is not a finite number");
    return value;
}

std::vector<double> numbers(const std::vector<std::string_view>& fields, const std::string& where, std::size_t first = 0)
{
    std::vector<double> v;
    v.reserve(fields.size() - first);
    for (std::size_t i = first; i < fields.size(); ++i)
        v.push_back(finiteNumber(fields[i], where, i + 1));
    return v;
}

void requireColumns(const std::vector<std::string_view>& fields, std::size_t expected, const std::string& where,
                    std::size_t optional = 0)
{
    if (fields.size() != expected && fields.size() != expected + optional)
        throw InputError(where, "expected " + std::to_string(expected) +
                                    (optional > 0 ? " or " + std::to_string(expected + optional) : std::string()) +
                                    " columns, found " + std::to_string(fields.size()));
}

/// Time must increase line by line; IMU samples must also be free of gaps.
void checkTimes(const std::vector<double>& t, const std::vector<std::size_t>& lines, const std::string& source,
                bool rejectGaps)
{
    if (t.empty())
        throw InputError(source, "the log has no samples");
    for (std::size_t i = 1; i < t.size(); ++i)
        if (!(t[i] > t[i - 1]))
            throw InputError(lineWhere(source, lines[i]), "time " + formatNumber(t[i], 12) +
                                                              " s does not increase (the line before has " +
                                                              formatNumber(t[i - 1], 12) + " s)");
    if (!rejectGaps || t.size() < 3)
        return;
    std::vector<double> steps(t.size() - 1);
    for (std::size_t i = 1; i < t.size(); ++i)
        steps[i - 1] = t[i] - t[i - 1];
    std::vector<double> sorted = steps;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
    const double median = sorted[sorted.size() / 2];
    for (std::size_t i = 0; i < steps.size(); ++i)
        if (steps[i] > kImuGapFactor * median)
            throw InputError(lineWhere(source, lines[i + 1]),
                             "a gap of " + formatNumber(steps[i], 4) + " s in the IMU samples (the median step is " +
                                 formatNumber(median, 4) + " s)");
}

void checkImu(const ImuLog& log, const std::vector<std::size_t>& lines)
{
    std::vector<double> t(log.samples.size());
    std::transform(log.samples.begin(), log.samples.end(), t.begin(), [](const ImuSample& s) { return s.t; });
    checkTimes(t, lines, log.source, true);
}

void checkGnss(const GnssLog& log, const std::vector<std::size_t>& lines)
{
    std::vector<double> t(log.fixes.size());
    std::transform(log.fixes.begin(), log.fixes.end(), t.begin(), [](const GnssFix& f) { return f.t; });
    checkTimes(t, lines, log.source, false);
    for (std::size_t i = 0; i < log.fixes.size(); ++i)
    {
        const GnssFix& f = log.fixes[i];
        if (std::abs(f.lat) > 0.5 * std::numbers::pi || std::abs(f.lon) > 2.0 * std::numbers::pi ||
            std::abs(f.h) > 1e5)
            throw InputError(lineWhere(log.source, lines[i]), "the position is off the Earth");
        if ((f.sigmaPosition.array() <= 0.0).any() || (f.sigmaVelocity.array() <= 0.0).any())
            throw InputError(lineWhere(log.source, lines[i]), "a standard deviation is not positive");
    }
}

/// Days since 1970-01-01 of a proleptic Gregorian date (H. Hinnant's days_from_civil).
long long daysFromCivil(long long y, unsigned m, unsigned d)
{
    y -= m <= 2;
    const long long era = (y >= 0 ? y : y - 399) / 400;
    const unsigned yoe = static_cast<unsigned>(y - era * 400);
    const unsigned doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
    const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
    return era * 146097 + static_cast<long long>(doe) - 719468;
}

/// "yyyy/mm/dd" "hh:mm:ss.sss" → s since 1970 on the same time scale.
double parseDateTime(std::string_view date, std::string_view time, const std::string& where)
{
    int y = 0, mo = 0, d = 0, h = 0, mi = 0;
    double s = 0.0;
    char tail = 0;
    const std::string both = std::string(date) + " " + std::string(time);
    if (std::sscanf(both.c_str(), "%d/%d/%d %d:%d:%lf%c", &y, &mo, &d, &h, &mi, &s, &tail) != 6 || y < 1980 ||
        y > 2200 || mo < 1 || mo > 12 || d < 1 || d > 31 || h < 0 || h > 23 || mi < 0 || mi > 59 || !(s >= 0.0) ||
        s >= 61.0)
        throw InputError(where, "expected the time as yyyy/mm/dd hh:mm:ss.sss, found \"" + clipForMessage(both) + "\"");
    return static_cast<double>(daysFromCivil(y, static_cast<unsigned>(mo), static_cast<unsigned>(d))) * 86400.0 +
           h * 3600.0 + mi * 60.0 + s;
}

template <class T>
T readLittle(std::string_view bytes, std::size_t offset)
{
    T value;
    std::memcpy(&value, bytes.data() + offset, sizeof(T)); // the files are little-endian, as this host
    return value;
}

} // namespace

TimeTag parseTimeTag(std::string_view bytes, const std::string& source)
{
    constexpr std::size_t kHeader = 64, kStart = kHeader + 4 + 8, kRecord = 8;
    const std::string_view magic = "TIMETAG RTKLIB";
    if (bytes.size() < magic.size() || bytes.substr(0, magic.size()) != magic)
        throw InputError(source, "not an RTKLIB time-tag file (it does not start with \"TIMETAG RTKLIB\")");
    if (bytes.size() < kStart)
        throw InputError(source, "the time-tag file is cut short (" + std::to_string(bytes.size()) + " bytes, the header alone has " +
                                     std::to_string(kStart) + ")");
    if ((bytes.size() - kStart) % kRecord != 0)
        throw InputError(source, "the time-tag records are not whole (" + std::to_string(bytes.size() - kStart) +
                                     " bytes after the header, not a multiple of 8)");
    TimeTag tag;
    const double fraction = readLittle<double>(bytes, kHeader + 4);
    if (!(fraction >= 0.0 && fraction < 1.0))
        throw InputError(source, "the start time's fraction of a second is " + formatNumber(fraction) + ", not in [0, 1)");
    tag.start = static_cast<double>(readLittle<std::uint32_t>(bytes, kHeader)) + fraction;
    tag.records = (bytes.size() - kStart) / kRecord;
    if (tag.records == 0)
        throw InputError(source, "the time-tag file has no records");
    std::uint32_t previous = 0;
    for (std::size_t i = 0; i < tag.records; ++i)
    {
        const std::uint32_t tick = readLittle<std::uint32_t>(bytes, kStart + i * kRecord);
        if (tick < previous)
            throw InputError(source, "record " + std::to_string(i + 1) + ": the tick " + std::to_string(tick) +
                                         " ms is before the one before it (" + std::to_string(previous) + " ms)");
        previous = tick;
    }
    tag.lastTick = previous;
    if (tag.lastTick == 0)
        throw InputError(source, "the time-tag ticks are all zero");
    return tag;
}

ImuLog parseRawImuCsv(std::string_view csv, std::string_view tagBytes, const std::string& csvSource,
                      const std::string& tagSource)
{
    const TimeTag tag = parseTimeTag(tagBytes, tagSource);
    struct Row
    {
        std::size_t line;
        std::vector<std::string_view> fields;
    };
    std::vector<Row> rows;
    forEachLine(csv, [&](std::size_t line, std::string_view s) { rows.push_back({line, splitComma(s)}); });
    ImuLog log;
    log.source = csvSource;
    std::vector<std::size_t> lines;
    std::vector<double> counter;
    for (std::size_t i = 0; i < rows.size(); ++i)
    {
        const std::string where = lineWhere(csvSource, rows[i].line);
        // The logger cuts the first and the last line; those may be short.
        if (rows[i].fields.size() < 7 && (i == 0 || i + 1 == rows.size()) && rows.size() > 2)
            continue;
        requireColumns(rows[i].fields, 7, where);
        const std::vector<double> v = numbers(rows[i].fields, where);
        ImuSample s;
        s.accel = Eigen::Vector3d(v[0], v[1], v[2]) * kStandardGravity;
        s.gyro = Eigen::Vector3d(v[3], v[4], v[5]) * kDegree;
        counter.push_back(v[6]);
        log.samples.push_back(s);
        lines.push_back(rows[i].line);
    }
    if (log.samples.empty())
        throw InputError(csvSource, "the log has no samples");
    const double span = counter.back() - counter.front();
    const double scale = span > 0.0 ? tag.lastTick / span : 1.0;
    if (span > 0.0 && std::abs(scale - 1.0) > 0.01)
        throw InputError(tagSource, "the time tags span " + formatNumber(tag.lastTick * 1e-3) +
                                        " s but the IMU counter " + formatNumber(span * 1e-3) +
                                        " s (more than 1 % apart: not this log's tag file?)");
    for (std::size_t i = 0; i < counter.size(); ++i)
        log.samples[i].t = tag.start + (counter[i] - counter.front()) * scale * 1e-3;
    checkImu(log, lines);
    return log;
}

ImuLog parseSfCsv(std::string_view text, const std::string& source)
{
    ImuLog log;
    log.source = source;
    std::vector<std::size_t> lines;
    forEachLine(text, [&](std::size_t line, std::string_view s) {
        const std::string where = lineWhere(source, line);
        const auto fields = splitComma(s);
        requireColumns(fields, 11, where);
        const std::vector<double> v = numbers(fields, where);
        ImuSample sample;
        sample.t = v[0];
        sample.accel = Eigen::Vector3d(v[1], v[2], v[3]) * kStandardGravity;
        sample.gyro = Eigen::Vector3d(v[4], v[5], v[6]);
        log.samples.push_back(sample);
        lines.push_back(line);
    });
    checkImu(log, lines);
    return log;
}

GnssLog parsePos(std::string_view text, const std::string& source)
{
    GnssLog log;
    log.source = source;
    std::vector<std::size_t> lines;
    forEachLine(text, [&](std::size_t line, std::string_view s) {
        if (trimmed(s).front() == '%')
            return;
        const std::string where = lineWhere(source, line);
        const auto fields = splitBlank(s);
        requireColumns(fields, 24, where);
        const std::vector<double> v = numbers(fields, where, 2);
        GnssFix f;
        f.t = parseDateTime(fields[0], fields[1], where);
        f.lat = v[0] * kDegree;
        f.lon = v[1] * kDegree;
        f.h = v[2];
        f.quality = static_cast<int>(v[3]);
        f.sigmaPosition = {v[5], v[6], v[7]};
        f.v = {v[13], v[14], -v[15]};
        f.sigmaVelocity = {v[16], v[17], v[18]};
        log.fixes.push_back(f);
        lines.push_back(line);
    });
    checkGnss(log, lines);
    return log;
}

namespace {

/// The plain CSVs: the first line that is not a comment must be the header.
template <class F>
void forEachPlainRow(std::string_view text, const std::string& source, const std::string& header, F f)
{
    bool haveHeader = false;
    forEachLine(text, [&](std::size_t line, std::string_view s) {
        if (trimmed(s).front() == '#')
            return;
        if (!haveHeader)
        {
            if (trimmed(s).substr(0, header.size()) != header)
                throw InputError(lineWhere(source, line), "expected the header line (" + header + "), found \"" +
                                                              clipForMessage(s) + "\"");
            haveHeader = true;
            return;
        }
        f(line, splitComma(s));
    });
    if (!haveHeader)
        throw InputError(source, "the file is empty (not even the header line: " + header + ")");
}

} // namespace

ImuLog parsePlainImuCsv(std::string_view text, const std::string& source)
{
    ImuLog log;
    log.source = source;
    std::vector<std::size_t> lines;
    forEachPlainRow(text, source, kPlainImuHeader, [&](std::size_t line, const std::vector<std::string_view>& fields) {
        const std::string where = lineWhere(source, line);
        requireColumns(fields, 7, where);
        const std::vector<double> v = numbers(fields, where);
        ImuSample s;
        s.t = v[0];
        s.gyro = {v[1], v[2], v[3]};
        s.accel = {v[4], v[5], v[6]};
        log.samples.push_back(s);
        lines.push_back(line);
    });
    checkImu(log, lines);
    return log;
}

GnssLog parsePlainGnssCsv(std::string_view text, const std::string& source)
{
    GnssLog log;
    log.source = source;
    std::vector<std::size_t> lines;
    forEachPlainRow(text, source, kPlainGnssHeader, [&](std::size_t line, const std::vector<std::string_view>& fields) {
        const std::string where = lineWhere(source, line);
        requireColumns(fields, 7, where, 2);
        const std::vector<double> v = numbers(fields, where);
        GnssFix f;
        f.t = v[0];
        f.lat = v[1] * kDegree;
        f.lon = v[2] * kDegree;
        f.h = v[3];
        f.v = {v[4], v[5], v[6]};
        if (v.size() == 9)
        {
            f.sigmaPosition.setConstant(v[7]);
            f.sigmaVelocity.setConstant(v[8]);
        }
        log.fixes.push_back(f);
        lines.push_back(line);
    });
    checkGnss(log, lines);
    return log;
}

ImuLog readImuLog(const std::string& path, ImuFormat format)
{
    const std::string text = readInputFile(path, kMaxDataFileBytes, "IMU log");
    switch (format)
    {
    case ImuFormat::RawWithTag:
        return parseRawImuCsv(text, readInputFile(path + ".tag", kMaxDataFileBytes, "IMU time-tag file"), path,
                              path + ".tag");
    case ImuFormat::Sf:
        return parseSfCsv(text, path);
    case ImuFormat::Plain:
        break;
    }
    return parsePlainImuCsv(text, path);
}

GnssLog readGnssLog(const std::string& path, GnssFormat format)
{
    const std::string text = readInputFile(path, kMaxDataFileBytes, "GNSS log");
    return format == GnssFormat::Pos ? parsePos(text, path) : parsePlainGnssCsv(text, path);
}

} // namespace verstak::ins
