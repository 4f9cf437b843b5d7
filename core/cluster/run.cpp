#include "cluster/run.h"

#include "cluster/parallel.h"
#include "cluster/report.h"

#include "common/error.h"
#include "common/limits.h"
#include "common/text.h"
#include "common/threads.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>

namespace verstak::cluster {

std::vector<std::pair<std::string, std::string>> studyParameters(const Study& study)
{
    std::vector<std::pair<std::string, std::string>> p = {{"Study", study.name}};
    if (!study.description.empty())
        p.emplace_back("Description", study.description);
    for (const auto& c : study.clusters)
        p.emplace_back("Cluster " + c.id,
                       std::to_string(c.ports) + " equally spaced ports; robot: " + std::to_string(c.robot.arms) +
                           (c.robot.arms == 2 ? " arms (dual-arm swap)" : " arm") + ", ω = " +
                           formatNumber(c.robot.omega, 8) + " rad/s (" + formatNumber(c.robot.omega / std::numbers::pi, 6) +
                           "π), pick " + formatNumber(c.robot.pickTime) + " s, place " +
                           formatNumber(c.robot.placeTime) + " s, faces port " + std::to_string(c.robot.homePort) +
                           " at t = 0 and rests where its last action ended");
    for (const auto& l : study.links)
        p.emplace_back("Link " + l.id, portText(study, l.a) + " ↔ " + portText(study, l.b) +
                                           ", holds one wafer, dwell " + formatNumber(l.dwellTime) + " s");
    p.emplace_back("Load locks", "input " + portText(study, study.input) + " (whole lot, launch order), output " +
                                     portText(study, study.output) + " (unlimited)");
    p.emplace_back("Move model", "pick at port p: turn to p (angle/ω, shorter way) + pick; place at q: turn to q + "
                                 "place; transfer S→D = angle(S,D)/ω + pick + place once the robot faces S");
    for (const auto& r : study.recipes)
    {
        std::string ops;
        for (const auto& op : r.route)
            ops += (ops.empty() ? "" : ", ") + study.modules[static_cast<std::size_t>(op.module)] + ": " +
                   formatNumber(op.duration) + " s";
        p.emplace_back("Type " + r.type, std::to_string(r.count) + " wafers; route " + routeText(study, r) + " (" +
                                             ops + ")");
    }
    for (const auto& l : study.layouts)
    {
        std::string ports;
        for (std::size_t m = 0; m < study.modules.size(); ++m)
            ports += (ports.empty() ? "" : ", ") + study.modules[m] + "→" + portText(study, l.modulePorts[m]);
        p.emplace_back("Layout " + l.name, ports);
    }
    const TimeBase timeBase = studyTimeBase(study);
    p.emplace_back("Event time", "integer ticks of " + timeBase.tickText() +
                                     (timeBase.exact() ? ": every time of the study is a whole number of ticks, so "
                                                         "events at the same instant are equal"
                                                       : ""));
    for (const auto& note : timeBase.notes())
        p.emplace_back("Rounded time", note);
    p.emplace_back("Dispatching rule", dispatchRuleId(study.simulation.dispatch) +
                                           "; rank: swap picks, then picks into free stations, then swap set-ups; "
                                           "equally near placements: the wafer launched first");
    p.emplace_back("Simulation step bound", std::to_string(study.simulation.maxEvents));
    const auto& s = study.scheduleSearch;
    p.emplace_back("Schedule search",
                   orderMethodId(s.method) + " up to " + std::to_string(s.exhaustiveLimit) + " orders, else " +
                       std::to_string(s.restarts) + " random restarts × " + std::to_string(s.localSearchEvaluations) +
                       " pair-swap evaluations (seed " + std::to_string(s.seed) + "); threads " +
                       (s.threads == 0 ? std::string("all") : std::to_string(s.threads)) + "; histogram " +
                       std::to_string(s.histogramBins) + " bins");
    std::string movable;
    for (const int m : study.layoutSearch.movableModules)
        movable += (movable.empty() ? "" : ", ") + study.modules[static_cast<std::size_t>(m)];
    p.emplace_back("Layout search", "permutations of modules {" + movable + "} over their ports in layout '" +
                                        study.layouts[static_cast<std::size_t>(study.layoutSearch.baseLayout)].name +
                                        "'");
    return p;
}

Result runStudy(const Study& study, Progress& progress, int threads)
{
    Result result;
    result.layouts.resize(study.layouts.size());
    const double layouts = static_cast<double>(study.layouts.size());
    const TimeBase timeBase = studyTimeBase(study);
    auto finish = [&](std::size_t i, const Tool& tool) {
        LayoutResult& layout = result.layouts[i];
        layout.bound = lowerBound(tool);
        layout.bestRun = simulate(tool, layout.orders.best, true);
        layout.worstRun = simulate(tool, layout.orders.worst, true);
    };
    if (study.scheduleSearch.method == OrderMethod::Exhaustive)
    {
        // The reference: one layout after another, its orders over the threads.
        for (std::size_t i = 0; i < study.layouts.size(); ++i)
        {
            progress.report(static_cast<double>(i) / layouts, "cluster: layout " + study.layouts[i].name);
            const Tool tool(study, study.layouts[i], timeBase);
            Progress share([&](double fraction, const std::string& message) {
                progress.report((static_cast<double>(i) + fraction) / layouts, message);
            });
            try
            {
                result.layouts[i].orders = searchOrders(tool, share, threads);
            }
            catch (const Cancelled&)
            {
                progress.checkCancelled();
                throw;
            }
            finish(i, tool);
        }
    }
    else
    {
        // A prefix tree is walked by one thread: the layouts go over the threads.
        parallelFor(study.layouts.size(), searchThreads(study, threads), progress, 0.0, 1.0,
                    "cluster: launch orders of every layout",
                    [&](std::size_t i) {
                        const Tool tool(study, study.layouts[i], timeBase);
                        Progress inner = cancellationOf(progress);
                        result.layouts[i].orders = searchOrders(tool, inner, 1);
                        finish(i, tool);
                    },
                    1);
    }
    progress.report(1.0, "cluster: done");
    return result;
}

RunOutput makeRunOutput(const Study& study, const Result& result)
{
    RunOutput output;
    output.title = "Cluster — " + study.name;
    output.parameters = studyParameters(study);

    Json layouts = Json::array();
    Figure histogram{"lot_time_histogram", "Lot times over launch orders (step outline of the histogram)",
                     "lot time, s", "launch orders", {}, false, false};
    Figure perLayout{"lot_time_per_layout", "Lot time per layout (markers: min, max, lower bound)", "layout",
                     "lot time, s", {}, false, false};
    Series minSeries{"min lot time", {}, {}, "#2ca02c", false, true};
    Series maxSeries{"max lot time", {}, {}, "#d62728", false, true};
    Series boundSeries{"lower bound", {}, {}, "#7f7f7f", false, true};
    Table summary{"summary",
                  "Lot times per layout (cf. the article's Table 2)",
                  // Routes last: they are long, and the lot times are what one reads first.
                  {"layout", "min lot time, s", "max lot time, s", "lower bound, s", "gap of min to bound, %",
                   "bottleneck of the bound", "orders", "best order", "worst order", "routes (module(ring))"},
                  {},
                  true};
    std::vector<Table> utilisation;

    for (std::size_t i = 0; i < study.layouts.size(); ++i)
    {
        const Layout& layout = study.layouts[i];
        const LayoutResult& r = result.layouts[i];
        const OrderSearchResult& o = r.orders;
        Json routes = Json::object();
        std::string routesText;
        for (const auto& recipe : study.recipes)
        {
            routes[recipe.type] = routeText(study, recipe);
            routesText += (routesText.empty() ? "" : "; ") + recipe.type + ": " + routeWithRings(study, layout, recipe);
        }
        layouts.push_back({
            {"name", layout.name},
            {"index", i},
            {"assignment", assignmentJson(study, layout)},
            {"routes", routes},
            {"min_lot_time", o.bestTime},
            {"max_lot_time", o.worstTime},
            {"best_order", orderJson(study, o.best)},
            {"worst_order", orderJson(study, o.worst)},
            {"lower_bound", r.bound.value},
            {"lower_bound_resource", r.bound.bottleneck},
            {"gap_to_bound", o.bestTime - r.bound.value},
            {"min_lot_time_ticks", o.bestTicks},
            {"max_lot_time_ticks", o.worstTicks},
            {"lower_bound_ticks", r.bound.ticks},
            {"search", o.method},
            {"orders_total", o.ordersTotal},
            {"orders_evaluated", o.evaluated},
            {"orders_pruned", o.ordersPruned},
            {"prefixes_simulated", o.nodes},
            {"prefixes_pruned", o.prunedNodes},
            {"events_simulated", o.steps},
            {"deadlocked_orders", o.deadlocked},
            {"histogram", {{"edges", o.histogram.edges}, {"counts", o.histogram.counts}}},
            {"gantt", {{"best", ganttJson(r.bestRun.events)}, {"worst", ganttJson(r.worstRun.events)}}},
        });

        // Step outline through the bin edges: (e0,0) (e0,c0) (e1,c0) (e1,c1) … (eB,0).
        Series steps;
        steps.name = layout.name;
        const auto& h = o.histogram;
        for (std::size_t b = 0; b < h.counts.size(); ++b)
        {
            const double previous = b == 0 ? 0.0 : static_cast<double>(h.counts[b - 1]);
            steps.x.insert(steps.x.end(), {h.edges[b], h.edges[b]});
            steps.y.insert(steps.y.end(), {previous, static_cast<double>(h.counts[b])});
        }
        if (!h.counts.empty())
        {
            steps.x.insert(steps.x.end(), {h.edges.back(), h.edges.back()});
            steps.y.insert(steps.y.end(), {static_cast<double>(h.counts.back()), 0.0});
        }
        histogram.series.push_back(std::move(steps));

        const double x = static_cast<double>(i + 1);
        minSeries.x.push_back(x);
        minSeries.y.push_back(o.bestTime);
        maxSeries.x.push_back(x);
        maxSeries.y.push_back(o.worstTime);
        boundSeries.x.push_back(x);
        boundSeries.y.push_back(r.bound.value);

        summary.rows.push_back({layout.name, formatNumber(o.bestTime, 8), formatNumber(o.worstTime, 8),
                                formatNumber(r.bound.value, 8),
                                formatNumber(gapPercent(o.bestTime, r.bound.value), 4), r.bound.bottleneck,
                                std::to_string(o.evaluated) +
                                    (!o.exhaustive              ? " (local search)"
                                     : o.ordersPruned > 0 ? " + " + std::to_string(o.ordersPruned) + " cut by the bound"
                                                        : " (all)") +
                                    (o.deadlocked ? ", " + std::to_string(o.deadlocked) + " deadlocked" : ""),
                                orderText(study, o.best), orderText(study, o.worst), routesText});

        Table usage{"utilisation_" + std::to_string(i + 1),
                    "Utilisation per resource, layout " + layout.name,
                    {"resource", "best: busy %", "best: blocked/held %", "worst: busy %", "worst: blocked/held %"},
                    {},
                    true};
        const auto best = usageOf(r.bestRun.events);
        const auto worst = usageOf(r.worstRun.events);
        for (const auto& name : resourceNames(study))
        {
            const auto b = best.count(name) ? best.at(name) : Usage{};
            const auto w = worst.count(name) ? worst.at(name) : Usage{};
            usage.rows.push_back({name, percent(b.busy, r.bestRun.lotTime), percent(b.waiting, r.bestRun.lotTime),
                                  percent(w.busy, r.worstRun.lotTime), percent(w.waiting, r.worstRun.lotTime)});
        }
        utilisation.push_back(std::move(usage));
    }
    perLayout.series = {minSeries, maxSeries, boundSeries};
    // Branch and bound finds the best and the worst order only: no histogram then.
    const bool anyHistogram = std::any_of(histogram.series.begin(), histogram.series.end(),
                                          [](const Series& steps) { return !steps.x.empty(); });
    output.figures = anyHistogram ? std::vector<Figure>{histogram, perLayout} : std::vector<Figure>{perLayout};
    output.tables.push_back(std::move(summary));
    for (auto& t : utilisation)
        output.tables.push_back(std::move(t));

    Json parameters = Json::object();
    for (const auto& [key, value] : output.parameters)
        parameters[key] = value;
    output.result = {{"domain", "cluster"},
                     {"study", study.name},
                     {"dispatch", dispatchRuleId(study.simulation.dispatch)},
                     {"time_base", timeBaseJson(studyTimeBase(study))},
                     {"parameters", parameters},
                     {"resources", resourceNames(study)}, // the Gantt rows, in display order
                     {"layouts", layouts}};
    return output;
}

RunOutput makeLayoutSearchOutput(const Study& study, const LayoutSearchResult& search)
{
    RunOutput output;
    output.title = "Cluster layout search — " + study.name;
    output.parameters = studyParameters(study);
    output.parameters.emplace_back("Searched layout indices", "[" + std::to_string(search.first) + ", " +
                                                                  std::to_string(search.end) + ") of " +
                                                                  std::to_string(search.total));
    output.parameters.emplace_back("Symmetries", search.symmetry);
    const TimeBase timeBase = studyTimeBase(study);
    auto seconds = [&](Ticks t) { return timeBase.seconds(t); };
    const LayoutPart& t = search.totals;
    const LayoutHeuristic& h = search.heuristic;

    Json records = Json::array();
    Figure figure{"layout_search", "Layout search: lower bound per layout index, lot times that beat the incumbent",
                  "layout index", "time, s", {}, false, false};
    Series bounds{"lower bound", {}, {}, "#7f7f7f", false, true};
    Series times{"new incumbent (lot time)", {}, {}, "#1f77b4", false, true};
    Table table{"layouts", "Layouts of the search", {"index", "status", "lower bound, s", "lot time, s"}, {}, false};
    for (const auto& r : search.records)
    {
        Json item = {{"index", r.index}, {"status", layoutStatusId(r.status)}};
        if (r.status != LayoutRecord::Status::Symmetric)
        {
            item["lower_bound"] = seconds(r.bound);
            bounds.x.push_back(static_cast<double>(r.index));
            bounds.y.push_back(seconds(r.bound));
        }
        if (r.status == LayoutRecord::Status::Improved)
        {
            item["min_lot_time"] = seconds(r.ticks);
            times.x.push_back(static_cast<double>(r.index));
            times.y.push_back(seconds(r.ticks));
        }
        table.rows.push_back({std::to_string(r.index), layoutStatusId(r.status),
                              r.status == LayoutRecord::Status::Symmetric ? "" : formatNumber(seconds(r.bound), 8),
                              r.status == LayoutRecord::Status::Improved ? formatNumber(seconds(r.ticks), 8) : ""});
        records.push_back(std::move(item));
    }
    figure.series = {bounds, times};

    const std::uint64_t covered = search.end - search.first;
    Json result = {{"domain", "cluster"},
                   {"study", study.name},
                   {"range", {search.first, search.end}},
                   {"layouts_total", search.total},
                   {"complete", search.complete},
                   {"symmetry", {{"group_order", search.symmetryOrder}, {"description", search.symmetry}}},
                   {"heuristic",
                    {{"base_lot_time", h.base.found ? Json(seconds(h.base.ticks)) : Json()},
                     {"lot_time", h.best.found ? Json(seconds(h.best.ticks)) : Json()},
                     {"index", h.best.index},
                     {"layouts_searched", h.layoutsSearched},
                     {"improvements", h.path},
                     {"events_simulated", h.steps}}},
                   {"symmetric", t.symmetric},
                   {"cut_by_bound", t.cutByBound},
                   {"searched", t.searched},
                   {"improved", t.improved},
                   {"deadlocked", t.deadlocked},
                   {"evaluated", t.searched},
                   {"pruned", t.cutByBound},
                   {"orders_simulated", t.orders},
                   {"orders_cut", t.ordersPruned},
                   {"prefixes_simulated", t.prefixes},
                   {"prefixes_cut", t.prunedPrefixes},
                   {"events_simulated", t.steps},
                   {"min_lower_bound", seconds(search.minBound)},
                   {"layout_free_bound", seconds(search.layoutFreeBound)},
                   {"found", search.best.found},
                   {"layouts", records}};
    Table best{"best_layout", "Best layout found", {"field", "value"}, {}, true};
    if (search.best.found)
    {
        const Layout layout = layoutAt(study, search.best.index);
        const double time = seconds(search.best.ticks), bound = seconds(search.bestBound);
        result["best_layout"] = {{"index", search.best.index},
                                 {"name", layout.name},
                                 {"assignment", assignmentJson(study, layout)}};
        result["best_lot_time"] = time;
        result["best_lot_time_ticks"] = search.best.ticks;
        result["best_order"] = orderJson(study, search.best.order);
        result["lower_bound"] = bound;
        result["gap_to_bound"] = time - bound;
        // Proof: every layout of the range is symmetric to a searched one, cut by its
        // bound or searched to the end; outside the range only the layout-free bound holds.
        const double rest = seconds(search.layoutFreeBound);
        result["proof"] = search.complete
                              ? "optimal over all " + std::to_string(search.total) + " layouts"
                              : "best of the layouts " + std::to_string(search.first) + ".." +
                                    std::to_string(search.end - 1) + "; the others are bounded by " +
                                    formatNumber(rest, 8) + " s only";
        if (!search.complete)
            result["remaining_gap"] = time - rest;
        best.rows = {
            {"layout", layout.name},
            {"lot time, s", formatNumber(time, 10)},
            {"best order", orderText(study, search.best.order)},
            {"proof", result["proof"].get<std::string>()},
            {"its lower bound, s", formatNumber(bound, 8) + " (gap " + formatNumber(gapPercent(time, bound), 4) + " %)"},
            {"incumbent of the local search, s",
             (h.best.found ? formatNumber(seconds(h.best.ticks), 10) : std::string("none")) + " (base layout " +
                 (h.base.found ? formatNumber(seconds(h.base.ticks), 10) : std::string("deadlocks")) + ", " +
                 std::to_string(h.layoutsSearched) + " layouts searched, " + std::to_string(h.path.size()) +
                 " improvements)"},
            {"layouts: symmetric / cut by bound / searched / improved / deadlocked",
             std::to_string(t.symmetric) + " / " + std::to_string(t.cutByBound) + " / " + std::to_string(t.searched) +
                 " / " + std::to_string(t.improved) + " / " + std::to_string(t.deadlocked) + " of " +
                 std::to_string(covered)},
            {"launch orders simulated / cut", std::to_string(t.orders) + " / " + std::to_string(t.ordersPruned)},
            {"simulation events", std::to_string(t.steps + h.steps)},
            {"least bound over the searched layouts, s", formatNumber(seconds(search.minBound), 8)},
            {"bound for every layout (no turns, no links), s", formatNumber(rest, 8)}};
    }
    else
        best.rows = {{"layout", "none of the searched layouts can finish the lot"}};
    output.result = std::move(result);
    output.figures = {figure};
    output.tables = {best, table};
    if (search.records.empty())
    {
        output.figures.clear();
        output.tables = {best};
    }
    return output;
}

} // namespace verstak::cluster
