// Running a cluster study: for every layout of the study, the launch-schedule search
// (best and worst order, histogram of lot times), the lower bound, and the Gantt events
// of the best and the worst order; and the layout search. Both become a RunOutput.
#pragma once

#include "cluster/layoutsearch.h"
#include "cluster/search.h"
#include "cluster/study.h"
#include "common/domain.h"
#include "common/output.h"
#include "common/progress.h"

#include <vector>

namespace verstak::cluster {

struct LayoutResult
{
    LowerBound bound;
    OrderSearchResult orders;
    SimulationResult bestRun;   ///< with events
    SimulationResult worstRun;  ///< with events
};

struct Result
{
    std::vector<LayoutResult> layouts; ///< per Study::layouts
};

/// Search the launch orders of every layout. threads ≤ 0: the study's setting.
Result runStudy(const Study& study, Progress& progress, int threads = -1);

/// Title, parameters (every modelling constant), result.json (resources: the Gantt rows —
/// modules, links, robot arms; per layout: min_lot_time,
/// max_lot_time, best_order, worst_order, lower_bound, histogram, gantt), figures
/// (lot-time histogram as step lines, lot time per layout), tables (Table 2-like summary,
/// utilisation per resource for the best and worst order of each layout).
RunOutput makeRunOutput(const Study& study, const Result& result);

/// The layout search as a RunOutput (best layout, its lot time and order, the proof or
/// the remaining gap, the counts).
RunOutput makeLayoutSearchOutput(const Study& study, const LayoutSearchResult& search);

/// Study parameters for reports: every modelling constant of the tool, lot and search.
std::vector<std::pair<std::string, std::string>> studyParameters(const Study& study);

/// The "cluster" entry of the domain registry: commands "run", "simulate", "search-layout".
Domain domain();

} // namespace verstak::cluster
