// Cluster domain: study validation, the event simulation's invariants (bound, routes,
// one wafer per module, modelled move times), hand-checked lot time, exhaustive search vs
// an independent brute force, deadlock reporting. (Rules: test_cluster_rules.cpp; order
// search: test_cluster_orders.cpp; layout search: test_cluster_layouts.cpp.)
#include "cluster/run.h"
#include "cluster/search.h"
#include "cluster/simulation.h"
#include "cluster/study.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <random>

using namespace verstak;
using namespace verstak::cluster;

namespace {

Json studyJson(const std::string& name)
{
    return loadJsonFile(std::string(VERSTAK_SOURCE_DIR) + "/resources/studies/cluster/" + name);
}

/// The InputError message of parsing `json`, or "" if it parses.
std::string parseError(const Json& json)
{
    try
    {
        parseStudy(json, "bad.json");
    }
    catch (const InputError& error)
    {
        return error.what();
    }
    return "";
}

/// Angle between ports of an n-port ring, written out independently of the model.
double angle(int ports, int from, int to)
{
    int steps = std::abs(from - to) % ports;
    steps = std::min(steps, ports - steps);
    return 2.0 * std::numbers::pi * steps / ports;
}

/// Checks every invariant of one simulated lot from its event list alone.
void checkEvents(const Study& study, const Tool& tool, const LaunchOrder& order, const SimulationResult& sim)
{
    ASSERT_FALSE(sim.deadlocked) << sim.deadlockState;
    std::map<int, std::vector<const GanttEvent*>> byWafer;
    for (const auto& e : sim.events)
    {
        EXPECT_LE(e.start, e.end);
        EXPECT_TRUE(std::isfinite(e.start) && std::isfinite(e.end));
        EXPECT_LE(e.end, sim.lotTime + 1e-9);
        byWafer[e.wafer].push_back(&e);
    }
    ASSERT_EQ(byWafer.size(), order.size());

    // Every wafer visits its route's modules in order.
    std::map<std::string, std::vector<std::pair<double, double>>> occupancy; // module → [place end, pick end]
    for (auto& [wafer, events] : byWafer)
    {
        std::stable_sort(events.begin(), events.end(), [](auto* a, auto* b) { return a->start < b->start; });
        const Recipe& recipe = study.recipes[static_cast<std::size_t>(order[static_cast<std::size_t>(wafer - 1)])];
        std::vector<std::string> visited;
        for (std::size_t k = 0; k < events.size(); ++k)
        {
            const GanttEvent& e = *events[k];
            EXPECT_EQ(e.type, recipe.type);
            if (e.kind == "process" && e.action == "operation")
            {
                visited.push_back(e.resource);
                // The wafer leaves the module at the end of its next pick.
                double leaves = -1.0;
                for (std::size_t j = k + 1; j < events.size(); ++j)
                    if (events[j]->kind == "move" && events[j]->action == "pick")
                    {
                        leaves = events[j]->end;
                        break;
                    }
                ASSERT_GE(leaves, e.end) << "wafer " << wafer << " never left " << e.resource;
                occupancy[e.resource].push_back({e.start, leaves});
            }
        }
        std::vector<std::string> route;
        for (const auto& op : recipe.route)
            if (op.duration > 0.0)
                route.push_back("module " + study.modules[static_cast<std::size_t>(op.module)]);
        EXPECT_EQ(visited, route) << "wafer " << wafer;
    }

    // No module holds two wafers at once.
    for (auto& [module, intervals] : occupancy)
    {
        std::sort(intervals.begin(), intervals.end());
        for (std::size_t i = 1; i < intervals.size(); ++i)
            EXPECT_LE(intervals[i - 1].second, intervals[i].first + 1e-9) << module;
    }

    // Robot moves take their modelled time: turn from where the robot faces + pick/place.
    for (std::size_t c = 0; c < study.clusters.size(); ++c)
    {
        const ClusterRing& ring = study.clusters[c];
        std::vector<const GanttEvent*> moves;
        for (const auto& e : sim.events)
            if (e.kind == "move" && e.resource.rfind("robot " + ring.id + " ", 0) == 0)
                moves.push_back(&e);
        std::stable_sort(moves.begin(), moves.end(), [](auto* a, auto* b) { return a->start < b->start; });
        int facing = ring.robot.homePort;
        double free = 0.0;
        for (const GanttEvent* e : moves)
        {
            EXPECT_GE(e->start, free - 1e-9) << "robot " << ring.id << " does two things at once";
            const double handling = e->action == "pick" ? ring.robot.pickTime : ring.robot.placeTime;
            const double expected = angle(ring.ports, facing, e->port) / ring.robot.omega + handling;
            EXPECT_NEAR(e->end - e->start, expected, 1e-9) << e->resource << " " << e->action << " at " << e->start;
            facing = e->port;
            free = e->end;
        }
    }
    EXPECT_GE(sim.lotTime, lowerBound(tool).value - 1e-9);
}

Json articleWithLot(int type1, int type2)
{
    Json json = studyJson("article.json");
    json["recipes"][0]["count"] = type1;
    json["recipes"][1]["count"] = type2;
    return json;
}

} // namespace

TEST(Cluster, OrderCounting)
{
    EXPECT_EQ(countOrders({8, 7}), 6435u);
    EXPECT_EQ(countOrders({2, 2}), 6u);
    EXPECT_EQ(countOrders({1, 1, 1}), 6u);
    EXPECT_EQ(allOrders({8, 7}).size(), 6435u);
    EXPECT_EQ(countOrders({200, 200}), std::numeric_limits<std::uint64_t>::max()); // saturates
}

TEST(Cluster, ShippedStudiesParse)
{
    const Study article = parseStudy(studyJson("article.json"), "article.json");
    EXPECT_EQ(article.layouts.size(), 4u);
    EXPECT_EQ(article.recipes[0].count, 8);
    EXPECT_EQ(article.recipes[1].count, 7);
    EXPECT_EQ(routeText(article, article.recipes[1]), "1-3-5-7-8-10");
    EXPECT_NEAR(article.clusters[0].robot.omega, 0.35 * std::numbers::pi, 1e-12);
    // Layout 2 swaps modules 1 and 7.
    EXPECT_EQ(article.layouts[1].modulePorts[0], article.layouts[0].modulePorts[6]);
    EXPECT_EQ(article.layouts[1].modulePorts[6], article.layouts[0].modulePorts[0]);
    EXPECT_NO_THROW(parseStudy(studyJson("small.json"), "small.json"));
}

TEST(Cluster, OneWaferLotTimeIsOperationsPlusMoves)
{
    Json json = studyJson("small.json");
    json["recipes"][1]["count"] = 0;
    json["recipes"][0]["count"] = 1;
    const Study study = parseStudy(json, "small.json");
    const Tool tool(study, study.layouts[0]);
    const SimulationResult sim = simulate(tool, {0}, true);
    ASSERT_FALSE(sim.deadlocked);

    // Independently: ports from the study file, the move model written out.
    const Json& robot = json["tool"]["clusters"][0]["robot"];
    const int ports = json["tool"]["clusters"][0]["ports"];
    const double omega = robot["omega_rad_s"], pick = robot["pick_s"], place = robot["place_s"];
    const int home = robot["home_port"];
    const int input = json["tool"]["input"]["port"], output = json["tool"]["output"]["port"];
    const int a = json["layouts"][0]["assignment"]["A"]["port"], b = json["layouts"][0]["assignment"]["B"]["port"];
    const double operations = 10.0 + 20.0;
    const double moves = angle(ports, home, input) / omega + pick + angle(ports, input, a) / omega + place + pick +
                         angle(ports, a, b) / omega + place + pick + angle(ports, b, output) / omega + place;
    EXPECT_NEAR(sim.lotTime, operations + moves, 1e-12);
    EXPECT_NEAR(sim.lotTime, 39.0, 1e-12); // as written in the study's description
    checkEvents(study, tool, {0}, sim);
    // One wafer alone meets the path part of the lower bound exactly.
    EXPECT_NEAR(lowerBound(tool).value, sim.lotTime, 1e-12);
}

TEST(Cluster, ArticleInvariantsOnBestWorstAndSampledOrders)
{
    const Study study = parseStudy(studyJson("article.json"), "article.json");
    const std::vector<LaunchOrder> orders = allOrders(lotCounts(study));
    for (const auto& layout : study.layouts)
    {
        const Tool tool(study, layout);
        for (std::size_t i = 0; i < orders.size(); i += 997)
            checkEvents(study, tool, orders[i], simulate(tool, orders[i], true));
        for (const DispatchRule rule : {DispatchRule::EarliestReady, DispatchRule::LaunchOrder})
            checkEvents(study, tool, orders[100], simulate(tool, orders[100], rule, true));
    }
}

TEST(Cluster, EveryOrderAtLeastTheLowerBoundAndThreadsDoNotMatter)
{
    const Study study = parseStudy(studyJson("article.json"), "article.json");
    const Tool tool(study, study.layouts[0]);
    Progress progress;
    const OrderSearchResult one = searchOrders(tool, progress, 1);
    const OrderSearchResult two = searchOrders(tool, progress, 2);
    EXPECT_TRUE(one.exhaustive);
    EXPECT_EQ(one.evaluated, 6435);
    EXPECT_EQ(one.deadlocked, 0);
    EXPECT_GE(one.bestTime, lowerBound(tool).value);
    EXPECT_LT(one.bestTime, one.worstTime);
    EXPECT_EQ(one.best, two.best);
    EXPECT_EQ(one.worst, two.worst);
    EXPECT_EQ(one.bestTime, two.bestTime);
    EXPECT_EQ(one.histogram.counts, two.histogram.counts);
    std::int64_t total = 0;
    for (auto c : one.histogram.counts)
        total += c;
    EXPECT_EQ(total, 6435);
    EXPECT_EQ(one.histogram.edges.front(), one.bestTime);
    EXPECT_EQ(one.histogram.edges.back(), one.worstTime);
    // The minimum over all orders bounds every order from below, so this covers them all.
    for (const auto& layout : study.layouts)
    {
        const Tool other(study, layout);
        const OrderSearchResult all = searchOrders(other, progress, 2);
        EXPECT_EQ(all.deadlocked, 0) << layout.name;
        EXPECT_GE(all.bestTime, lowerBound(other).value) << layout.name;
    }
}

TEST(Cluster, ExhaustiveSearchEqualsBruteForce)
{
    for (const auto& [type1, type2] : std::vector<std::pair<int, int>>{{2, 2}, {3, 3}, {4, 2}})
    {
        const Study study = parseStudy(articleWithLot(type1, type2), "article.json");
        for (const auto& layout : study.layouts)
        {
            const Tool tool(study, layout);
            LaunchOrder order(static_cast<std::size_t>(type1), 0);
            order.insert(order.end(), static_cast<std::size_t>(type2), 1);
            double low = 1e300, high = -1e300;
            LaunchOrder lowOrder, highOrder;
            do
            {
                const double t = simulate(tool, order).lotTime;
                if (t < low)
                    low = t, lowOrder = order;
                if (t > high)
                    high = t, highOrder = order;
            } while (std::next_permutation(order.begin(), order.end()));
            Progress progress;
            const OrderSearchResult found = searchOrders(tool, progress, 2);
            EXPECT_EQ(found.bestTime, low);
            EXPECT_EQ(found.worstTime, high);
            EXPECT_EQ(found.best, lowOrder); // first in lexicographic order among ties
            EXPECT_EQ(found.worst, highOrder);
            EXPECT_GE(low, lowerBound(tool).value);
        }
    }
}

TEST(Cluster, LocalSearchIsReproducibleAndNeverBeatsExhaustive)
{
    Json json = articleWithLot(4, 3);
    json["schedule_search"]["exhaustive_limit"] = 1;
    json["schedule_search"]["restarts"] = 6;
    json["schedule_search"]["local_search_evaluations"] = 30;
    const Study heuristic = parseStudy(json, "article.json");
    const Study exhaustive = parseStudy(articleWithLot(4, 3), "article.json");
    const Tool tool(heuristic, heuristic.layouts[0]);
    const Tool exactTool(exhaustive, exhaustive.layouts[0]);
    Progress progress;
    const OrderSearchResult a = searchOrders(tool, progress, 1);
    const OrderSearchResult b = searchOrders(tool, progress, 2);
    const OrderSearchResult exact = searchOrders(exactTool, progress, 2);
    EXPECT_FALSE(a.exhaustive);
    EXPECT_EQ(a.best, b.best);
    EXPECT_EQ(a.worst, b.worst);
    EXPECT_EQ(a.evaluated, b.evaluated);
    EXPECT_GE(a.bestTime, exact.bestTime);
    EXPECT_LE(a.worstTime, exact.worstTime);
    EXPECT_EQ(simulate(tool, a.best).lotTime, a.bestTime);
}

TEST(Cluster, CrossedRoutesDeadlockWithOneArmAndSwapWithTwo)
{
    Json json = studyJson("small.json");
    json["recipes"][1]["route"] = Json::parse(R"([{"module": "B", "duration_s": 5}, {"module": "A", "duration_s": 5}])");
    json["recipes"][0]["count"] = 1;
    json["recipes"][1]["count"] = 1;
    json["tool"]["clusters"][0]["robot"]["arms"] = 1;
    const Study single = parseStudy(json, "crossed.json");
    const Tool tool(single, single.layouts[0]);
    const SimulationResult sim = simulate(tool, {0, 1});
    ASSERT_TRUE(sim.deadlocked);
    EXPECT_NE(sim.deadlockState.find("module A holds wafer 1 (type 1), finished, waits for module B (held by wafer 2"),
              std::string::npos)
        << sim.deadlockState;
    EXPECT_NE(sim.deadlockState.find("module B holds wafer 2 (type 2), finished, waits for module A"),
              std::string::npos)
        << sim.deadlockState;
    Progress progress;
    try
    {
        searchOrders(tool, progress, 1);
        FAIL() << "expected a DeadlockError";
    }
    catch (const DeadlockError& error)
    {
        EXPECT_NE(error.state().find("waits for"), std::string::npos);
        EXPECT_NE(std::string(error.what()).find("deadlock"), std::string::npos);
    }

    json["tool"]["clusters"][0]["robot"]["arms"] = 2;
    const Study dual = parseStudy(json, "crossed.json");
    const Tool dualTool(dual, dual.layouts[0]);
    for (const LaunchOrder& order : {LaunchOrder{0, 1}, LaunchOrder{1, 0}})
    {
        const SimulationResult swapped = simulate(dualTool, order, true);
        EXPECT_FALSE(swapped.deadlocked) << swapped.deadlockState;
        checkEvents(dual, dualTool, order, swapped);
    }
}

TEST(Cluster, EventBoundIsAnErrorNotAHang)
{
    Json json = studyJson("article.json");
    json["simulation"]["max_events"] = 50;
    const Study study = parseStudy(json, "article.json");
    const Tool tool(study, study.layouts[0]);
    try
    {
        simulate(tool, allOrders(lotCounts(study)).front());
        FAIL() << "expected InputError";
    }
    catch (const InputError& error)
    {
        EXPECT_EQ(error.where(), "simulation.max_events");
    }
}

TEST(Cluster, BadStudiesNameTheField)
{
    const Json good = studyJson("small.json");
    auto withChange = [&](auto change) {
        Json json = good;
        change(json);
        return parseError(json);
    };
    EXPECT_EQ(parseError(good), "");
    EXPECT_NE(withChange([](Json& j) { j["recipes"][0]["route"][1]["module"] = "Z"; })
                  .find("recipes[0].route[1].module: unknown module 'Z'"),
              std::string::npos);
    EXPECT_NE(withChange([](Json& j) { j["tool"]["clusters"] = Json::array(); }).find("tool.clusters: at least one"),
              std::string::npos);
    EXPECT_NE(withChange([](Json& j) { j["tool"]["clusters"][0]["robot"]["arms"] = 0; })
                  .find("tool.clusters[0].robot.arms"),
              std::string::npos);
    EXPECT_NE(withChange([](Json& j) { j["recipes"][1]["route"][0]["duration_s"] = -1; })
                  .find("recipes[1].route[0].duration_s: must be ≥ 0"),
              std::string::npos);
    EXPECT_NE(withChange([](Json& j) { j["tool"]["clusters"][0]["robot"]["pick_s"] = -0.5; })
                  .find("robot.pick_s: must be ≥ 0"),
              std::string::npos);
    EXPECT_NE(withChange([](Json& j) { j["simulation"]["dispach"] = "x"; }).find("simulation.dispach: unknown field"),
              std::string::npos);
    EXPECT_NE(withChange([](Json& j) { j["simulation"]["dispatch"] = "fastest"; }).find("simulation.dispatch"),
              std::string::npos);
    EXPECT_NE(withChange([](Json& j) { j["layouts"][0]["assignment"]["B"]["port"] = 1; })
                  .find("layouts[0].assignment.B: port C1:1 is already used by module A"),
              std::string::npos);
    EXPECT_NE(withChange([](Json& j) { j["layouts"][0]["assignment"]["A"]["port"] = 0; })
                  .find("already used by the input load lock"),
              std::string::npos);
    EXPECT_NE(withChange([](Json& j) { j["layouts"][0]["assignment"].erase("B"); }).find("module 'B' has no port"),
              std::string::npos);
    EXPECT_NE(withChange([](Json& j) { j["tool"]["clusters"][0]["robot"]["omega_rad_s"] = 0; })
                  .find("omega_rad_s: must be > 0"),
              std::string::npos);
    EXPECT_NE(withChange([](Json& j) { j["recipes"][0].erase("count"); }).find("recipes[0].count: missing"),
              std::string::npos);
    EXPECT_NE(withChange([](Json& j) { j["domain"] = "sdre"; }).find("domain"), std::string::npos);
}

TEST(Cluster, LowerBoundNeverExceedsASimulatedLot)
{
    // Many layouts × random launch orders × every dispatching rule, on the article's tool,
    // with a slow robot (robot and turn parts of the bound dominate) and with the small
    // one-ring tool: the bound must hold for every lot that finishes.
    std::mt19937_64 rng(20261213);
    struct Variant
    {
        Json json;
        int orders;
    };
    std::vector<Variant> variants;
    variants.push_back({studyJson("article.json"), 6});
    variants.push_back({articleWithLot(3, 2), 6});
    Json slow = articleWithLot(4, 3);
    for (auto& c : slow["tool"]["clusters"])
    {
        c["robot"]["omega_rad_s"] = 0.02 * std::numbers::pi;
        c["robot"]["pick_s"] = 6.0;
    }
    variants.push_back({slow, 6});
    Json small = studyJson("small.json");
    small["recipes"][0]["count"] = 3;
    small["recipes"][1]["count"] = 4;
    variants.push_back({small, 30});
    int checked = 0;
    double tightest = 1e300;
    for (const auto& variant : variants)
    {
        const Study study = parseStudy(variant.json, "variant.json");
        LaunchOrder order;
        for (std::size_t r = 0; r < study.recipes.size(); ++r)
            order.insert(order.end(), static_cast<std::size_t>(study.recipes[r].count), static_cast<int>(r));
        for (std::uint64_t index = 0; index < layoutCount(study); ++index)
        {
            const Tool tool(study, layoutAt(study, index));
            const double bound = lowerBound(tool).value;
            for (int k = 0; k < variant.orders; ++k)
            {
                std::shuffle(order.begin(), order.end(), rng);
                for (const DispatchRule rule :
                     {DispatchRule::RouteOrder, DispatchRule::EarliestReady, DispatchRule::LaunchOrder})
                {
                    const SimulationResult sim = simulate(tool, order, rule, false);
                    if (sim.deadlocked)
                        continue;
                    ++checked;
                    EXPECT_GE(sim.lotTime, bound - 1e-9) << study.name << " layout " << index;
                    tightest = std::min(tightest, (sim.lotTime - bound) / bound);
                }
            }
        }
    }
    EXPECT_GT(checked, 1000);
    std::printf("lower bound checked against %d simulated lots, least relative gap %.4f\n", checked, tightest);
}

TEST(Cluster, RunOutputHasTheResultFieldsAndNoNaN)
{
    const Study study = parseStudy(studyJson("small.json"), "small.json");
    Progress progress;
    const RunOutput output = makeRunOutput(study, runStudy(study, progress, 1));
    const Json& layouts = output.result["layouts"];
    ASSERT_EQ(layouts.size(), 2u);
    for (const auto& layout : layouts)
    {
        for (const char* key : {"min_lot_time", "max_lot_time", "best_order", "worst_order", "lower_bound",
                                "histogram", "gantt"})
            EXPECT_TRUE(layout.contains(key)) << key;
        EXPECT_EQ(layout["best_order"].size(), 4u);
        EXPECT_FALSE(layout["gantt"]["best"].empty());
        const auto& event = layout["gantt"]["worst"][0];
        for (const char* key : {"resource", "wafer", "type", "kind", "start", "end"})
            EXPECT_TRUE(event.contains(key)) << key;
        EXPECT_EQ(layout["histogram"]["edges"].size(), layout["histogram"]["counts"].size() + 1);
    }
    EXPECT_EQ(output.result.dump().find("NaN"), std::string::npos);
    EXPECT_EQ(output.result.dump().find("null"), std::string::npos);
    for (const auto& figure : output.figures)
        for (const auto& series : figure.series)
            for (double y : series.y)
                EXPECT_TRUE(std::isfinite(y)) << figure.id;
    EXPECT_EQ(output.tables.front().rows.size(), 2u);
    bool listsOmega = false;
    for (const auto& [key, value] : output.parameters)
        listsOmega |= value.find("ω =") != std::string::npos;
    EXPECT_TRUE(listsOmega);

    const Domain cluster = domain();
    EXPECT_EQ(cluster.id, "cluster");
    ASSERT_NE(findCommand(cluster, "search-layout"), nullptr);
    CommandInput in;
    in.path = "small.json";
    in.study = studyJson("small.json");
    const RunOutput search = findCommand(cluster, "search-layout")->run(in, progress);
    EXPECT_TRUE(search.result["found"].get<bool>());
    EXPECT_GE(search.result["gap_to_bound"].get<double>(), 0.0);
}
