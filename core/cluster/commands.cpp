// The cluster domain's commands: run (every layout's launch orders), simulate (named
// orders on one layout) and search-layout (over module-to-port assignments).
#include "cluster/parallel.h"
#include "cluster/run.h"
#include "cluster/simulate_order.h"

#include "common/error.h"
#include "common/limits.h"
#include "common/output.h"
#include "common/text.h"
#include "common/threads.h"
#include "io/files.h"

#include <limits>
#include <tuple>

namespace verstak::cluster {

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

/// A file of launch orders, whole; refused when it is not a regular file or beyond 64 MiB.
std::string readOrderFile(const std::string& path)
{
    return readInputFile(path, 64ull << 20, "file of launch orders");
}

int optionThreads(const CommandInput& in)
{
    const std::uint64_t threads = optionIndex(in, "threads", 0);
    if (threads > static_cast<std::uint64_t>(kMaxThreads))
        throw InputError("--threads", "expected 0…" + std::to_string(kMaxThreads) + " (0 = all hardware threads), found " +
                                          std::to_string(threads));
    return static_cast<int>(threads);
}

/// Refuse a run whose simulations would take too long or whose list of launch orders would
/// not fit in memory, before any of it starts (an upper bound: the prefix tree and the
/// bounds only cut it down).
void checkWorkOf(const Study& study, const CommandInput& in)
{
    const double layouts = static_cast<double>(study.layouts.size());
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

Json incumbentJson(const Incumbent& i)
{
    return {{"found", i.found}, {"ticks", i.ticks}, {"index", i.index}, {"order", i.order}};
}

Incumbent incumbentFrom(const Json& j)
{
    return {j.at("found").get<bool>(), j.at("ticks").get<Ticks>(), j.at("index").get<std::uint64_t>(),
            j.at("order").get<LaunchOrder>()};
}

/// The local search's result, handed to every part (Command::prepare).
Json heuristicJson(const LayoutHeuristic& h)
{
    return {{"base", incumbentJson(h.base)},
            {"best", incumbentJson(h.best)},
            {"layouts_searched", h.layoutsSearched},
            {"steps", h.steps},
            {"path", h.path}};
}

LayoutHeuristic heuristicFrom(const Json& j)
{
    LayoutHeuristic h;
    h.base = incumbentFrom(j.at("base"));
    h.best = incumbentFrom(j.at("best"));
    h.layoutsSearched = j.at("layouts_searched").get<std::int64_t>();
    h.steps = j.at("steps").get<std::int64_t>();
    h.path = j.at("path").get<std::vector<std::uint64_t>>();
    return h;
}

/// A part as JSON, for handing between processes and for checkpoints.
Json partJson(const LayoutPart& p)
{
    Json records = Json::array();
    for (const auto& r : p.records)
        records.push_back({r.index, static_cast<int>(r.status), r.bound, r.ticks});
    return {{"first", p.first},       {"end", p.end},
            {"symmetric", p.symmetric}, {"cut_by_bound", p.cutByBound},
            {"searched", p.searched}, {"deadlocked", p.deadlocked},
            {"improved", p.improved}, {"orders", p.orders},
            {"prefixes", p.prefixes}, {"pruned_prefixes", p.prunedPrefixes},
            {"steps", p.steps},       {"orders_pruned", p.ordersPruned},
            {"min_bound", p.minBound}, {"best", incumbentJson(p.best)},
            {"records", records}};
}

LayoutPart partFrom(const Json& j)
{
    LayoutPart p;
    p.first = j.at("first").get<std::uint64_t>();
    p.end = j.at("end").get<std::uint64_t>();
    p.symmetric = j.at("symmetric").get<std::int64_t>();
    p.cutByBound = j.at("cut_by_bound").get<std::int64_t>();
    p.searched = j.at("searched").get<std::int64_t>();
    p.deadlocked = j.at("deadlocked").get<std::int64_t>();
    p.improved = j.at("improved").get<std::int64_t>();
    p.orders = j.at("orders").get<std::int64_t>();
    p.prefixes = j.at("prefixes").get<std::int64_t>();
    p.prunedPrefixes = j.at("pruned_prefixes").get<std::int64_t>();
    p.steps = j.at("steps").get<std::int64_t>();
    p.ordersPruned = j.at("orders_pruned").get<std::uint64_t>();
    p.minBound = j.at("min_bound").get<Ticks>();
    p.best = incumbentFrom(j.at("best"));
    for (const auto& r : j.at("records"))
        p.records.push_back({r.at(0).get<std::uint64_t>(), static_cast<LayoutRecord::Status>(r.at(1).get<int>()),
                             r.at(2).get<Ticks>(), r.at(3).get<Ticks>()});
    return p;
}

/// Layouts per part: at most kMaxParts parts, so that parts are many enough to deal out
/// evenly and few enough for a small checkpoint.
constexpr std::uint64_t kMaxParts = 1000;
/// Per-layout records (table, figure) only for searches up to this many layouts.
constexpr std::uint64_t kMaxRecords = 50000;

struct PartPlan
{
    std::uint64_t first = 0, end = 0, size = 1;
    int parts = 1;
    std::pair<std::uint64_t, std::uint64_t> range(int part) const
    {
        const std::uint64_t from = first + size * static_cast<std::uint64_t>(part);
        return {std::min(from, end), std::min(from + size, end)};
    }
};

PartPlan partPlan(const Study& study, const CommandInput& in)
{
    PartPlan plan;
    std::tie(plan.first, plan.end) = searchRange(study, in);
    const std::uint64_t count = plan.end - plan.first;
    plan.size = std::max<std::uint64_t>(1, (count + kMaxParts - 1) / kMaxParts);
    plan.parts = static_cast<int>((count + plan.size - 1) / plan.size);
    return plan;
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
        checkWorkOf(study, in);
        return makeRunOutput(study, runStudy(study, progress, optionThreads(in)));
    };

    Command simulateOrders;
    simulateOrders.name = "simulate";
    simulateOrders.usage = "STUDY.json [--layout I | --layout-search-index K] (--order 2221121... | --orders FILE)";
    simulateOrders.summary = "simulate exactly the named launch order(s) on one layout (I: 1-based layout of the study, "
                             "K: a layout-search index): lot time, per-wafer times, utilisation, Gantt events and "
                             "timing chart; --orders FILE (one order per line) writes one result line per order "
                             "(lots.csv)";
    simulateOrders.options = {"layout", "layout-search-index", "order", "orders"};
    simulateOrders.run = [](const CommandInput& in, Progress& progress) {
        const Study study = parseStudy(in.study, in.path);
        auto option = [&](const char* name) {
            const auto it = in.options.find(name);
            return it == in.options.end() ? std::string() : it->second;
        };
        const Layout layout = simulatedLayout(study, option("layout"), option("layout-search-index"));
        const std::string order = option("order"), orders = option("orders");
        if (order.empty() == orders.empty())
            throw InputError("--order", "give one launch order (--order 2221121...) or a file of orders (--orders FILE)");
        if (!order.empty())
            return makeOrderOutput(study, layout, parseOrder(study, order, "--order"));
        return makeOrderListOutput(study, layout, parseOrderList(study, readOrderFile(orders), orders), orders,
                                   progress);
    };

    Command search;
    search.name = "search-layout";
    search.usage = "STUDY.json [--first I] [--count N] [--threads N]";
    search.summary = "best layout over the permutations of layout_search.movable_modules: an incumbent from a local "
                     "search over module swaps, then every layout (up to the tool's symmetries) cut by its lower "
                     "bound or by a branch and bound over its launch orders; the proof (or the remaining gap for a "
                     "partial range). --first/--count select an index range; under mpirun the parts are dealt out "
                     "on demand, with the same result as one process; --checkpoint FILE resumes a stopped search";
    search.options = {"first", "count", "threads"};
    search.partCount = [](const CommandInput& in) {
        const Study study = parseStudy(in.study, in.path);
        return partPlan(study, in).parts;
    };
    search.prepare = [](const CommandInput& in, Progress& progress) {
        const Study study = parseStudy(in.study, in.path);
        return heuristicJson(layoutLocalSearch(study, progress, optionThreads(in)));
    };
    search.runPart = [](const CommandInput& in, int part, int, Progress& progress) {
        const Study study = parseStudy(in.study, in.path);
        const PartPlan plan = partPlan(study, in);
        const auto [from, to] = plan.range(part);
        const LayoutHeuristic h = heuristicFrom(in.prepared);
        return partJson(searchLayoutPart(study, from, to, h.best, plan.end - plan.first <= kMaxRecords, progress));
    };
    search.mergeParts = [](const CommandInput& in, const std::vector<Json>& parts) {
        const Study study = parseStudy(in.study, in.path);
        const PartPlan plan = partPlan(study, in);
        std::vector<LayoutPart> list;
        for (const auto& part : parts)
            list.push_back(partFrom(part));
        return makeLayoutSearchOutput(study,
                                      mergeLayoutParts(study, heuristicFrom(in.prepared), plan.first, plan.end, list));
    };
    // One process: the same parts on threads, merged in part order — the same result.
    search.run = [prepare = search.prepare, runPart = search.runPart, mergeParts = search.mergeParts](
                     const CommandInput& given, Progress& progress) {
        const Study study = parseStudy(given.study, given.path);
        const PartPlan plan = partPlan(study, given);
        CommandInput in = given;
        Progress heuristicShare([&](double fraction, const std::string& message) { progress.report(0.2 * fraction, message); });
        in.prepared = prepare(in, heuristicShare);
        std::vector<Json> parts(static_cast<std::size_t>(plan.parts));
        parallelFor(parts.size(), searchThreads(study, optionThreads(in)), progress, 0.2, 1.0,
                    "cluster: searching layouts",
                    [&](std::size_t p) {
                        Progress inner = cancellationOf(progress);
                        parts[p] = runPart(in, static_cast<int>(p), plan.parts, inner);
                    },
                    1);
        return mergeParts(in, parts);
    };

    Domain cluster;
    cluster.id = "cluster";
    cluster.title = "Cluster — multicluster tool layout and launch schedule";
    cluster.commands = {run, simulateOrders, search};
    cluster.validate = [](const Json& study, const std::string& source) { parseStudy(study, source); };
    return cluster;
}

} // namespace verstak::cluster
