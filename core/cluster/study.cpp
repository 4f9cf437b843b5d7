#include "cluster/study.h"

#include "common/error.h"
#include "common/output.h"
#include "common/text.h"
#include "common/threads.h"

#include <map>
#include <set>

namespace verstak::cluster {

std::string dispatchRuleId(DispatchRule rule)
{
    switch (rule)
    {
    case DispatchRule::EarliestReady:
        return "earliest_ready";
    case DispatchRule::RouteOrder:
        return "route_order";
    case DispatchRule::LaunchOrder:
        return "launch_order";
    }
    return "?";
}

std::string orderMethodId(OrderMethod method)
{
    switch (method)
    {
    case OrderMethod::Exhaustive:
        return "exhaustive";
    case OrderMethod::PrefixTree:
        return "prefix_tree";
    case OrderMethod::BranchAndBound:
        return "branch_and_bound";
    }
    return "?";
}

std::string routeText(const Study& study, const Recipe& recipe)
{
    std::string text;
    for (const auto& operation : recipe.route)
        text += (text.empty() ? "" : "-") + study.modules[static_cast<std::size_t>(operation.module)];
    return text;
}

namespace {

/// Ranges of the study's sizes (issue 13: ports drove memory ∝ ports², bins ∝ bins).
constexpr long long kMaxPorts = 64;          // a ring of 64 ports is far beyond any tool
constexpr long long kMaxWafers = 1000;       // wafers in one lot
constexpr long long kMaxHistogramBins = 10000;
constexpr double kMaxDuration = 1e6;         // s, any single operation or transfer (11.6 days)

double nonNegative(const JsonField& field, double max)
{
    const double value = field.number();
    if (value < 0.0)
        field.fail("must be ≥ 0, found " + formatNumber(value));
    return field.numberIn(0.0, max);
}

double positive(const JsonField& field, double max)
{
    const double value = field.number();
    if (value <= 0.0)
        field.fail("must be > 0, found " + formatNumber(value));
    return field.numberIn(0.0, max);
}

int integerAtLeast(const JsonField& field, int least)
{
    const int value = field.integer();
    if (value < least)
        field.fail("must be ≥ " + std::to_string(least) + ", found " + std::to_string(value));
    return value;
}

/// Names are labels in tables and charts: short, so that a huge one cannot multiply memory.
constexpr std::size_t kMaxNameLength = 100;

std::string nonEmptyString(const JsonField& field)
{
    std::string text = field.string();
    if (text.empty())
        field.fail("must not be empty");
    if (text.size() > kMaxNameLength)
        field.fail("at most " + std::to_string(kMaxNameLength) + " characters, found " + std::to_string(text.size()) +
                   ": '" + clipForMessage(text, 40) + "'");
    return text;
}

struct Names
{
    std::map<std::string, int> index;
    std::string list;
    void add(const JsonField& field, const std::string& name, const char* what)
    {
        if (!index.emplace(name, static_cast<int>(index.size())).second)
            field.fail(std::string("duplicate ") + what + " '" + name + "'");
        list += (list.empty() ? "" : ", ") + name;
    }
    int find(const JsonField& field, const char* what) const
    {
        const std::string name = field.string();
        const auto it = index.find(name);
        if (it == index.end())
            field.fail(std::string("unknown ") + what + " '" + name + "' (known: " + list + ")");
        return it->second;
    }
};

PortRef parsePort(const JsonField& field, const Names& clusterNames, const std::vector<ClusterRing>& clusters)
{
    rejectUnknownFields(field, {"cluster", "port"});
    PortRef ref;
    ref.cluster = clusterNames.find(field["cluster"], "cluster");
    ref.port = field["port"].integer();
    const int ports = clusters[static_cast<std::size_t>(ref.cluster)].ports;
    if (ref.port < 0 || ref.port >= ports)
        field["port"].fail("port " + std::to_string(ref.port) + " does not exist on cluster " +
                           clusters[static_cast<std::size_t>(ref.cluster)].id + " (ports 0.." +
                           std::to_string(ports - 1) + ")");
    return ref;
}

std::string portText(const std::vector<ClusterRing>& clusters, const PortRef& ref)
{
    return clusters[static_cast<std::size_t>(ref.cluster)].id + ":" + std::to_string(ref.port);
}

} // namespace

Study parseStudy(const Json& json, const std::string& source)
{
    const JsonField root = JsonField::root(json, source);
    rejectUnknownFields(root, {"verstak", "domain", "name", "description", "tool", "modules", "layouts", "recipes",
                               "simulation", "schedule_search", "layout_search"});
    checkStudyHeader(json, source, "cluster");
    Study study;
    study.name = root["name"].string();
    study.description = root.stringOr("description", "");

    // ---- tool: clusters, robots, links, load locks -------------------------------------
    const JsonField tool = root["tool"];
    rejectUnknownFields(tool, {"clusters", "links", "input", "output"});
    const JsonField clusters = tool["clusters"];
    if (clusters.size() == 0)
        clusters.fail("at least one cluster (with its robot) is needed");
    Names clusterNames;
    for (std::size_t i = 0; i < clusters.size(); ++i)
    {
        const JsonField c = clusters[i];
        rejectUnknownFields(c, {"id", "ports", "robot"});
        ClusterRing ring;
        ring.id = nonEmptyString(c["id"]);
        clusterNames.add(c["id"], ring.id, "cluster");
        ring.ports = static_cast<int>(c["ports"].integerIn(2, kMaxPorts));
        const JsonField r = c["robot"];
        rejectUnknownFields(r, {"arms", "omega_rad_s", "pick_s", "place_s", "home_port"});
        ring.robot.arms = r["arms"].integer();
        if (ring.robot.arms != 1 && ring.robot.arms != 2)
            r["arms"].fail("expected 1 (single-arm) or 2 (dual-arm), found " + std::to_string(ring.robot.arms));
        ring.robot.omega = positive(r["omega_rad_s"], 1e3);
        ring.robot.pickTime = nonNegative(r["pick_s"], kMaxDuration);
        ring.robot.placeTime = nonNegative(r["place_s"], kMaxDuration);
        ring.robot.homePort = r["home_port"].integer();
        if (ring.robot.homePort < 0 || ring.robot.homePort >= ring.ports)
            r["home_port"].fail("port " + std::to_string(ring.robot.homePort) + " does not exist (ports 0.." +
                                std::to_string(ring.ports - 1) + ")");
        study.clusters.push_back(ring);
    }

    // Ports taken by the fixed parts of the tool; module layouts must avoid them.
    std::map<std::pair<int, int>, std::string> fixedPorts;
    auto claim = [&](const JsonField& field, const PortRef& ref, const std::string& owner,
                     std::map<std::pair<int, int>, std::string>& taken) {
        const auto [it, fresh] = taken.emplace(std::pair{ref.cluster, ref.port}, owner);
        if (!fresh)
            field.fail("port " + portText(study.clusters, ref) + " is already used by " + it->second);
    };

    const JsonField links = tool["links"];
    Names linkNames;
    for (std::size_t i = 0; i < links.size(); ++i)
    {
        const JsonField l = links[i];
        rejectUnknownFields(l, {"id", "a", "b", "dwell_s"});
        Link link;
        link.id = nonEmptyString(l["id"]);
        linkNames.add(l["id"], link.id, "link");
        link.a = parsePort(l["a"], clusterNames, study.clusters);
        link.b = parsePort(l["b"], clusterNames, study.clusters);
        if (link.a.cluster == link.b.cluster)
            l["b"].fail("a link joins two different clusters; both ends are on " +
                        study.clusters[static_cast<std::size_t>(link.a.cluster)].id);
        link.dwellTime = nonNegative(l["dwell_s"], kMaxDuration);
        claim(l["a"], link.a, "link " + link.id, fixedPorts);
        claim(l["b"], link.b, "link " + link.id, fixedPorts);
        study.links.push_back(link);
    }
    // Every cluster must be reachable from the input's cluster through links.
    study.input = parsePort(tool["input"], clusterNames, study.clusters);
    claim(tool["input"], study.input, "the input load lock", fixedPorts);
    study.output = parsePort(tool["output"], clusterNames, study.clusters);
    claim(tool["output"], study.output, "the output load lock", fixedPorts);
    {
        std::vector<char> reached(study.clusters.size(), 0);
        reached[static_cast<std::size_t>(study.input.cluster)] = 1;
        for (bool grew = true; grew;)
        {
            grew = false;
            for (const auto& link : study.links)
            {
                auto& ra = reached[static_cast<std::size_t>(link.a.cluster)];
                auto& rb = reached[static_cast<std::size_t>(link.b.cluster)];
                if (ra != rb)
                {
                    ra = rb = 1;
                    grew = true;
                }
            }
        }
        for (std::size_t c = 0; c < reached.size(); ++c)
            if (!reached[c])
                links.fail("cluster " + study.clusters[c].id + " is not linked to the input's cluster " +
                           study.clusters[static_cast<std::size_t>(study.input.cluster)].id);
    }

    // ---- modules and layouts -----------------------------------------------------------
    const JsonField modules = root["modules"];
    if (modules.size() == 0)
        modules.fail("at least one process module is needed");
    Names moduleNames;
    for (std::size_t i = 0; i < modules.size(); ++i)
    {
        study.modules.push_back(nonEmptyString(modules[i]));
        moduleNames.add(modules[i], study.modules.back(), "module");
    }

    const JsonField layouts = root["layouts"];
    if (layouts.size() == 0)
        layouts.fail("at least one layout (module-to-port assignment) is needed");
    for (std::size_t i = 0; i < layouts.size(); ++i)
    {
        const JsonField l = layouts[i];
        rejectUnknownFields(l, {"name", "assignment"});
        Layout layout;
        layout.name = nonEmptyString(l["name"]);
        const JsonField assignment = l["assignment"];
        if (!assignment.json().is_object())
            assignment.fail("expected an object {module: {cluster, port}}");
        layout.modulePorts.assign(study.modules.size(), PortRef{-1, -1});
        auto taken = fixedPorts;
        for (const auto& item : assignment.json().items())
        {
            const JsonField entry = assignment[item.key()];
            const auto it = moduleNames.index.find(item.key());
            if (it == moduleNames.index.end())
                entry.fail("unknown module '" + item.key() + "' (modules: " + moduleNames.list + ")");
            const PortRef ref = parsePort(entry, clusterNames, study.clusters);
            claim(entry, ref, "module " + item.key(), taken);
            layout.modulePorts[static_cast<std::size_t>(it->second)] = ref;
        }
        for (std::size_t m = 0; m < study.modules.size(); ++m)
            if (layout.modulePorts[m].cluster < 0)
                assignment.fail("module '" + study.modules[m] + "' has no port");
        study.layouts.push_back(std::move(layout));
    }

    // ---- recipes and lot ---------------------------------------------------------------
    const JsonField recipes = root["recipes"];
    if (recipes.size() == 0)
        recipes.fail("at least one wafer type (recipe) is needed");
    std::set<std::string> types;
    int wafers = 0;
    for (std::size_t i = 0; i < recipes.size(); ++i)
    {
        const JsonField r = recipes[i];
        rejectUnknownFields(r, {"type", "count", "route"});
        Recipe recipe;
        recipe.type = nonEmptyString(r["type"]);
        if (!types.insert(recipe.type).second)
            r["type"].fail("duplicate wafer type '" + recipe.type + "'");
        recipe.count = static_cast<int>(r["count"].integerIn(0, kMaxWafers));
        wafers += recipe.count;
        const JsonField route = r["route"];
        if (route.size() == 0)
            route.fail("a route needs at least one operation");
        for (std::size_t k = 0; k < route.size(); ++k)
        {
            const JsonField op = route[k];
            rejectUnknownFields(op, {"module", "duration_s"});
            recipe.route.push_back({moduleNames.find(op["module"], "module"), nonNegative(op["duration_s"], kMaxDuration)});
            // A wafer cannot be moved from a module into that same module.
            if (k > 0 && recipe.route[k].module == recipe.route[k - 1].module)
                op["module"].fail("the same module twice in a row");
        }
        study.recipes.push_back(std::move(recipe));
    }
    if (wafers == 0)
        recipes.fail("the lot is empty (every count is 0)");
    if (wafers > kMaxWafers)
        recipes.fail("the lot has " + std::to_string(wafers) + " wafers, more than " + std::to_string(kMaxWafers));

    // ---- simulation and search settings --------------------------------------------------
    const JsonField sim = root["simulation"];
    rejectUnknownFields(sim, {"dispatch", "max_events"});
    const std::string rule = sim["dispatch"].string();
    if (rule == "earliest_ready")
        study.simulation.dispatch = DispatchRule::EarliestReady;
    else if (rule == "route_order")
        study.simulation.dispatch = DispatchRule::RouteOrder;
    else if (rule == "launch_order")
        study.simulation.dispatch = DispatchRule::LaunchOrder;
    else
        sim["dispatch"].fail("unknown rule '" + rule + "' (known: earliest_ready, route_order, launch_order)");
    study.simulation.maxEvents = static_cast<int>(sim["max_events"].integerIn(1, 1'000'000'000));

    const JsonField search = root["schedule_search"];
    rejectUnknownFields(search, {"method", "exhaustive_limit", "threads", "seed", "restarts",
                                 "local_search_evaluations", "histogram_bins"});
    // Optional, for studies written before it existed: the reference enumeration.
    const std::string method = search.stringOr("method", "exhaustive");
    if (method == "exhaustive")
        study.scheduleSearch.method = OrderMethod::Exhaustive;
    else if (method == "prefix_tree")
        study.scheduleSearch.method = OrderMethod::PrefixTree;
    else if (method == "branch_and_bound")
        study.scheduleSearch.method = OrderMethod::BranchAndBound;
    else
        search["method"].fail("unknown method '" + method + "' (known: exhaustive, prefix_tree, branch_and_bound)");
    study.scheduleSearch.exhaustiveLimit = search["exhaustive_limit"].integerIn(1, 1'000'000'000);
    study.scheduleSearch.threads = static_cast<int>(search["threads"].integerIn(0, kMaxThreads));
    study.scheduleSearch.seed = static_cast<std::uint64_t>(integerAtLeast(search["seed"], 0));
    study.scheduleSearch.restarts = static_cast<int>(search["restarts"].integerIn(1, 1'000'000));
    study.scheduleSearch.localSearchEvaluations =
        static_cast<int>(search["local_search_evaluations"].integerIn(1, 1'000'000'000));
    study.scheduleSearch.histogramBins = static_cast<int>(search["histogram_bins"].integerIn(1, kMaxHistogramBins));

    const JsonField layoutSearch = root["layout_search"];
    rejectUnknownFields(layoutSearch, {"movable_modules", "base_layout", "local_search_layouts"});
    // Optional, for studies written before it existed.
    study.layoutSearch.localSearchLayouts =
        layoutSearch.json().contains("local_search_layouts") ? integerAtLeast(layoutSearch["local_search_layouts"], 0) : 200;
    const JsonField movable = layoutSearch["movable_modules"];
    std::set<int> seen;
    for (std::size_t i = 0; i < movable.size(); ++i)
    {
        const int m = moduleNames.find(movable[i], "module");
        if (!seen.insert(m).second)
            movable[i].fail("module listed twice");
        study.layoutSearch.movableModules.push_back(m);
    }
    if (movable.size() > 12)
        movable.fail("at most 12 movable modules (12! layouts) are supported");
    study.layoutSearch.baseLayout = integerAtLeast(layoutSearch["base_layout"], 0);
    if (study.layoutSearch.baseLayout >= static_cast<int>(study.layouts.size()))
        layoutSearch["base_layout"].fail("no layout " + std::to_string(study.layoutSearch.baseLayout) + " (there are " +
                                         std::to_string(study.layouts.size()) + ")");
    return study;
}

} // namespace verstak::cluster
