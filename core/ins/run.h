// The "ins" domain: run a study (simulate, estimate, measure) and present it as a
// RunOutput — result.json, the figures (errors with estimates, ±3σ, innovations, NEES,
// model switches, the track) and the article's comparison table regenerated.
#pragma once

#include "common/domain.h"
#include "ins/study.h"

namespace verstak::ins {

RunOutput makeRunOutput(const Study& study, const Json& result);
/// Whole study in one process (equal to runPart over all parts merged).
Json runStudy(const Study& study, Progress& progress);

Domain domain();

} // namespace verstak::ins
