// Pieces of the cluster domain's result JSON, tables and report text shared by its
// commands (run, simulate, search-layout).
#pragma once

#include "cluster/simulation.h"
#include "io/json.h"

#include <map>
#include <string>
#include <vector>

namespace verstak::cluster {

std::string portText(const Study& study, const PortRef& ref);
Json portJson(const Study& study, const PortRef& ref);
/// Wafer type ids of an order, as a list / as "1 1 2 …".
Json orderJson(const Study& study, const LaunchOrder& order);
std::string orderText(const Study& study, const LaunchOrder& order);
/// Route with the ring of every module, e.g. "1(C1)-2(C1)-7(C2)".
std::string routeWithRings(const Study& study, const Layout& layout, const Recipe& recipe);
Json assignmentJson(const Study& study, const Layout& layout);
Json ganttJson(const std::vector<GanttEvent>& events);
/// Resource rows in a fixed order: modules, links, robot arms (as the Gantt shows them).
std::vector<std::string> resourceNames(const Study& study);

struct Usage
{
    double busy = 0.0;    ///< process (modules, links) or move (arms) time
    double waiting = 0.0; ///< blocked in a station / held on an arm
};
std::map<std::string, Usage> usageOf(const std::vector<GanttEvent>& events);
/// 100·part/whole with 4 digits ("0" when whole is 0).
std::string percent(double part, double whole);
Json timeBaseJson(const TimeBase& base);
/// 100·(time − bound)/bound.
double gapPercent(double time, double bound);

} // namespace verstak::cluster
