// Lamps study: a set of lamps to compare side by side (CIE reference illuminants,
// imported spectra, phosphor models) and, optionally, an article's printed tables to
// re-check ("declared vs measured", derived columns recomputed with interval arithmetic).
//
// {"verstak": 1, "domain": "lamps", "name": "...", "description": "...",
//  "white_point": "E" | "D65", "render_colours": true,
//  "lamps": [{"name": "...", "spectrum": {"cie": "F2"} | {"file": "a.csv", "column": 1,
//                                                  "wavelength_unit": "nm" | "um", "unit": "relative" | "W/nm"}
//                                        | {"model": {...}} | {"planckian_K": 3000} | {"daylight_K": 6500},
//                          (any of them, optionally: "scale_to_flux_lm": 609.24 | "scale_to_radiant_W": 4.1)
//             "power_W": 15.2, "voltage_V": 220, "current_A": 0.1166}],
//  "article": {"citation": "...",
//              "declared":   [{"lamp", "power_W", "flux_lm", "Ra", "cct_K", "life_h", "base"}],
//              "electrical": [{"lamp", "power_W", "current_A", "voltage_V"}],
//              "lighting":   [{"lamp", "flux_lm", "efficacy_lm_per_W", "power_factor", "Ra",
//                              "dominant_wavelength_nm", "cct_K"}]}}
// Article numbers are strings holding the printed digits ("15.27", "220"): the number
// of printed decimals defines the rounding interval used by the checks.
#pragma once

#include "io/json.h"
#include "lamps/analysis.h"
#include "lamps/import.h"
#include "lamps/model.h"

#include <optional>
#include <string>
#include <vector>

namespace verstak::lamps {

struct LampSource
{
    enum class Kind
    {
        Cie,       ///< "A", "D65", "E", "F1"…"F12"
        File,      ///< imported spectrum file (path relative to the study file)
        Model,     ///< mercury lines + phosphor bands
        Planckian, ///< Planckian radiator at temperatureK
        Daylight,  ///< CIE daylight at temperatureK
    };
    Kind kind = Kind::Cie;
    std::string cie;
    std::string file;              ///< as written in the study
    std::string resolvedFile;      ///< resolved against the study's folder
    ImportOptions import;
    LampModel model;
    double temperatureK = 0.0;
    /// Scale the spectrum to W/nm by a measured luminous or radiant flux (at most one).
    std::optional<double> scaleToFluxLm;
    std::optional<double> scaleToRadiantW;
};

struct LampEntry
{
    std::string name;
    LampSource source;
    Electrical electrical;
};

/// A number as printed: its text, value and number of decimals. The printed value stands
/// for the interval value ± ½·10^(−decimals) (what rounding could have produced).
struct PrintedNumber
{
    std::string text;
    double value = 0.0;
    int decimals = 0;
    double halfUnit() const;
    double lower() const { return value - halfUnit(); }
    double upper() const { return value + halfUnit(); }
};

struct DeclaredRow
{
    std::string lamp;
    std::optional<PrintedNumber> powerW, fluxLm, cctK, lifeH;
    std::string ra;                ///< as printed, e.g. "70…80"
    std::string base;
};

struct ElectricalRow
{
    std::string lamp;
    PrintedNumber powerW, currentA, voltageV;
};

struct LightingRow
{
    std::string lamp;
    std::optional<PrintedNumber> fluxLm, efficacyLmPerW, powerFactor, ra, dominantNm, cctK;
};

struct ArticleTables
{
    std::string citation;
    std::vector<DeclaredRow> declared;
    std::vector<ElectricalRow> electrical;
    std::vector<LightingRow> lighting;
};

struct Study
{
    std::string name;
    std::string description;
    WhitePoint white = WhitePoint::E;
    bool renderColours = true;
    std::vector<LampEntry> lamps;
    std::optional<ArticleTables> article;
};

/// Validate and read a study; every InputError names the field ("lamps[1].spectrum.cie:
/// unknown illuminant 'F13' …", "article.electrical[0].power_W: expected a printed number
/// …"), prefixed by `source` (whose folder resolves relative spectrum files).
Study parseStudy(const Json& study, const std::string& source);

/// The spectrum of a lamp entry, named after the entry.
Spectrum loadSpectrum(const LampEntry& lamp);

/// One derived quantity of the article recomputed from the printed inputs.
struct DerivedCheck
{
    std::string lamp;
    std::string quantity;          ///< "efficacy_lm_per_W" or "power_factor"
    std::string formula;           ///< "flux / P = 299.8 / 21.19"
    PrintedNumber printed;
    double recomputed = 0.0;       ///< from the printed inputs as they stand
    double allowedLower = 0.0;     ///< the range the inputs' rounding allows
    double allowedUpper = 0.0;
    bool flagged = false;          ///< the printed interval and the allowed range do not meet
    std::string verdict;
};

/// Recompute efficacy = flux / P (Table 3 flux, Table 2 P) and cos φ = P / (U·I)
/// (Table 2) for every lamp that has them, by interval arithmetic on ±½ unit of the last
/// printed digit, and flag a printed value whose own rounding interval does not meet the
/// range its inputs allow.
std::vector<DerivedCheck> checkArticle(const ArticleTables& tables);

} // namespace verstak::lamps
