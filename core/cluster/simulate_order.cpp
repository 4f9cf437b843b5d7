#include "cluster/simulate_order.h"

#include "cluster/report.h"
#include "cluster/run.h"
#include "cluster/search.h"

#include <algorithm>
#include <cstdlib>
#include <map>

namespace verstak::cluster {

namespace {

std::string clipped(const std::string& text)
{
    return text.size() <= 80 ? text : text.substr(0, 77) + "...";
}

bool isSeparator(char c)
{
    return c == ' ' || c == ',' || c == '-' || c == '\t' || c == ';';
}

} // namespace

LaunchOrder parseOrder(const Study& study, const std::string& text, const std::string& where)
{
    std::map<std::string, int> recipeOf;
    bool singleCharacters = true;
    std::string known;
    for (std::size_t r = 0; r < study.recipes.size(); ++r)
    {
        recipeOf[study.recipes[r].type] = static_cast<int>(r);
        singleCharacters &= study.recipes[r].type.size() == 1;
        known += (known.empty() ? "" : ", ") + study.recipes[r].type;
    }
    std::vector<std::string> tokens;
    const bool separated = std::any_of(text.begin(), text.end(), isSeparator);
    if (separated)
    {
        std::string token;
        for (const char c : text + " ")
            if (isSeparator(c))
            {
                if (!token.empty())
                    tokens.push_back(token);
                token.clear();
            }
            else
                token += c;
    }
    else if (singleCharacters)
        for (const char c : text)
            tokens.emplace_back(1, c);
    else if (!text.empty())
        tokens.push_back(text);
    if (tokens.empty())
        throw InputError(where, "empty launch order (expected wafer type ids, e.g. 1 2 2 1)");

    LaunchOrder order;
    std::vector<int> counts(study.recipes.size(), 0);
    for (std::size_t k = 0; k < tokens.size(); ++k)
    {
        const auto it = recipeOf.find(tokens[k]);
        if (it == recipeOf.end())
            throw InputError(where, "wafer " + std::to_string(k + 1) + ": unknown wafer type '" + clipped(tokens[k]) +
                                        "' (types: " + known + ")" +
                                        (!separated && !singleCharacters ? "; separate the type ids by spaces" : ""));
        order.push_back(it->second);
        ++counts[static_cast<std::size_t>(it->second)];
    }
    for (std::size_t r = 0; r < study.recipes.size(); ++r)
        if (counts[r] != study.recipes[r].count)
            throw InputError(where, "the order '" + clipped(text) + "' has " + std::to_string(counts[r]) +
                                        " wafers of type " + study.recipes[r].type + ", the lot " +
                                        std::to_string(study.recipes[r].count) + " (recipes[" + std::to_string(r) +
                                        "].count)");
    return order;
}

std::vector<NumberedOrder> parseOrderList(const Study& study, const std::string& text, const std::string& path)
{
    std::vector<NumberedOrder> orders;
    std::size_t start = 0;
    for (int line = 1; start <= text.size(); ++line)
    {
        std::size_t end = text.find('\n', start);
        if (end == std::string::npos)
            end = text.size();
        std::string content = text.substr(start, end - start);
        if (!content.empty() && content.back() == '\r')
            content.pop_back();
        const std::size_t first = content.find_first_not_of(" \t");
        if (first != std::string::npos && content[first] != '#')
        {
            const std::size_t last = content.find_last_not_of(" \t");
            orders.push_back({line, parseOrder(study, content.substr(first, last - first + 1),
                                               path + ":" + std::to_string(line))});
        }
        start = end + 1;
    }
    if (orders.empty())
        throw InputError(path, "no launch order in the file (one order per line, e.g. 222112111211221)");
    return orders;
}

Layout simulatedLayout(const Study& study, const std::string& layout, const std::string& searchIndex)
{
    auto number = [](const std::string& text, const std::string& option) {
        char* end = nullptr;
        const unsigned long long value = std::strtoull(text.c_str(), &end, 10);
        if (text.empty() || *end != '\0' || text[0] == '-')
            throw InputError(option, "expected a non-negative integer, found '" + clipped(text) + "'");
        return static_cast<std::uint64_t>(value);
    };
    if (!layout.empty() && !searchIndex.empty())
        throw InputError("--layout", "give either --layout (a layout of the study) or --layout-search-index, not both");
    if (!searchIndex.empty())
        return layoutAt(study, number(searchIndex, "--layout-search-index"));
    const std::uint64_t index = layout.empty() ? 1 : number(layout, "--layout");
    if (index < 1 || index > study.layouts.size())
        throw InputError("--layout", "no layout " + std::to_string(index) + " (the study has layouts 1.." +
                                         std::to_string(study.layouts.size()) + ")");
    return study.layouts[static_cast<std::size_t>(index - 1)];
}

namespace {

/// The chart of one lot as a timing diagram: a row per resource (Gantt order, first row
/// on top), high while it works (operation, dwell, pick, place), half high while it
/// waits (a finished wafer blocked in a station, a wafer held on an arm), low when idle.
Figure timingFigure(const Study& study, const SimulationResult& sim)
{
    Figure figure{"gantt", "Lot timing per resource (high: working, half: blocked or held, low: idle)", "time, s",
                  "resource (row)", {}, false, false};
    const std::vector<std::string> rows = resourceNames(study);
    for (std::size_t i = 0; i < rows.size(); ++i)
    {
        std::vector<const GanttEvent*> events;
        for (const auto& e : sim.events)
            if (e.resource == rows[i])
                events.push_back(&e);
        std::sort(events.begin(), events.end(), [](const auto* a, const auto* b) { return a->start < b->start; });
        const double base = static_cast<double>(rows.size() - 1 - i);
        Series series{rows[i], {0.0}, {base}, "", false, false};
        for (const GanttEvent* e : events)
        {
            const double level = base + (e->kind == "wait" ? 0.35 : 0.7);
            series.x.insert(series.x.end(), {e->start, e->start, e->end, e->end});
            series.y.insert(series.y.end(), {base, level, level, base});
        }
        series.x.push_back(sim.lotTime);
        series.y.push_back(base);
        figure.series.push_back(std::move(series));
    }
    return figure;
}

Json layoutJson(const Study& study, const Layout& layout)
{
    return {{"name", layout.name}, {"assignment", assignmentJson(study, layout)}};
}

} // namespace

RunOutput makeOrderOutput(const Study& study, const Layout& layout, const LaunchOrder& order)
{
    const Tool tool(study, layout);
    const SimulationResult sim = simulate(tool, order, true);
    const LowerBound bound = lowerBound(tool);
    RunOutput output;
    output.title = "Cluster — one launch order on " + layout.name;
    output.parameters = studyParameters(study);
    output.parameters.emplace_back("Simulated layout", layout.name);
    output.parameters.emplace_back("Launch order", orderText(study, order));

    Json result = {{"domain", "cluster"},
                   {"study", study.name},
                   {"layout", layoutJson(study, layout)},
                   {"order", orderJson(study, order)},
                   {"dispatch", dispatchRuleId(study.simulation.dispatch)},
                   {"time_base", timeBaseJson(tool.timeBase())},
                   {"deadlocked", sim.deadlocked},
                   {"events_simulated", sim.steps},
                   {"lower_bound", bound.value},
                   {"lower_bound_ticks", bound.ticks}};
    Table wafers{"wafers", "Wafers of the lot", {"wafer", "type", "leaves the input, s", "done, s", "flow time, s"}, {}, true};
    Json waferList = Json::array();
    for (std::size_t w = 0; w < order.size(); ++w)
    {
        const std::string& type = study.recipes[static_cast<std::size_t>(order[w])].type;
        if (sim.deadlocked)
        {
            waferList.push_back({{"wafer", w + 1}, {"type", type}});
            continue;
        }
        const double start = tool.seconds(sim.waferStart[w]), done = tool.seconds(sim.waferDone[w]);
        waferList.push_back({{"wafer", w + 1}, {"type", type}, {"start", start}, {"done", done}, {"flow_time", done - start}});
        wafers.rows.push_back({std::to_string(w + 1), type, formatNumber(start, 10), formatNumber(done, 10),
                               formatNumber(done - start, 10)});
    }
    result["wafers"] = waferList;
    if (sim.deadlocked)
    {
        result["deadlock"] = sim.deadlockState;
        output.parameters.emplace_back("Deadlock", sim.deadlockState);
    }
    else
    {
        result["lot_time"] = sim.lotTime;
        result["lot_time_ticks"] = sim.lotTicks;
        result["gap_to_bound"] = sim.lotTime - bound.value;
        Table usage{"utilisation", "Utilisation per resource", {"resource", "busy %", "blocked/held %"}, {}, true};
        Json usageJson = Json::array();
        const auto use = usageOf(sim.events);
        std::string bottleneck;
        double most = -1.0;
        for (const auto& name : resourceNames(study))
        {
            const Usage u = use.count(name) ? use.at(name) : Usage{};
            usage.rows.push_back({name, percent(u.busy, sim.lotTime), percent(u.waiting, sim.lotTime)});
            usageJson.push_back({{"resource", name}, {"busy", u.busy}, {"waiting", u.waiting}});
            if (u.busy > most)
                most = u.busy, bottleneck = name;
        }
        result["utilisation"] = usageJson;
        result["bottleneck"] = bottleneck;
        output.tables = {wafers, usage};
        output.figures = {timingFigure(study, sim)};
    }
    Table events{"gantt_events", "Gantt events", {"resource", "wafer", "type", "kind", "action", "start, s", "end, s", "port"}, {}, false};
    for (const auto& e : sim.events)
        events.rows.push_back({e.resource, std::to_string(e.wafer), e.type, e.kind, e.action, formatNumber(e.start, 10),
                               formatNumber(e.end, 10), e.port >= 0 ? std::to_string(e.port) : ""});
    output.tables.push_back(std::move(events));
    result["gantt"] = ganttJson(sim.events);
    output.result = std::move(result);
    return output;
}

RunOutput makeOrderListOutput(const Study& study, const Layout& layout, const std::vector<NumberedOrder>& orders,
                              const std::string& path, Progress& progress)
{
    const Tool tool(study, layout);
    RunOutput output;
    output.title = "Cluster — launch orders of " + path + " on " + layout.name;
    output.parameters = studyParameters(study);
    output.parameters.emplace_back("Simulated layout", layout.name);
    output.parameters.emplace_back("Launch orders", std::to_string(orders.size()) + " from " + path);
    Table lots{"lots", "One line per launch order",
               {"line", "order", "lot time, s", "lot time, ticks", "status", "mean flow time, s", "max flow time, s"},
               {}, false};
    Json results = Json::array();
    std::size_t done = 0;
    for (const auto& [line, order] : orders)
    {
        if (++done % 64 == 0)
            progress.report(static_cast<double>(done) / static_cast<double>(orders.size()), "cluster: simulating orders");
        const SimulationResult sim = simulate(tool, order);
        Json item = {{"line", line}, {"order", orderText(study, order)}, {"deadlocked", sim.deadlocked}};
        if (sim.deadlocked)
        {
            item["deadlock"] = sim.deadlockState;
            lots.rows.push_back({std::to_string(line), orderText(study, order), "", "", "deadlock", "", ""});
        }
        else
        {
            double sum = 0.0, longest = 0.0;
            for (std::size_t w = 0; w < order.size(); ++w)
            {
                const double flow = tool.seconds(sim.waferDone[w] - sim.waferStart[w]);
                sum += flow;
                longest = std::max(longest, flow);
            }
            const double mean = sum / static_cast<double>(order.size());
            item["lot_time"] = sim.lotTime;
            item["lot_time_ticks"] = sim.lotTicks;
            item["mean_flow_time"] = mean;
            item["max_flow_time"] = longest;
            lots.rows.push_back({std::to_string(line), orderText(study, order), formatNumber(sim.lotTime, 10),
                                 std::to_string(sim.lotTicks), "ok", formatNumber(mean, 10), formatNumber(longest, 10)});
        }
        results.push_back(std::move(item));
    }
    output.result = {{"domain", "cluster"},
                     {"study", study.name},
                     {"layout", layoutJson(study, layout)},
                     {"dispatch", dispatchRuleId(study.simulation.dispatch)},
                     {"time_base", timeBaseJson(tool.timeBase())},
                     {"orders_file", path},
                     {"results", results}};
    output.tables = {lots};
    return output;
}

} // namespace verstak::cluster
