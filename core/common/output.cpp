#include "common/output.h"

#include "common/output_check.h"
#include "common/text.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace verstak {

namespace {

std::string nonFiniteName(double v)
{
    return std::isnan(v) ? "NaN" : (v > 0 ? "+infinity" : "-infinity");
}

std::string findInvalidJson(const Json& value, const std::string& path)
{
    const auto child = [&](const std::string& key) { return path.empty() ? key : path + "." + key; };
    switch (value.type())
    {
    case Json::value_t::number_float:
        if (!std::isfinite(value.get<double>()))
            return (path.empty() ? "the result" : path) + " is " + nonFiniteName(value.get<double>());
        return {};
    case Json::value_t::string:
        if (!isValidUtf8(value.get_ref<const std::string&>()))
            return path + " is not UTF-8 text: '" + clipForMessage(value.get_ref<const std::string&>()) + "'";
        return {};
    case Json::value_t::object:
        for (const auto& item : value.items())
        {
            if (!isValidUtf8(item.key()))
                return child(clipForMessage(item.key())) + ": the key is not UTF-8 text";
            if (auto problem = findInvalidJson(item.value(), child(item.key())); !problem.empty())
                return problem;
        }
        return {};
    case Json::value_t::array:
        for (std::size_t i = 0; i < value.size(); ++i)
            if (auto problem = findInvalidJson(value[i], path + "[" + std::to_string(i) + "]"); !problem.empty())
                return problem;
        return {};
    default:
        return {};
    }
}

/// A table cell that is a non-finite number as printf, std::to_string or iostreams write it.
bool isNonFiniteText(const std::string& cell)
{
    std::string t;
    for (const char c : cell)
        if (!std::isspace(static_cast<unsigned char>(c)))
            t += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (!t.empty() && (t[0] == '-' || t[0] == '+'))
        t.erase(0, 1);
    return t == "nan" || t == "inf" || t == "infinity" || t.rfind("nan(", 0) == 0;
}

std::string findInvalidSeries(const std::vector<double>& values, const std::string& where)
{
    const auto bad = std::find_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); });
    if (bad == values.end())
        return {};
    return where + "[" + std::to_string(bad - values.begin()) + "] is " + nonFiniteName(*bad);
}

} // namespace

std::string findInvalidOutput(const RunOutput& output)
{
    if (auto problem = findInvalidJson(output.result, ""); !problem.empty())
        return "result.json: " + problem;
    for (const auto& figure : output.figures)
        for (const auto& series : figure.series)
        {
            const std::string where = "figure '" + figure.id + "', series '" + clipForMessage(series.name) + "': ";
            if (auto problem = findInvalidSeries(series.x, where + "x"); !problem.empty())
                return problem;
            if (auto problem = findInvalidSeries(series.y, where + "y"); !problem.empty())
                return problem;
        }
    for (const auto& table : output.tables)
        for (std::size_t r = 0; r < table.rows.size(); ++r)
            for (std::size_t c = 0; c < table.rows[r].size(); ++c)
            {
                const std::string& cell = table.rows[r][c];
                const std::string where = "table '" + table.id + "', row " + std::to_string(r + 1) + ", column '" +
                                          (c < table.columns.size() ? table.columns[c] : std::to_string(c + 1)) + "'";
                if (isNonFiniteText(cell))
                    return where + " is " + cell;
                if (!isValidUtf8(cell))
                    return where + " is not UTF-8 text";
            }
    std::vector<std::string> texts = {output.title};
    for (const auto& [name, value] : output.parameters)
    {
        texts.push_back(name);
        texts.push_back(value);
    }
    for (const auto& text : texts)
        if (!isValidUtf8(text))
            return "the report text '" + clipForMessage(text) + "' is not UTF-8";
    return {};
}

void requireValidOutput(const RunOutput& output)
{
    if (const std::string problem = findInvalidOutput(output); !problem.empty())
        throw std::runtime_error("the run produced an invalid value: " + problem);
}

std::string formatNumber(double value, int digits)
{
    if (!std::isfinite(value))
        return std::isnan(value) ? "n/a" : (value > 0 ? "inf" : "-inf");
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
    return buffer;
}

} // namespace verstak
