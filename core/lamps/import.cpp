#include "lamps/import.h"

#include "common/error.h"
#include "common/output.h"
#include "common/text.h"
#include "io/files.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <vector>

namespace verstak::lamps {

namespace {

std::string trim(const std::string& text)
{
    const auto begin = text.find_first_not_of(" \t\r\n\f\v");
    if (begin == std::string::npos)
        return {};
    const auto end = text.find_last_not_of(" \t\r\n\f\v");
    return text.substr(begin, end - begin + 1);
}

std::string lowercase(std::string text)
{
    for (char& c : text)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return text;
}

bool isSpace(char c)
{
    return c == ' ' || c == '\t';
}

/// Split one line into cells. ';' or a tab separate cells when present (a ',' is then a
/// decimal comma); otherwise runs of spaces do (a ',' right before a space is a
/// separator, any other ',' a decimal comma); a line without any of these is split at
/// ','. Cells come back with '.' as the decimal point.
std::vector<std::string> splitCells(const std::string& line)
{
    std::vector<std::string> cells;
    auto push = [&](std::string cell) {
        cell = trim(cell);
        std::replace(cell.begin(), cell.end(), ',', '.');
        cells.push_back(std::move(cell));
    };
    if (line.find(';') != std::string::npos || line.find('\t') != std::string::npos)
    {
        std::string cell;
        for (char c : line)
        {
            if (c == ';' || c == '\t')
            {
                push(cell);
                cell.clear();
            }
            else
                cell += c;
        }
        push(cell);
    }
    else if (line.find(' ') != std::string::npos)
    {
        std::string cleaned;
        for (std::size_t i = 0; i < line.size(); ++i)
            cleaned += line[i] == ',' && i + 1 < line.size() && isSpace(line[i + 1]) ? ' ' : line[i];
        std::istringstream words(cleaned);
        std::string word;
        while (words >> word)
            push(word);
    }
    else
    {
        std::string cell;
        for (char c : line)
        {
            if (c == ',')
            {
                cells.push_back(trim(cell));
                cell.clear();
            }
            else
                cell += c;
        }
        cells.push_back(trim(cell));
    }
    while (!cells.empty() && cells.back().empty())
        cells.pop_back(); // a trailing separator
    return cells;
}

/// A whole cell as a number (NaN and infinities included, so that they can be reported).
std::optional<double> parseNumber(const std::string& cell)
{
    if (cell.empty())
        return std::nullopt;
    const char* begin = cell.data();
    const char* end = cell.data() + cell.size();
    if (*begin == '+')
        ++begin;
    double value = 0.0;
    const auto [stop, error] = std::from_chars(begin, end, value);
    if (error != std::errc() || stop != end)
        return std::nullopt;
    return value;
}

struct Line
{
    int number = 0;
    std::string text;
    std::vector<std::string> cells;
    bool data = false; ///< at least two cells, the first two numbers
};

/// W/nm and its SI prefixes (mW, µW, uW, nW) in the metadata and header text; nullopt if
/// none. Units per area or solid angle (W/(m²·nm), W/(sr·nm)) do not match: they are not
/// spectral radiant flux.
std::optional<std::pair<double, std::string>> detectFluxUnit(const std::vector<std::string>& metadata)
{
    auto isLetter = [](char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0; };
    for (const auto& line : metadata)
    {
        // Lower case, without spaces around '/', so "W / nm" reads as "w/nm".
        std::string text;
        for (char c : lowercase(line))
        {
            if (isSpace(c) && !text.empty() && text.back() == '/')
                continue;
            if (c == '/')
                while (!text.empty() && isSpace(text.back()))
                    text.pop_back();
            text += c;
        }
        for (auto at = text.find("w/nm"); at != std::string::npos; at = text.find("w/nm", at + 1))
        {
            const auto after = at + 4;
            if (after < text.size() && isLetter(text[after]))
                continue; // "w/nmx": some other word
            auto before = [&](std::size_t back) { return at >= back ? text[at - back] : ' '; };
            if (!isLetter(before(1)) && static_cast<unsigned char>(before(1)) < 0x80)
                return std::make_pair(1.0, std::string("W/nm"));
            struct Prefix
            {
                const char* text;
                double scale;
                const char* name;
            };
            static const Prefix prefixes[] = {{"m", 1e-3, "mW/nm"},        {"u", 1e-6, "µW/nm"},
                                              {"n", 1e-9, "nW/nm"},        {"\xc2\xb5", 1e-6, "µW/nm"},
                                              {"\xce\xbc", 1e-6, "µW/nm"}, {"\xb5", 1e-6, "µW/nm"}};
            for (const auto& prefix : prefixes)
            {
                const std::size_t length = std::char_traits<char>::length(prefix.text);
                if (at < length || text.compare(at - length, length, prefix.text) != 0)
                    continue;
                const char preceding = at > length ? text[at - length - 1] : ' ';
                if (!isLetter(preceding))
                    return std::make_pair(prefix.scale, std::string(prefix.name));
            }
        }
    }
    return std::nullopt;
}

} // namespace

Spectrum parseSpectrumText(const std::string& bytes, const std::string& source, const ImportOptions& options)
{
    // Instruments write their metadata in the system's 8-bit code page as often as in
    // UTF-8 ("\xb5W/nm"): text that is not UTF-8 is read as Latin-1, and said so.
    std::vector<std::string> notes;
    const bool utf8 = isValidUtf8(bytes);
    const std::string text = utf8 ? bytes : latin1ToUtf8(bytes);
    if (!utf8)
        notes.push_back("the file is not UTF-8 text; it was read as Latin-1 (ISO 8859-1)");
    // Lines, without a UTF-8 byte-order mark and CR.
    std::vector<Line> lines;
    {
        std::istringstream in(text);
        std::string raw;
        int number = 0;
        while (std::getline(in, raw))
        {
            if (++number > kMaxSpectrumLines)
                throw InputError(source, "more than " + std::to_string(kMaxSpectrumLines) +
                                             " lines: this is not a spectrum file");
            if (number == 1 && raw.rfind("\xef\xbb\xbf", 0) == 0)
                raw.erase(0, 3);
            Line line;
            line.number = number;
            line.text = trim(raw);
            const bool comment = line.text.rfind('#', 0) == 0 || line.text.rfind('%', 0) == 0 ||
                                 line.text.rfind("//", 0) == 0;
            if (!comment && !line.text.empty())
            {
                line.cells = splitCells(line.text);
                line.data = line.cells.size() >= 2 && parseNumber(line.cells[0]) && parseNumber(line.cells[1]);
            }
            lines.push_back(std::move(line));
        }
    }
    auto where = [&](int lineNumber) { return source + ":" + std::to_string(lineNumber); };

    const auto first = std::find_if(lines.begin(), lines.end(), [](const Line& l) { return l.data; });
    if (first == lines.end())
        throw InputError(source, "no data found: expected lines of a wavelength in nm and a value, e.g. "
                                 "\"380 0,0123\", \"380;0.0123\" or \"380,0.0123\"");

    // Metadata: everything before the data; the header is its last non-empty line.
    std::vector<std::string> metadata;
    const Line* header = nullptr;
    for (auto it = lines.begin(); it != first; ++it)
        if (!it->text.empty())
        {
            metadata.push_back(it->text);
            if (!it->cells.empty())
                header = &*it;
        }

    // Which column holds the values.
    std::size_t valueColumn = options.valueColumn.value_or(1);
    if (options.valueColumnName)
    {
        if (!header)
            throw InputError(source, "there is no header line to find the column '" +
                                         clipForMessage(*options.valueColumnName) + "' in");
        const std::string wanted = lowercase(*options.valueColumnName);
        const auto found = std::find_if(header->cells.begin(), header->cells.end(),
                                        [&](const std::string& cell) { return lowercase(cell) == wanted; });
        if (found == header->cells.end())
            throw InputError(where(header->number),
                             "the header has no column '" + clipForMessage(*options.valueColumnName) + "'");
        valueColumn = static_cast<std::size_t>(found - header->cells.begin());
        if (valueColumn == 0)
            throw InputError(where(header->number), "column '" + clipForMessage(*options.valueColumnName) +
                                                        "' is the wavelength column");
    }
    if (valueColumn == 0)
        throw InputError(source, "the value column cannot be column 0, which holds the wavelengths");

    // The data block: consecutive data lines. After it only non-data lines may follow (a
    // footer); a data line after a gap means the block was interrupted by a bad line.
    auto blockEnd = first;
    while (blockEnd != lines.end() && blockEnd->data)
        ++blockEnd;
    const auto laterData = std::find_if(blockEnd, lines.end(), [](const Line& l) { return l.data; });
    if (laterData != lines.end())
    {
        if (blockEnd->text.empty())
            throw InputError(where(blockEnd->number), "empty line inside the data (data continues at line " +
                                                          std::to_string(laterData->number) + ")");
        throw InputError(where(blockEnd->number), "expected a wavelength and a value, found \"" + clipForMessage(blockEnd->text) + "\"");
    }

    std::vector<double> wavelengths, values;
    std::vector<int> lineNumbers;
    for (auto it = first; it != blockEnd; ++it)
    {
        if (valueColumn >= it->cells.size())
            throw InputError(where(it->number), "no value column " + std::to_string(valueColumn) + " (the line has " +
                                                    std::to_string(it->cells.size()) + " cells)");
        const auto wavelength = parseNumber(it->cells[0]);
        const auto value = parseNumber(it->cells[valueColumn]);
        if (!value)
            throw InputError(where(it->number), "the value \"" + clipForMessage(it->cells[valueColumn]) + "\" is not a number");
        if (!std::isfinite(*wavelength))
            throw InputError(where(it->number), "the wavelength is not a finite number (\"" + clipForMessage(it->cells[0]) + "\")");
        if (!std::isfinite(*value))
            throw InputError(where(it->number), "the value is not a finite number (\"" + clipForMessage(it->cells[valueColumn]) + "\")");
        if (*wavelength <= 0.0)
            throw InputError(where(it->number), "the wavelength " + formatNumber(*wavelength) + " nm is not positive");
        wavelengths.push_back(options.wavelengthsInMicrometres ? 1000.0 * *wavelength : *wavelength);
        values.push_back(*value);
        lineNumbers.push_back(it->number);
    }
    if (wavelengths.size() < 10)
        throw InputError(source, "only " + std::to_string(wavelengths.size()) +
                                     " data lines: a spectrum needs at least 10 samples");

    // Wavelengths must be strictly monotonic; a descending file is turned around.
    const bool descending = wavelengths[1] < wavelengths[0];
    for (std::size_t i = 1; i < wavelengths.size(); ++i)
    {
        const bool ordered = descending ? wavelengths[i] < wavelengths[i - 1] : wavelengths[i] > wavelengths[i - 1];
        if (!ordered)
            throw InputError(where(lineNumbers[i]),
                             "wavelength " + formatNumber(wavelengths[i]) + " nm after " +
                                 formatNumber(wavelengths[i - 1]) + " nm: the wavelengths must be strictly " +
                                 (descending ? "decreasing" : "increasing") + " (no repeats, no reordering)");
    }
    if (descending)
    {
        std::reverse(wavelengths.begin(), wavelengths.end());
        std::reverse(values.begin(), values.end());
        std::reverse(lineNumbers.begin(), lineNumbers.end());
        notes.push_back("wavelengths were in decreasing order and have been put in increasing order");
    }
    const double lowest = wavelengths.front(), highest = wavelengths.back();
    if (highest < 10.0)
        throw InputError(where(lineNumbers.back()), "wavelengths " + formatNumber(lowest) + "…" + formatNumber(highest) +
                                                        " look like µm: the first column must be in nm (or say the wavelengths are in µm)");
    if (lowest > kMinimumCoverageStartNm || highest < kMinimumCoverageEndNm)
        throw InputError(source, "the wavelength range " + formatNumber(lowest) + "–" + formatNumber(highest) +
                                     " nm is too narrow: at least 400–700 nm is needed (380–780 nm for CIE 13.3 "
                                     "and TM-30)");
    if (lowest > 380.0 || highest < 780.0)
        notes.push_back("the spectrum covers " + formatNumber(lowest) + "–" + formatNumber(highest) +
                        " nm, not all of 380–780 nm: the missing part counts as zero");

    // Negative values: a little detector noise around zero is set to zero (and said so);
    // anything larger is an error.
    const double peak = *std::max_element(values.begin(), values.end());
    if (!(peak > 0.0))
        throw InputError(source, "no positive values: the spectrum is empty");
    std::size_t clipped = 0;
    double mostNegative = 0.0;
    for (std::size_t i = 0; i < values.size(); ++i)
    {
        if (values[i] >= 0.0)
            continue;
        if (values[i] < -0.01 * peak)
            throw InputError(where(lineNumbers[i]), "negative value " + formatNumber(values[i]) + " at " +
                                                        formatNumber(wavelengths[i]) +
                                                        " nm (more than 1 % of the peak, so not detector noise)");
        mostNegative = std::min(mostNegative, values[i]);
        values[i] = 0.0;
        ++clipped;
    }
    if (clipped)
        notes.push_back(std::to_string(clipped) + " small negative values (down to " + formatNumber(mostNegative, 3) +
                        ", within 1 % of the peak: detector noise) were set to 0");
    double widestStep = 0.0;
    for (std::size_t i = 1; i < wavelengths.size(); ++i)
        widestStep = std::max(widestStep, wavelengths[i] - wavelengths[i - 1]);
    if (widestStep > 5.0 + 1e-9)
        notes.push_back("coarse sampling (steps up to " + formatNumber(widestStep, 3) +
                        " nm): mercury lines are poorly resolved; CIE 13.3 asks for 5 nm or finer");

    SpectrumUnit unit = SpectrumUnit::Relative;
    double scale = 1.0;
    if (options.unit)
        unit = *options.unit;
    else if (const auto detected = detectFluxUnit(metadata))
    {
        unit = SpectrumUnit::WattsPerNanometre;
        scale = detected->first;
        notes.push_back("absolute spectral radiant flux: unit " + detected->second + " found in the header" +
                        (scale != 1.0 ? ", converted to W/nm" : ""));
    }
    if (scale != 1.0)
        for (double& v : values)
            v *= scale;

    Spectrum spectrum(std::move(wavelengths), std::move(values), unit,
                      std::filesystem::path(source).stem().string());
    if (options.wavelengthsInMicrometres)
        notes.push_back("wavelengths read in µm and converted to nm");
    notes.insert(notes.begin(), "imported from " + source + " (" + std::to_string(spectrum.size()) + " samples, " +
                                    formatNumber(lowest) + "–" + formatNumber(highest) + " nm, data from line " +
                                    std::to_string(lineNumbers.front()) + ")");
    spectrum.notes = std::move(notes);
    return spectrum;
}

Spectrum importSpectrum(const std::string& path, const ImportOptions& options)
{
    return parseSpectrumText(readInputFile(path, kMaxSpectrumBytes, "spectrum"), toValidUtf8(path), options);
}

} // namespace verstak::lamps
