#include "plasma/series.h"

#include "common/error.h"
#include "common/text.h"
#include "io/files.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <optional>

namespace verstak::plasma {
namespace {

std::string_view trimmed(std::string_view s)
{
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r'))
        s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
        s.remove_suffix(1);
    return s;
}

/// Cells of one line: ';' or a tab separate when the line has one (a ',' is then a decimal
/// comma), otherwise ','. A trailing separator is ignored.
std::vector<std::string> cellsOf(std::string_view line)
{
    const bool semicolon = line.find(';') != std::string_view::npos || line.find('\t') != std::string_view::npos;
    std::vector<std::string> cells;
    std::string cell;
    for (char c : line) {
        if (semicolon ? (c == ';' || c == '\t') : c == ',') {
            cells.emplace_back(trimmed(cell));
            cell.clear();
        } else
            cell += semicolon && c == ',' ? '.' : c;
    }
    cells.emplace_back(trimmed(cell));
    if (cells.size() > 1 && cells.back().empty())
        cells.pop_back();
    return cells;
}

std::optional<double> numberOf(const std::string& cell)
{
    const char* begin = cell.data();
    const char* end = begin + cell.size();
    if (begin != end && *begin == '+')
        ++begin;
    double v = 0;
    const auto [stop, error] = std::from_chars(begin, end, v);
    if (begin == end || error != std::errc() || stop != end || !std::isfinite(v))
        return std::nullopt;
    return v;
}

/// The data rows of a CSV series with `minColumns`…`columns.size()` numeric cells each;
/// rows[i][c] (NaN where a row has fewer columns, which every row must then share).
struct Table
{
    std::vector<std::vector<double>> columns;
    std::size_t width = 0;
};

Table readTable(const std::string& text, const std::string& source, const std::vector<std::string>& names,
                std::size_t minColumns)
{
    Table table;
    table.columns.resize(names.size());
    std::size_t lineNumber = 0;
    bool seenRow = false, seenHeader = false;
    for (std::size_t at = 0; at <= text.size();) {
        const std::size_t end = std::min(text.find('\n', at), text.size());
        std::string_view line(text.data() + at, end - at);
        at = end + 1;
        ++lineNumber;
        const std::string where = source + ":" + std::to_string(lineNumber);
        if (const auto hash = line.find('#'); hash != std::string_view::npos)
            line = line.substr(0, hash);
        line = trimmed(line);
        if (line.empty()) {
            if (end == text.size())
                break;
            continue;
        }
        requireUtf8(line, where);
        const std::vector<std::string> cells = cellsOf(line);
        if (!seenRow && !seenHeader && !numberOf(cells.front())) {
            seenHeader = true; // a header row: names only
            continue;
        }
        if (cells.size() < minColumns || cells.size() > names.size())
            throw InputError(where, "expected " +
                                        (minColumns == names.size() ? std::to_string(minColumns)
                                                                    : std::to_string(minColumns) + "–" + std::to_string(names.size())) +
                                        " cells (" + [&] {
                                            std::string list;
                                            for (const auto& n : names)
                                                list += (list.empty() ? "" : ", ") + n;
                                            return list;
                                        }() + "), found " + std::to_string(cells.size()) + ": '" + clipForMessage(line) + "'");
        if (table.width == 0)
            table.width = cells.size();
        else if (cells.size() != table.width)
            throw InputError(where, "expected " + std::to_string(table.width) + " cells like the rows above, found " +
                                        std::to_string(cells.size()));
        for (std::size_t c = 0; c < cells.size(); ++c) {
            const auto v = numberOf(cells[c]);
            if (!v)
                throw InputError(where, names[c] + ": expected a number, found '" + clipForMessage(cells[c]) + "'");
            table.columns[c].push_back(*v);
        }
        if (table.columns[0].size() > kMaxSeriesRows)
            throw InputError(where, "more than " + std::to_string(kMaxSeriesRows) + " rows");
        const auto& t = table.columns[0];
        if (t.size() > 1 && !(t.back() > t[t.size() - 2]))
            throw InputError(where, names[0] + ": expected times that increase, found " + cells[0] + " after the previous row's " +
                                        clipForMessage(std::to_string(t[t.size() - 2])));
        seenRow = true;
        if (end == text.size())
            break;
    }
    if (!seenRow)
        throw InputError(source, "no data rows (expected " + names[0] + ", " + names[1] + ", …)");
    return table;
}

void requireRange(const std::vector<double>& values, double lo, double hi, const std::string& source, const std::string& name,
                  const std::string& unit)
{
    for (std::size_t i = 0; i < values.size(); ++i)
        if (values[i] < lo || values[i] > hi)
            throw InputError(source, "row " + std::to_string(i + 1) + ": " + name + " " + std::to_string(values[i]) + " is outside " +
                                         std::to_string(lo) + "…" + std::to_string(hi) + " " + unit);
}

} // namespace

int DiameterSeries::framesPerSecond() const
{
    if (t_s.size() < 2)
        return 1;
    std::vector<double> steps;
    for (std::size_t i = 1; i < t_s.size(); ++i)
        steps.push_back(t_s[i] - t_s[i - 1]);
    std::nth_element(steps.begin(), steps.begin() + std::ptrdiff_t(steps.size() / 2), steps.end());
    return std::max(1, int(std::lround(1.0 / steps[steps.size() / 2])));
}

TemperatureSeries parseTemperatureCsv(const std::string& text, const std::string& source)
{
    Table t = readTable(text, source, {"time_s", "temperature_c"}, 2);
    TemperatureSeries s{std::move(t.columns[0]), std::move(t.columns[1])};
    requireRange(s.temperature_c, -273.15, 5000.0, source, "temperature_c", "°C");
    if (s.t_s.size() < 3)
        throw InputError(source, "expected at least 3 temperature rows, found " + std::to_string(s.t_s.size()));
    return s;
}

DiameterSeries parseDiameterCsv(const std::string& text, const std::string& source)
{
    Table t = readTable(text, source, {"time_s", "d_max_mm", "d_min_mm"}, 2);
    DiameterSeries s;
    s.t_s = std::move(t.columns[0]);
    s.max_mm = std::move(t.columns[1]);
    if (t.width == 3)
        s.min_mm = std::move(t.columns[2]);
    requireRange(s.max_mm, 0.0, 1e5, source, "d_max_mm", "mm");
    requireRange(s.min_mm, 0.0, 1e5, source, "d_min_mm", "mm");
    for (std::size_t i = 0; i < s.min_mm.size(); ++i)
        if (s.min_mm[i] > s.max_mm[i] * (1 + 1e-9))
            throw InputError(source, "row " + std::to_string(i + 1) + ": d_min_mm is above d_max_mm");
    const double step = s.t_s.size() > 1 ? 1.0 / s.framesPerSecond() : 0.0;
    if (s.t_s.size() > 1 && step > 1.0)
        throw InputError(source, "time_s: frames are more than 1 s apart; the pulsations are summed over each second");
    return s;
}

std::string resolveStudyPath(const std::string& path, const std::string& studyPath)
{
    std::filesystem::path p(path);
    if (p.is_relative() && !studyPath.empty())
        p = std::filesystem::path(studyPath).parent_path() / p;
    return p.string();
}

std::string loadSeriesText(const SeriesSource& source, const std::string& studyPath, const std::string& where, std::string& name)
{
    if (!source.csv.empty()) {
        name = where;
        return source.csv;
    }
    const std::string path = resolveStudyPath(source.file, studyPath);
    name = toValidUtf8(path);
    return readInputFile(path, kMaxDataFileBytes, where + " series");
}

} // namespace verstak::plasma
