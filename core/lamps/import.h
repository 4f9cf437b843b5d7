// Reading measured spectra from text files: CSV, TSV, semicolon- or space-separated,
// decimal point or decimal comma, with or without a header, with the metadata lines that
// spectroradiometer exports put before the data ("380 0,0123", "380;0.0123", "380,0.0123",
// "380\t1.2e-3"). Every error names the file and the line: InputError("<file>:<line>", …).
#pragma once

#include "lamps/spectrum.h"

#include <cstdint>
#include <optional>
#include <string>

namespace verstak::lamps {

struct ImportOptions
{
    /// Which column holds the values: 1-based, counting the wavelength column as 0
    /// (default 1, the column right after the wavelengths).
    std::optional<std::size_t> valueColumn;
    /// Or the column's name in the header line (case-insensitive).
    std::optional<std::string> valueColumnName;
    /// Force the unit; by default W/nm (or mW/nm, µW/nm, nW/nm) is recognised in the
    /// header or metadata, anything else is relative.
    std::optional<SpectrumUnit> unit;
    /// The unit of the wavelength column: nm (default) or µm (multiplied by 1000).
    bool wavelengthsInMicrometres = false;
};

/// The shortest range a spectrum must cover; CIE 13.3 and TM-30 want 380–780 nm, and a
/// shorter spectrum is accepted with a note as long as it covers this.
inline constexpr double kMinimumCoverageStartNm = 400.0;
inline constexpr double kMinimumCoverageEndNm = 700.0;

/// Spectrometer exports are kilobytes; these bound the memory a wrong file can take.
inline constexpr std::uint64_t kMaxSpectrumBytes = 16ull << 20;
inline constexpr int kMaxSpectrumLines = 200000;

/// Parse spectrum text; `source` names it in errors and becomes the spectrum's name
/// (its file stem). Notes on the result say what was detected and adjusted.
Spectrum parseSpectrumText(const std::string& text, const std::string& source, const ImportOptions& options = {});

/// Read and parse a spectrum file.
Spectrum importSpectrum(const std::string& path, const ImportOptions& options = {});

} // namespace verstak::lamps
