// The CIE tables of resources/colorimetry/, compiled into the core (see the "Lamps" block
// of core/CMakeLists.txt). Each table is parsed once, on first use, and then shared.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace verstak::lamps {

/// A CIE table on a regular integer-nanometre grid: one wavelength column and named
/// value columns, as the CIE publishes them.
struct CieTable
{
    std::string file;                      ///< "cie1931_2deg_cmf.csv"
    int startNm = 0;
    int stepNm = 1;
    std::vector<std::string> columns;      ///< value column names, without wavelength_nm
    std::vector<std::vector<double>> data; ///< data[column][row]

    std::size_t rows() const { return data.empty() ? 0 : data.front().size(); }
    int endNm() const { return startNm + stepNm * static_cast<int>(rows() - 1); }
    /// Index of a named column; throws std::out_of_range naming the table.
    std::size_t columnIndex(const std::string& name) const;
    const std::vector<double>& column(const std::string& name) const { return data[columnIndex(name)]; }
    /// The value of a column at a tabulated wavelength (must lie on the grid).
    double at(std::size_t column, int wavelengthNm) const;
};

const CieTable& cmf1931();           ///< x_bar, y_bar, z_bar: 360–830 nm, 1 nm (CIE 018:2019)
const CieTable& cmf1964();           ///< x_bar_10, y_bar_10, z_bar_10: 360–830 nm, 1 nm
const CieTable& daylightComponents();///< S0, S1, S2: 300–830 nm, 5 nm (CIE 015:2018 Table 6)
const CieTable& illuminantATable();  ///< S_A: 300–830 nm, 1 nm
const CieTable& fluorescentTable();  ///< F1…F12: 380–780 nm, 5 nm (CIE 015:2018 Table 10)
const CieTable& tcs133();            ///< TCS01…TCS14: 360–830 nm, 5 nm (CIE 13.3-1995)
const CieTable& ces99(int stepNm);   ///< CES01…CES99: 380–780 nm at 5 nm or 1 nm (CIE 224:2017)

/// Parse a table in the shipped format (header row, integer wavelengths on a regular
/// grid, no empty cells). Throws std::runtime_error naming `file` and the line.
CieTable parseCieTable(const std::string& text, const std::string& file);

} // namespace verstak::lamps
