// `verstak-cli cluster simulate`: exactly the launch orders one names, on one layout —
// for what-if studies and for checking the program from outside.
//
// An order is written as wafer type ids in launch order: "222112111211221" when every
// type id is one character, else separated by spaces, commas or dashes ("1 2 2 1").
// It must hold the study's lot (as many wafers of each type as recipes[].count).
#pragma once

#include "cluster/simulation.h"
#include "common/output.h"
#include "common/progress.h"

#include <string>
#include <vector>

namespace verstak::cluster {

/// Parse one order; `where` names its source in errors ("--order", "orders.txt:3").
LaunchOrder parseOrder(const Study& study, const std::string& text, const std::string& where);

/// One order of a file of orders: its line number and the order.
struct NumberedOrder
{
    int line = 0;
    LaunchOrder order;
};
/// One order per line; blank lines and lines starting with '#' are skipped.
std::vector<NumberedOrder> parseOrderList(const Study& study, const std::string& text, const std::string& path);

/// The layout named by the simulate command: `layout` (1-based index into the study's
/// layouts) or `searchIndex` (a layout-search index, layoutAt()); exactly one is given.
Layout simulatedLayout(const Study& study, const std::string& layout, const std::string& searchIndex);

/// One order in full: lot time, per-wafer times, utilisation, the Gantt events and a
/// timing chart of every resource.
RunOutput makeOrderOutput(const Study& study, const Layout& layout, const LaunchOrder& order);
/// Many orders: one result line per order (table "lots", lots.csv) with its lot time.
RunOutput makeOrderListOutput(const Study& study, const Layout& layout, const std::vector<NumberedOrder>& orders,
                              const std::string& path, Progress& progress);

} // namespace verstak::cluster
