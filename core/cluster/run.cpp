#include "cluster/run.h"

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

namespace {

std::string portText(const Study& study, const PortRef& ref)
{
    return study.clusters[static_cast<std::size_t>(ref.cluster)].id + ":" + std::to_string(ref.port);
}

Json portJson(const Study& study, const PortRef& ref)
{
    return {{"cluster", study.clusters[static_cast<std::size_t>(ref.cluster)].id}, {"port", ref.port}};
}

Json orderJson(const Study& study, const LaunchOrder& order)
{
    Json list = Json::array();
    for (const int r : order)
        list.push_back(study.recipes[static_cast<std::size_t>(r)].type);
    return list;
}

std::string orderText(const Study& study, const LaunchOrder& order)
{
    std::string text;
    for (const int r : order)
        text += (text.empty() ? "" : " ") + study.recipes[static_cast<std::size_t>(r)].type;
    return text;
}

/// Route with the ring of every module, e.g. "1(C1)-2(C1)-7(C2)", plus link crossings.
std::string routeWithRings(const Study& study, const Layout& layout, const Recipe& recipe)
{
    std::string text;
    for (const auto& op : recipe.route)
        text += (text.empty() ? "" : "-") + study.modules[static_cast<std::size_t>(op.module)] + "(" +
                study.clusters[static_cast<std::size_t>(layout.modulePorts[static_cast<std::size_t>(op.module)].cluster)].id +
                ")";
    return text;
}

Json assignmentJson(const Study& study, const Layout& layout)
{
    Json assignment = Json::object();
    for (std::size_t m = 0; m < study.modules.size(); ++m)
        assignment[study.modules[m]] = portJson(study, layout.modulePorts[m]);
    return assignment;
}

Json ganttJson(const std::vector<GanttEvent>& events)
{
    Json list = Json::array();
    for (const auto& e : events)
    {
        Json item = {{"resource", e.resource}, {"wafer", e.wafer}, {"type", e.type}, {"kind", e.kind},
                     {"action", e.action},     {"start", e.start}, {"end", e.end}};
        if (e.port >= 0)
            item["port"] = e.port;
        list.push_back(std::move(item));
    }
    return list;
}

/// Resource rows in a fixed order: modules, links, robot arms (as the Gantt shows them).
std::vector<std::string> resourceNames(const Study& study)
{
    std::vector<std::string> names;
    for (const auto& m : study.modules)
        names.push_back("module " + m);
    for (const auto& l : study.links)
        names.push_back("link " + l.id);
    for (const auto& c : study.clusters)
        for (int a = 0; a < c.robot.arms; ++a)
            names.push_back("robot " + c.id + " arm " + (a == 0 ? "A" : "B"));
    return names;
}

struct Usage
{
    double busy = 0.0;    ///< process (modules, links) or move (arms) time
    double waiting = 0.0; ///< blocked in a station / held on an arm
};

std::map<std::string, Usage> usageOf(const std::vector<GanttEvent>& events)
{
    std::map<std::string, Usage> usage;
    for (const auto& e : events)
        (e.kind == "wait" ? usage[e.resource].waiting : usage[e.resource].busy) += e.end - e.start;
    return usage;
}

std::string percent(double part, double whole)
{
    return whole > 0.0 ? formatNumber(100.0 * part / whole, 4) : "0";
}

double gapPercent(double time, double bound)
{
    return bound > 0.0 ? 100.0 * (time - bound) / bound : 0.0;
}

} // namespace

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
    p.emplace_back("Dispatching rule", dispatchRuleId(study.simulation.dispatch));
    p.emplace_back("Simulation step bound", std::to_string(study.simulation.maxEvents));
    const auto& s = study.scheduleSearch;
    p.emplace_back("Schedule search",
                   "exhaustive up to " + std::to_string(s.exhaustiveLimit) + " orders, else " +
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
    const double layouts = static_cast<double>(study.layouts.size());
    for (std::size_t i = 0; i < study.layouts.size(); ++i)
    {
        progress.report(static_cast<double>(i) / layouts, "cluster: layout " + study.layouts[i].name);
        const Tool tool(study, study.layouts[i]);
        LayoutResult layout;
        layout.bound = lowerBound(tool);
        // Map this layout's search into its share of the progress bar.
        Progress share([&](double fraction, const std::string& message) {
            progress.report((static_cast<double>(i) + fraction) / layouts, message);
        });
        try
        {
            layout.orders = searchOrders(tool, share, threads);
        }
        catch (const Cancelled&)
        {
            progress.checkCancelled();
            throw;
        }
        layout.bestRun = simulate(tool, layout.orders.best, true);
        layout.worstRun = simulate(tool, layout.orders.worst, true);
        result.layouts.push_back(std::move(layout));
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
            {"search", o.exhaustive ? "exhaustive" : "random-restart local search"},
            {"orders_total", o.ordersTotal},
            {"orders_evaluated", o.evaluated},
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
                                std::to_string(o.evaluated) + (o.exhaustive ? " (all)" : " (local search)") +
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
    output.figures = {histogram, perLayout};
    output.tables.push_back(std::move(summary));
    for (auto& t : utilisation)
        output.tables.push_back(std::move(t));

    Json parameters = Json::object();
    for (const auto& [key, value] : output.parameters)
        parameters[key] = value;
    output.result = {{"domain", "cluster"},
                     {"study", study.name},
                     {"dispatch", dispatchRuleId(study.simulation.dispatch)},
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
    output.parameters.emplace_back("Searched layout indices",
                                   "[" + std::to_string(search.first) + ", " + std::to_string(search.end) + ") of " +
                                       std::to_string(layoutCount(study)));
    Json records = Json::array();
    Figure figure{"layout_search", "Layout search: lower bound and best lot time per layout index", "layout index",
                  "time, s", {}, false, false};
    Series bounds{"lower bound", {}, {}, "#7f7f7f", false, true};
    Series times{"best lot time (evaluated layouts)", {}, {}, "#1f77b4", false, true};
    Table table{"layouts", "Layouts of the search", {"index", "layout", "lower bound, s", "status", "best lot time, s"},
                {}, false};
    for (const auto& r : search.records)
    {
        const Layout layout = layoutAt(study, r.index);
        Json item = {{"index", r.index}, {"name", layout.name}, {"lower_bound", r.lowerBound},
                     {"status", !r.evaluated ? "pruned" : r.deadlocked ? "deadlock" : "evaluated"}};
        if (r.evaluated && !r.deadlocked)
        {
            item["min_lot_time"] = r.bestTime;
            times.x.push_back(static_cast<double>(r.index));
            times.y.push_back(r.bestTime);
        }
        bounds.x.push_back(static_cast<double>(r.index));
        bounds.y.push_back(r.lowerBound);
        table.rows.push_back({std::to_string(r.index), layout.name, formatNumber(r.lowerBound, 8),
                              item["status"].get<std::string>(),
                              r.evaluated && !r.deadlocked ? formatNumber(r.bestTime, 8) : ""});
        records.push_back(std::move(item));
    }
    figure.series = {bounds, times};
    Table best{"best_layout", "Best layout found", {"field", "value"}, {}, true};
    Json result = {{"domain", "cluster"},
                   {"study", study.name},
                   {"range", {search.first, search.end}},
                   {"layouts_total", layoutCount(study)},
                   {"evaluated", search.evaluated},
                   {"pruned", search.pruned},
                   {"deadlocked", search.deadlocked},
                   {"min_lower_bound", search.minLowerBound},
                   {"found", search.found},
                   {"pruning", "a layout is pruned when its lower bound exceeds the base layout's best lot time"},
                   {"layouts", records}};
    if (std::isfinite(search.pruneAbove))
        result["prune_above"] = search.pruneAbove;
    if (search.found)
    {
        result["best_layout"] = {{"index", search.bestIndex},
                                 {"name", search.bestLayout.name},
                                 {"assignment", assignmentJson(study, search.bestLayout)}};
        result["best_lot_time"] = search.bestTime;
        result["best_order"] = orderJson(study, search.bestOrder);
        result["lower_bound"] = search.bestLowerBound;
        result["gap_to_bound"] = search.bestTime - search.bestLowerBound;
        result["gap_to_min_bound"] = search.bestTime - search.minLowerBound;
        best.rows = {{"layout", search.bestLayout.name},
                     {"lot time, s", formatNumber(search.bestTime, 8)},
                     {"best order", orderText(study, search.bestOrder)},
                     {"its lower bound, s", formatNumber(search.bestLowerBound, 8)},
                     {"gap to its bound, %", formatNumber(gapPercent(search.bestTime, search.bestLowerBound), 4)},
                     {"min bound over the range, s", formatNumber(search.minLowerBound, 8)},
                     {"pruned above (base layout's lot time), s",
                      std::isfinite(search.pruneAbove) ? formatNumber(search.pruneAbove, 8) : "no pruning (base deadlocks)"},
                     {"layouts evaluated / pruned / deadlocked", std::to_string(search.evaluated) + " / " +
                                                                    std::to_string(search.pruned) + " / " +
                                                                    std::to_string(search.deadlocked)}};
    }
    else
        best.rows = {{"layout", "none of the searched layouts can finish the lot"}};
    output.result = std::move(result);
    output.figures = {figure};
    output.tables = {best, table};
    return output;
}

namespace {

std::uint64_t optionIndex(const CommandInput& in, const std::string& name, std::uint64_t fallback)
{
    const auto it = in.options.find(name);
    if (it == in.options.end())
        return fallback;
    try
    {
        std::size_t used = 0;
        const unsigned long long value = std::stoull(it->second, &used);
        if (used == it->second.size() && it->second.find('-') == std::string::npos)
            return value;
    }
    catch (const std::exception&)
    {
    }
    throw InputError("--" + name, "expected a non-negative integer, found '" + clipForMessage(it->second) + "'");
}

int optionThreads(const CommandInput& in)
{
    const std::uint64_t threads = optionIndex(in, "threads", 0);
    if (threads > static_cast<std::uint64_t>(kMaxThreads))
        throw InputError("--threads", "expected 0…" + std::to_string(kMaxThreads) + " (0 = all hardware threads), found " +
                                          std::to_string(threads));
    return static_cast<int>(threads);
}

/// Refuse a run of `layouts` layouts whose simulations would take too long or whose list
/// of launch orders would not fit in memory (before any of it starts).
void checkWorkOf(const Study& study, double layouts, const CommandInput& in)
{
    const std::vector<int> counts = lotCounts(study);
    const std::uint64_t distinct = countOrders(counts);
    const bool exhaustive = distinct <= static_cast<std::uint64_t>(study.scheduleSearch.exhaustiveLimit);
    const double orders = exhaustive ? static_cast<double>(distinct)
                                     : static_cast<double>(study.scheduleSearch.restarts) *
                                           static_cast<double>(study.scheduleSearch.localSearchEvaluations);
    double operations = 0.0, wafers = 0.0;
    for (std::size_t r = 0; r < study.recipes.size(); ++r)
    {
        wafers += counts[r];
        operations += static_cast<double>(counts[r]) * static_cast<double>(study.recipes[r].route.size() + 1);
    }
    const std::string field = exhaustive ? "schedule_search.exhaustive_limit" : "schedule_search.restarts";
    // A wafer move is a handful of events (pick, turn, place, process).
    checkWork(layouts * orders * operations, kStepLimit, field,
              "wafer moves simulated (" + formatNumber(layouts * orders, 3) + " lots)", in.allowLarge);
    if (exhaustive) // every order, its time and its state are kept until the best and worst are known
        checkWork(static_cast<double>(distinct) * (wafers * sizeof(int) + 64.0), kMemoryLimitBytes, field,
                  "bytes of memory", in.allowLarge);
}

/// The layout index range [first, end) that --first/--count select.
std::pair<std::uint64_t, std::uint64_t> searchRange(const Study& study, const CommandInput& in)
{
    const std::uint64_t total = layoutCount(study);
    const std::uint64_t first = optionIndex(in, "first", 0);
    const std::uint64_t count = optionIndex(in, "count", total);
    if (count == 0)
        throw InputError("--count", "expected at least 1 layout, found 0");
    if (first >= total)
        throw InputError("--first", std::to_string(first) + " is beyond the last layout index " +
                                        std::to_string(total - 1));
    return {first, count > total - first ? total : first + count};
}

/// A part of a layout search as JSON, for handing between processes; doubles survive the
/// round trip exactly (nlohmann writes the shortest text that reads back the same).
Json layoutSearchJson(const LayoutSearchResult& r)
{
    Json records = Json::array();
    for (const auto& record : r.records)
        records.push_back({record.index, record.lowerBound, record.evaluated, record.deadlocked, record.bestTime});
    Json part = {{"first", r.first},         {"end", r.end},
                 {"found", r.found},         {"best_index", r.bestIndex},
                 {"best_time", r.bestTime},  {"best_lower_bound", r.bestLowerBound},
                 {"best_order", r.bestOrder}, {"min_lower_bound", r.minLowerBound},
                 {"evaluated", r.evaluated}, {"pruned", r.pruned},
                 {"deadlocked", r.deadlocked}, {"records", records}};
    if (std::isfinite(r.pruneAbove))
        part["prune_above"] = r.pruneAbove;
    return part;
}

LayoutSearchResult layoutSearchFromJson(const Study& study, const Json& part)
{
    LayoutSearchResult r;
    r.first = part.at("first").get<std::uint64_t>();
    r.end = part.at("end").get<std::uint64_t>();
    r.found = part.at("found").get<bool>();
    r.bestIndex = part.at("best_index").get<std::uint64_t>();
    r.bestTime = part.at("best_time").get<double>();
    r.bestLowerBound = part.at("best_lower_bound").get<double>();
    r.bestOrder = part.at("best_order").get<LaunchOrder>();
    r.minLowerBound = part.at("min_lower_bound").get<double>();
    r.pruneAbove = part.contains("prune_above") ? part.at("prune_above").get<double>()
                                                : std::numeric_limits<double>::infinity();
    r.evaluated = part.at("evaluated").get<std::int64_t>();
    r.pruned = part.at("pruned").get<std::int64_t>();
    r.deadlocked = part.at("deadlocked").get<std::int64_t>();
    for (const auto& item : part.at("records"))
        r.records.push_back({item.at(0).get<std::uint64_t>(), item.at(1).get<double>(), item.at(2).get<bool>(),
                             item.at(3).get<bool>(), item.at(4).get<double>()});
    if (r.found)
        r.bestLayout = layoutAt(study, r.bestIndex);
    return r;
}

} // namespace

Domain domain()
{
    Command run;
    run.name = "run";
    run.usage = "STUDY.json [--threads N]";
    run.summary = "simulate every launch order of the lot (or a local search) for every layout of the study: "
                  "min/max lot time, best and worst order, histogram, lower bound, Gantt events";
    run.options = {"threads"};
    run.run = [](const CommandInput& in, Progress& progress) {
        const Study study = parseStudy(in.study, in.path);
        checkWorkOf(study, static_cast<double>(study.layouts.size()), in);
        return makeRunOutput(study, runStudy(study, progress, optionThreads(in)));
    };

    Command search;
    search.name = "search-layout";
    search.usage = "STUDY.json [--first I] [--count N] [--threads N]";
    search.summary = "branch and bound over permutations of layout_search.movable_modules: best layout, its lot "
                     "time and launch order, gap to the lower bound; --first/--count select an index range, and "
                     "under mpirun the range is split over the processes with the same result as one process";
    search.options = {"first", "count", "threads"};
    search.runPart = [](const CommandInput& in, int part, int parts, Progress& progress) {
        const Study study = parseStudy(in.study, in.path);
        const auto [first, end] = searchRange(study, in);
        checkWorkOf(study, static_cast<double>(end - first), in);
        // Contiguous shares of the range; part p gets [first + n·p/parts, first + n·(p+1)/parts).
        const std::uint64_t n = end - first;
        const auto share = [&](int p) { return first + n * static_cast<std::uint64_t>(p) / static_cast<std::uint64_t>(parts); };
        return layoutSearchJson(searchLayouts(study, share(part), share(part + 1), progress, optionThreads(in)));
    };
    search.mergeParts = [](const CommandInput& in, const std::vector<Json>& parts) {
        const Study study = parseStudy(in.study, in.path);
        std::vector<LayoutSearchResult> results;
        for (const auto& part : parts)
            results.push_back(layoutSearchFromJson(study, part));
        LayoutSearchResult merged = mergeLayoutSearches(results);
        // The whole requested range, also where the last parts are empty.
        const auto [first, end] = searchRange(study, in);
        merged.first = first;
        merged.end = end;
        return makeLayoutSearchOutput(study, merged);
    };
    search.run = [runPart = search.runPart, mergeParts = search.mergeParts](const CommandInput& in,
                                                                             Progress& progress) {
        return mergeParts(in, {runPart(in, 0, 1, progress)});
    };

    Domain cluster;
    cluster.id = "cluster";
    cluster.title = "Cluster — multicluster tool layout and launch schedule";
    cluster.commands = {run, search};
    cluster.validate = [](const Json& study, const std::string& source) { parseStudy(study, source); };
    return cluster;
}

} // namespace verstak::cluster
