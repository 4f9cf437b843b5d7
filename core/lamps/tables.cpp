#include "lamps/tables.h"

#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace verstak::lamps {

namespace embedded {
// Defined in the sources generated from resources/colorimetry/*.csv at build time.
std::string cie1931_2deg_cmf();
std::string cie1964_10deg_cmf();
std::string cie_d_series_components();
std::string cie_illuminant_A();
std::string cie_fl_F1_F12();
std::string cie_tcs_13_3();
std::string tm30_ces99();
std::string tm30_ces99_1nm();
} // namespace embedded

namespace {

std::vector<std::string> splitCommas(const std::string& line)
{
    std::vector<std::string> cells;
    std::size_t begin = 0;
    while (true)
    {
        const auto comma = line.find(',', begin);
        cells.push_back(line.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin));
        if (comma == std::string::npos)
            return cells;
        begin = comma + 1;
    }
}

double parseCell(const std::string& cell, const std::string& where)
{
    double value = 0.0;
    const auto [end, error] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
    if (error != std::errc() || end != cell.data() + cell.size() || !std::isfinite(value))
        throw std::runtime_error(where + ": not a number: '" + cell + "'");
    return value;
}

} // namespace

std::size_t CieTable::columnIndex(const std::string& name) const
{
    for (std::size_t i = 0; i < columns.size(); ++i)
        if (columns[i] == name)
            return i;
    throw std::out_of_range(file + ": no column '" + name + "'");
}

double CieTable::at(std::size_t columnIndexValue, int wavelengthNm) const
{
    const int offset = wavelengthNm - startNm;
    if (offset < 0 || offset % stepNm != 0 || wavelengthNm > endNm())
        throw std::out_of_range(file + ": " + std::to_string(wavelengthNm) + " nm is not tabulated");
    return data[columnIndexValue][static_cast<std::size_t>(offset / stepNm)];
}

CieTable parseCieTable(const std::string& text, const std::string& file)
{
    CieTable table;
    table.file = file;
    std::istringstream in(text);
    std::string line;
    int lineNumber = 0;
    std::vector<int> wavelengths;
    while (std::getline(in, line))
    {
        ++lineNumber;
        if (!line.empty() && line.back() == '\r')
            line.pop_back();
        if (line.empty())
            continue;
        const auto cells = splitCommas(line);
        const std::string where = file + ":" + std::to_string(lineNumber);
        if (table.columns.empty())
        {
            if (cells.size() < 2 || cells[0] != "wavelength_nm")
                throw std::runtime_error(where + ": expected a header 'wavelength_nm,...'");
            table.columns.assign(cells.begin() + 1, cells.end());
            table.data.resize(table.columns.size());
            continue;
        }
        if (cells.size() != table.columns.size() + 1)
            throw std::runtime_error(where + ": expected " + std::to_string(table.columns.size() + 1) + " cells");
        const double wavelength = parseCell(cells[0], where);
        if (wavelength != std::floor(wavelength))
            throw std::runtime_error(where + ": wavelength is not an integer");
        wavelengths.push_back(static_cast<int>(wavelength));
        for (std::size_t k = 0; k < table.columns.size(); ++k)
            table.data[k].push_back(parseCell(cells[k + 1], where));
    }
    if (wavelengths.size() < 2)
        throw std::runtime_error(file + ": fewer than two rows");
    table.startNm = wavelengths[0];
    table.stepNm = wavelengths[1] - wavelengths[0];
    for (std::size_t i = 1; i < wavelengths.size(); ++i)
        if (wavelengths[i] - wavelengths[i - 1] != table.stepNm || table.stepNm <= 0)
            throw std::runtime_error(file + ": the wavelength grid is not regular at " +
                                     std::to_string(wavelengths[i]) + " nm");
    return table;
}

const CieTable& cmf1931()
{
    static const CieTable table = parseCieTable(embedded::cie1931_2deg_cmf(), "cie1931_2deg_cmf.csv");
    return table;
}

const CieTable& cmf1964()
{
    static const CieTable table = parseCieTable(embedded::cie1964_10deg_cmf(), "cie1964_10deg_cmf.csv");
    return table;
}

const CieTable& daylightComponents()
{
    static const CieTable table = parseCieTable(embedded::cie_d_series_components(), "cie_d_series_components.csv");
    return table;
}

const CieTable& illuminantATable()
{
    static const CieTable table = parseCieTable(embedded::cie_illuminant_A(), "cie_illuminant_A.csv");
    return table;
}

const CieTable& fluorescentTable()
{
    static const CieTable table = parseCieTable(embedded::cie_fl_F1_F12(), "cie_fl_F1_F12.csv");
    return table;
}

const CieTable& tcs133()
{
    static const CieTable table = parseCieTable(embedded::cie_tcs_13_3(), "cie_tcs_13_3.csv");
    return table;
}

const CieTable& ces99(int stepNm)
{
    static const CieTable five = parseCieTable(embedded::tm30_ces99(), "tm30_ces99.csv");
    if (stepNm == 5)
        return five;
    if (stepNm == 1)
    {
        static const CieTable one = parseCieTable(embedded::tm30_ces99_1nm(), "tm30_ces99_1nm.csv");
        return one;
    }
    throw std::invalid_argument("the CIE 224 colour evaluation samples exist at 1 nm and 5 nm only");
}

} // namespace verstak::lamps
