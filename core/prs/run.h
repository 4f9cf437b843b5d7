// Running a PRS study: the nominal analysis (contact points, load distribution, force–
// displacement, backlash, stiffness) and the Monte Carlo over the tolerances, as a
// RunOutput (result.json documented in the README, figures, tables, the 3D scene).
#pragma once

#include "common/domain.h"
#include "common/output.h"
#include "prs/analysis.h"
#include "prs/montecarlo.h"

#include <vector>

namespace verstak::prs {

RunOutput makeRunOutput(const Analysis& analysis, const std::vector<SampleResult>& samples);

/// Figures and tables (figures.cpp).
std::vector<Figure> makeFigures(const Analysis& analysis, const std::vector<Distribution>& distributions);
std::vector<Table> makeTables(const Analysis& analysis, const std::vector<SampleResult>& samples,
                              const std::vector<Distribution>& distributions);
std::vector<std::pair<std::string, std::string>> studyParameters(const Study& study);
/// The axial-section view: the profiles of screw, roller 1 and nut in the plane of the
/// axes with the contact points (equal aspect).
Figure axialSectionFigure(const Analysis& analysis);

/// The "prs" entry of the domain registry: command "run" (splits over MPI processes).
Domain domain();

} // namespace verstak::prs
