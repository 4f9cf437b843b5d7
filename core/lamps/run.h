// The "lamps" domain: "analyze" one measured spectrum file, "run" a comparison study.
#pragma once

#include "common/domain.h"
#include "common/output.h"
#include "common/progress.h"
#include "lamps/analysis.h"
#include "lamps/study.h"

namespace verstak::lamps {

/// RunOutput of "lamps analyze": result.json (analysisJson), figures spectrum,
/// cri_bars, chromaticity, tm30_cvg and tables summary, r_values, tm30_bins,
/// test_colours, spectrum_data.
RunOutput makeAnalyzeOutput(const LampAnalysis& analysis, const std::string& input);

/// Analyse every lamp of the study (progress split evenly) and re-check its article
/// tables.
struct StudyResult
{
    std::vector<LampAnalysis> lamps;
    std::vector<DerivedCheck> checks;
};
StudyResult runStudy(const Study& study, Progress& progress);
RunOutput makeRunOutput(const Study& study, const StudyResult& result);

/// "--power 21.19" etc. read into Electrical; InputError("--power", …) when not a
/// number in its range (kPowerRangeW …).
Electrical electricalFromOptions(const std::map<std::string, std::string>& options);
/// "--column N", "--wavelength-unit nm|um", "--unit relative|W/nm".
ImportOptions importOptionsFromOptions(const std::map<std::string, std::string>& options);
/// The spectrum scaled by "--flux LM" or "--radiant-flux W" (unchanged without either).
Spectrum scaledByOptions(const Spectrum& spectrum, const std::map<std::string, std::string>& options);

/// The "lamps" entry of the domain registry.
Domain domain();

} // namespace verstak::lamps
