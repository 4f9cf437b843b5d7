#include "dock/angles.h"

#include "common/error.h"
#include "common/output.h"
#include "common/text.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <sstream>

namespace verstak::dock {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDegree = kPi / 180.0;
constexpr double kGon = kPi / 200.0;

std::string trim(const std::string& text)
{
    const auto first = text.find_first_not_of(" \t\r");
    if (first == std::string::npos)
        return {};
    const auto last = text.find_last_not_of(" \t\r");
    return text.substr(first, last - first + 1);
}

std::string lowercase(std::string text)
{
    std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return text;
}

/// A plain decimal number (optional sign, '+' allowed), or nothing.
std::optional<double> decimal(std::string number, bool decimalComma)
{
    if (decimalComma)
        std::replace(number.begin(), number.end(), ',', '.');
    const char* begin = number.data() + (number.size() > 1 && number[0] == '+' ? 1 : 0);
    const char* end = number.data() + number.size();
    double value = 0.0;
    const auto [stop, error] = std::from_chars(begin, end, value);
    if (number.empty() || error != std::errc() || stop != end || !std::isfinite(value))
        return std::nullopt;
    return value;
}

/// Degrees, minutes, seconds as "43°49'53.63\"", "43°49′53.63″", "43 49 53.63" or with
/// fewer parts ("43°49'", "43 49"); the sign of the degrees applies to the whole angle.
std::optional<double> dms(const std::string& text, bool decimalComma)
{
    std::string spaced;
    for (std::size_t i = 0; i < text.size();)
    {
        // The degree sign (U+00B0), prime (U+2032) and double prime (U+2033) in UTF-8.
        static const std::array<std::string, 5> marks = {"\xC2\xB0", "\xE2\x80\xB2", "\xE2\x80\xB3", "'", "\""};
        bool mark = false;
        for (const auto& m : marks)
            if (text.compare(i, m.size(), m) == 0)
            {
                spaced += ' ';
                i += m.size();
                mark = true;
                break;
            }
        if (!mark)
            spaced += text[i++];
    }
    std::istringstream parts(spaced);
    std::vector<std::string> fields;
    for (std::string field; parts >> field;)
        fields.push_back(field);
    if (fields.empty() || fields.size() > 3)
        return std::nullopt;
    const bool negative = fields[0][0] == '-';
    double value = 0.0;
    double scale = 1.0;
    for (std::size_t i = 0; i < fields.size(); ++i)
    {
        const auto part = decimal(fields[i], decimalComma);
        if (!part)
            return std::nullopt;
        // Only the last part may have a fraction; minutes and seconds are below 60 and unsigned.
        if (i + 1 < fields.size() && *part != std::floor(*part))
            return std::nullopt;
        if (i > 0 && (fields[i][0] == '-' || fields[i][0] == '+' || *part >= 60.0))
            return std::nullopt;
        value += std::abs(*part) / scale;
        scale *= 60.0;
    }
    return negative ? -value : value;
}

struct Column
{
    enum Role
    {
        Point,
        Station,
        Horizontal,
        Vertical
    } role;
    HorizontalKind horizontal = HorizontalKind::Azimuth;
    VerticalKind vertical = VerticalKind::Elevation;
    AngleUnit unit = AngleUnit::Degree;
    std::string name; ///< as written in the header
};

const char* const kHeaderHelp = "point, station, one of A/azimuth/hz and one of phi/elevation/zenith/v, each angle "
                                "with an optional unit _deg, _dms or _gon";

/// A header cell, or nothing if it names no column.
std::optional<Column> headerColumn(const std::string& cell, const AngleFormat& format)
{
    const std::string name = lowercase(cell);
    if (name == "point")
        return Column{Column::Point, {}, {}, {}, cell};
    if (name == "station")
        return Column{Column::Station, {}, {}, {}, cell};
    std::string quantity = name;
    std::optional<AngleUnit> unit;
    if (const auto at = name.rfind('_'); at != std::string::npos)
    {
        const std::string suffix = name.substr(at + 1);
        if (suffix == "deg" || suffix == "dms")
            unit = AngleUnit::Degree;
        else if (suffix == "gon")
            unit = AngleUnit::Gon;
        if (unit)
            quantity = name.substr(0, at);
    }
    Column column{Column::Horizontal, {}, {}, {}, cell};
    if (quantity == "a" || quantity == "azimuth" || quantity == "hz")
    {
        column.horizontal = quantity == "a"         ? HorizontalKind::Azimuth
                            : quantity == "azimuth" ? HorizontalKind::SurveyAzimuth
                                                    : HorizontalKind::Circle;
        column.unit = unit.value_or(format.horizontalUnit);
        return column;
    }
    if (quantity == "phi" || quantity == "elevation" || quantity == "zenith" || quantity == "v")
    {
        column.role = Column::Vertical;
        column.vertical = quantity == "phi" || quantity == "elevation" ? VerticalKind::Elevation : VerticalKind::Zenith;
        column.unit = unit.value_or(format.verticalUnit);
        return column;
    }
    return std::nullopt;
}

std::vector<std::string> splitCells(const std::string& content, char delimiter)
{
    std::vector<std::string> cells;
    std::size_t from = 0;
    for (;;)
    {
        const std::size_t at = content.find(delimiter, from);
        cells.push_back(trim(content.substr(from, at == std::string::npos ? std::string::npos : at - from)));
        if (at == std::string::npos)
            return cells;
        from = at + 1;
    }
}

} // namespace

double wrapAngle(double angle)
{
    angle = std::remainder(angle, 2.0 * kPi);
    return angle <= -kPi ? angle + 2.0 * kPi : angle;
}

double toAzimuth(double value, HorizontalKind kind, double orientation)
{
    switch (kind)
    {
    case HorizontalKind::Azimuth:
        return wrapAngle(value);
    case HorizontalKind::SurveyAzimuth:
        return wrapAngle(0.5 * kPi - value);
    case HorizontalKind::Circle:
        return wrapAngle(orientation - value);
    }
    return value;
}

double fromAzimuth(double azimuth, HorizontalKind kind, double orientation)
{
    auto positive = [](double angle) {
        angle = wrapAngle(angle);
        return angle < 0.0 ? angle + 2.0 * kPi : angle;
    };
    switch (kind)
    {
    case HorizontalKind::Azimuth:
        return wrapAngle(azimuth);
    case HorizontalKind::SurveyAzimuth:
        return positive(0.5 * kPi - azimuth);
    case HorizontalKind::Circle:
        return positive(orientation - azimuth);
    }
    return azimuth;
}

double toElevation(double value, VerticalKind kind)
{
    return kind == VerticalKind::Zenith ? 0.5 * kPi - value : value;
}

double parseAngle(const std::string& text, AngleUnit unit, bool decimalComma, const std::string& where,
                  const std::string& column)
{
    if (const auto value = decimal(text, decimalComma))
        return *value * (unit == AngleUnit::Gon ? kGon : kDegree);
    if (unit == AngleUnit::Degree)
        if (const auto value = dms(text, decimalComma))
            return *value * kDegree;
    throw InputError(where, column + ": expected " +
                                (unit == AngleUnit::Gon ? std::string("a number in gon")
                                                        : std::string("degrees (41.9476 or 41°56'51.4\" or 41 56 51.4)")) +
                                ", found '" + clipForMessage(text) + "'");
}

std::string formatDms(double radians, int secondDecimals)
{
    const double degrees = std::abs(radians) / kDegree;
    const double unit = std::pow(10.0, secondDecimals);
    // Round the whole angle in units of the last second decimal so that 59.995″ carries.
    const long long ticks = std::llround(degrees * 3600.0 * unit);
    const long long perDegree = static_cast<long long>(3600.0 * unit);
    const long long perMinute = static_cast<long long>(60.0 * unit);
    const long long d = ticks / perDegree;
    const long long m = (ticks % perDegree) / perMinute;
    const double s = static_cast<double>(ticks % perMinute) / unit;
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%s%lld\xC2\xB0%02lld\xE2\x80\xB2%0*.*f\xE2\x80\xB3",
                  radians < 0 && ticks > 0 ? "-" : "", d, m, secondDecimals + (secondDecimals > 0 ? 3 : 2),
                  secondDecimals, s);
    return buffer;
}

std::string horizontalKindId(HorizontalKind kind)
{
    switch (kind)
    {
    case HorizontalKind::Azimuth:
        return "A";
    case HorizontalKind::SurveyAzimuth:
        return "azimuth";
    case HorizontalKind::Circle:
        return "hz";
    }
    return "A";
}

std::string verticalKindId(VerticalKind kind)
{
    return kind == VerticalKind::Zenith ? "zenith" : "phi";
}

std::string unitId(AngleUnit unit)
{
    return unit == AngleUnit::Gon ? "gon" : "deg";
}

std::vector<MeasuredAngle> parseMeasuredAnglesCsv(const std::string& text, const std::string& source,
                                                  const AngleFormat& format)
{
    // Without a header: point, station, horizontal, vertical as the format says.
    std::vector<Column> columns = {
        {Column::Point, {}, {}, {}, "point"},
        {Column::Station, {}, {}, {}, "station"},
        {Column::Horizontal, format.horizontal, {}, format.horizontalUnit,
         horizontalKindId(format.horizontal) + "_" + unitId(format.horizontalUnit)},
        {Column::Vertical, {}, format.vertical, format.verticalUnit,
         verticalKindId(format.vertical) + "_" + unitId(format.verticalUnit)},
    };
    // The workbench's own names for the default format, as the messages always said.
    if (format.horizontal == HorizontalKind::Azimuth && format.horizontalUnit == AngleUnit::Degree)
        columns[2].name = "A_deg";
    if (format.vertical == VerticalKind::Elevation && format.verticalUnit == AngleUnit::Degree)
        columns[3].name = "phi_deg";
    auto describeColumns = [&] {
        std::string names;
        for (const auto& c : columns)
            names += (names.empty() ? "" : ", ") + c.name;
        return names;
    };

    std::vector<MeasuredAngle> rows;
    std::istringstream in(text);
    std::string line;
    int lineNumber = 0;
    char delimiter = 0; // fixed by the first row: ';', tab or ','
    bool firstRow = true;
    while (std::getline(in, line))
    {
        ++lineNumber;
        if (lineNumber == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0)
            line.erase(0, 3); // UTF-8 byte order mark
        const std::string where = source + ":" + std::to_string(lineNumber);
        const std::string content = trim(line);
        if (content.empty() || content[0] == '#')
            continue;
        requireUtf8(content, where);
        if (!delimiter)
            delimiter = content.find(';') != std::string::npos    ? ';'
                        : content.find('\t') != std::string::npos ? '\t'
                                                                  : ',';
        // Count before splitting: a long line of separators must not become millions of cells.
        const auto separators = static_cast<std::size_t>(std::count(content.begin(), content.end(), delimiter));
        if (separators > 16)
            throw InputError(where, "expected " + std::to_string(columns.size()) + " columns (" + describeColumns() +
                                        "), found " + std::to_string(separators + 1));
        const std::vector<std::string> cells = splitCells(content, delimiter);
        const std::string separator = delimiter == '\t' ? "tab" : "'" + std::string(1, delimiter) + "'";

        // A header names its columns, in any order; it is recognised by any cell being a
        // column name (so that a mistyped or reordered header is not read as data).
        const bool header = firstRow && std::any_of(cells.begin(), cells.end(), [&](const std::string& cell) {
                                return headerColumn(cell, format).has_value();
                            });
        firstRow = false;
        if (header)
        {
            std::vector<Column> named;
            int roles[4] = {0, 0, 0, 0};
            for (std::size_t c = 0; c < cells.size(); ++c)
            {
                const auto column = headerColumn(cells[c], format);
                if (!column)
                    throw InputError(where, "header column " + std::to_string(c + 1) + ": '" + clipForMessage(cells[c]) +
                                                "' is not a column name (expected " + kHeaderHelp + ")");
                if (++roles[column->role] > 1)
                    throw InputError(where, "header column " + std::to_string(c + 1) + ": a second " +
                                                (column->role == Column::Point         ? "point"
                                                 : column->role == Column::Station     ? "station"
                                                 : column->role == Column::Horizontal ? "horizontal angle"
                                                                                       : "vertical angle") +
                                                " column ('" + clipForMessage(cells[c]) + "')");
                named.push_back(*column);
            }
            static const char* const roleNames[] = {"point", "station", "a horizontal angle (A, azimuth or hz)",
                                                    "a vertical angle (phi, elevation, zenith or v)"};
            for (int r = 0; r < 4; ++r)
                if (roles[r] == 0)
                    throw InputError(where, std::string("header: no column for ") + roleNames[r] + " (expected " +
                                                kHeaderHelp + ")");
            columns = named;
            continue;
        }
        if (cells.size() != columns.size())
        {
            std::string message = "expected " + std::to_string(columns.size()) + " columns (" + describeColumns() +
                                  ") separated by " + separator + ", found " + std::to_string(cells.size());
            std::size_t trailing = 0;
            while (trailing < cells.size() && cells[cells.size() - 1 - trailing].empty())
                ++trailing;
            if (cells.size() > columns.size() && cells.size() - trailing == columns.size())
                message += " (a trailing " + separator + " after the last column)";
            else if (delimiter == ',' && cells.size() > columns.size())
                message += " (with decimal commas, separate the columns by ';' or tab)";
            throw InputError(where, message);
        }
        MeasuredAngle row;
        row.line = lineNumber;
        for (std::size_t c = 0; c < columns.size(); ++c)
        {
            const Column& column = columns[c];
            const std::string& cell = cells[c];
            switch (column.role)
            {
            case Column::Point:
            case Column::Station:
                if (cell.empty())
                    throw InputError(where, std::string(column.role == Column::Point ? "point" : "station") +
                                                ": empty name");
                (column.role == Column::Point ? row.point : row.station) = cell;
                break;
            case Column::Horizontal:
            {
                // A decimal comma is unambiguous once the columns are not comma-separated.
                row.horizontal = parseAngle(cell, column.unit, delimiter != ',', where, column.name);
                row.horizontalKind = column.horizontal;
                if (std::abs(row.horizontal) > 2.0 * kPi + 1e-12)
                    throw InputError(where, column.name + ": a horizontal angle must be within ±360° (±400 gon), found '" +
                                                clipForMessage(cell) + "'");
                break;
            }
            case Column::Vertical:
            {
                row.vertical = parseAngle(cell, column.unit, delimiter != ',', where, column.name);
                row.verticalKind = column.vertical;
                const bool zenith = column.vertical == VerticalKind::Zenith;
                if (zenith ? (row.vertical < 0.0 || row.vertical > kPi) : std::abs(row.vertical) > 0.5 * kPi)
                {
                    // The usual cause: the other kind of vertical angle.
                    const bool otherKind = zenith ? row.vertical >= -0.5 * kPi : row.vertical > 0.0 && row.vertical <= kPi;
                    throw InputError(where, column.name +
                                                (zenith ? ": a zenith angle must be within 0…180° (0…200 gon), found '"
                                                        : ": elevation must be within ±90° (±100 gon), found '") +
                                                clipForMessage(cell) + "'" +
                                                (!otherKind ? ""
                                                 : zenith   ? " (an elevation? read the column as phi)"
                                                            : " (a zenith angle? read the column as zenith)"));
                }
                break;
            }
            }
        }
        row.angles = {toAzimuth(row.horizontal, row.horizontalKind), toElevation(row.vertical, row.verticalKind)};
        if (row.horizontalKind == HorizontalKind::Circle)
            row.angles.azimuth = row.horizontal; // oriented later (orientedAngles)
        if (rows.size() >= kMaxMeasuredAngles)
            throw InputError(where, "more than " + std::to_string(kMaxMeasuredAngles) + " measured angles");
        rows.push_back(std::move(row));
    }
    return rows;
}

} // namespace verstak::dock
