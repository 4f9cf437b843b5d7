// Cluster: the search over launch orders — the prefix tree (shared prefix simulation)
// and its branch and bound — against the exhaustive reference (every order simulated
// from the start), on the article's four layouts and on random layouts; the prefix
// bounds against every completion of random prefixes.
#include "cluster/ordersearch.h"
#include "cluster/search.h"
#include "cluster/study.h"

#include <gtest/gtest.h>

#include <random>

using namespace verstak;
using namespace verstak::cluster;

namespace {

Json articleJson(int type1 = 8, int type2 = 7)
{
    Json json = loadJsonFile(std::string(VERSTAK_SOURCE_DIR) + "/resources/studies/cluster/article.json");
    json["recipes"][0]["count"] = type1;
    json["recipes"][1]["count"] = type2;
    // Every module movable: layoutAt() then reaches any of the 10! assignments.
    json["layout_search"]["movable_modules"] = Json::parse(R"(["1","2","3","4","5","6","7","8","9","10"])");
    return json;
}

OrderSearchResult search(const Study& base, const Layout& layout, OrderMethod method)
{
    Study study = base;
    study.scheduleSearch.method = method;
    const Tool tool(study, layout);
    Progress progress;
    return searchOrders(tool, progress, 1);
}

void expectSameAnswer(const OrderSearchResult& reference, const OrderSearchResult& other, const std::string& what)
{
    EXPECT_EQ(other.bestTicks, reference.bestTicks) << what;
    EXPECT_EQ(other.worstTicks, reference.worstTicks) << what;
    EXPECT_EQ(other.best, reference.best) << what;
    EXPECT_EQ(other.worst, reference.worst) << what;
    EXPECT_EQ(other.deadlocked, reference.deadlocked) << what;
}

} // namespace

TEST(ClusterOrders, PrefixTreeGivesTheLotTimeOfEveryOrder)
{
    const Study study = parseStudy(articleJson(4, 3), "article.json");
    for (const auto& layout : study.layouts)
    {
        const Tool tool(study, layout);
        OrderTreeOptions options;
        options.prune = false;
        options.collectTimes = true;
        Progress progress;
        const OrderTreeResult tree = searchOrderTree(tool, options, progress);
        const std::vector<LaunchOrder> orders = allOrders(lotCounts(study));
        ASSERT_EQ(tree.times.size(), orders.size());
        std::int64_t steps = 0;
        for (std::size_t i = 0; i < orders.size(); ++i)
        {
            const SimulationResult sim = simulate(tool, orders[i]);
            EXPECT_EQ(tree.times[i], sim.lotTicks) << layout.name << " order " << i;
            steps += sim.steps;
        }
        EXPECT_LT(tree.steps, steps); // the shared prefixes are simulated once
    }
}

TEST(ClusterOrders, BranchAndBoundEqualsExhaustiveOnTheArticleLayouts)
{
    const Study study = parseStudy(articleJson(), "article.json");
    for (const auto& layout : study.layouts)
    {
        const OrderSearchResult exhaustive = search(study, layout, OrderMethod::Exhaustive);
        const OrderSearchResult tree = search(study, layout, OrderMethod::PrefixTree);
        const OrderSearchResult bnb = search(study, layout, OrderMethod::BranchAndBound);
        ASSERT_EQ(exhaustive.evaluated, 6435);
        expectSameAnswer(exhaustive, tree, layout.name + " prefix tree");
        expectSameAnswer(exhaustive, bnb, layout.name + " branch and bound");
        EXPECT_EQ(tree.histogram.counts, exhaustive.histogram.counts) << layout.name;
        EXPECT_LT(tree.steps, exhaustive.steps) << layout.name;
        EXPECT_LE(bnb.steps, tree.steps) << layout.name;
        EXPECT_EQ(static_cast<std::uint64_t>(bnb.evaluated) + bnb.ordersPruned, 6435u) << layout.name;

        // The best order alone (as the layout search asks): far fewer events.
        OrderTreeOptions minOnly;
        minOnly.wantMax = false;
        Progress progress;
        const OrderTreeResult best = searchOrderTree(Tool(study, layout), minOnly, progress);
        EXPECT_EQ(best.bestTicks, exhaustive.bestTicks) << layout.name;
        EXPECT_EQ(best.best, exhaustive.best) << layout.name;
        EXPECT_LT(best.steps * 3, exhaustive.steps) << layout.name;
        std::printf("%s: events exhaustive %lld, prefix tree %lld, branch and bound (min and max) %lld, "
                    "best only %lld (%lld of 6435 orders simulated)\n",
                    layout.name.c_str(), static_cast<long long>(exhaustive.steps), static_cast<long long>(tree.steps),
                    static_cast<long long>(bnb.steps), static_cast<long long>(best.steps),
                    static_cast<long long>(best.orders));
    }
}

TEST(ClusterOrders, BranchAndBoundEqualsExhaustiveOnRandomLayoutsAndRules)
{
    std::mt19937_64 rng(15);
    for (const DispatchRule rule : {DispatchRule::RouteOrder, DispatchRule::EarliestReady, DispatchRule::LaunchOrder})
    {
        Study study = parseStudy(articleJson(5, 4), "article.json");
        study.simulation.dispatch = rule;
        for (int k = 0; k < 5; ++k)
        {
            const Layout layout = layoutAt(study, rng() % layoutCount(study));
            const OrderSearchResult exhaustive = search(study, layout, OrderMethod::Exhaustive);
            const std::string what = layout.name + " " + dispatchRuleId(rule);
            expectSameAnswer(exhaustive, search(study, layout, OrderMethod::BranchAndBound), what);
            expectSameAnswer(exhaustive, search(study, layout, OrderMethod::PrefixTree), what);
            OrderTreeOptions minOnly;
            minOnly.wantMax = false;
            Progress progress;
            const OrderTreeResult best = searchOrderTree(Tool(study, layout), minOnly, progress);
            if (exhaustive.deadlocked < exhaustive.evaluated)
            {
                EXPECT_EQ(best.bestTicks, exhaustive.bestTicks) << what;
                EXPECT_EQ(best.best, exhaustive.best) << what;
            }
        }
    }
}

TEST(ClusterOrders, AnOutsideCutoffReportsOnlyStrictlyBetterOrders)
{
    const Study study = parseStudy(articleJson(4, 4), "article.json");
    const Tool tool(study, study.layouts[2]);
    const OrderSearchResult exhaustive = search(study, study.layouts[2], OrderMethod::Exhaustive);
    Progress progress;
    OrderTreeOptions options;
    options.wantMax = false;
    options.minCutoff = exhaustive.bestTicks;
    EXPECT_FALSE(searchOrderTree(tool, options, progress).foundBest); // a tie is not better
    options.minCutoff = exhaustive.bestTicks + 1;
    const OrderTreeResult found = searchOrderTree(tool, options, progress);
    ASSERT_TRUE(found.foundBest);
    EXPECT_EQ(found.best, exhaustive.best);
}

TEST(ClusterOrders, PrefixBoundsHoldForEveryCompletion)
{
    // Random layouts, random prefixes: the lower bound is ≤ and the upper bound ≥ the lot
    // time of every completion of the prefix (all of them, simulated from the start).
    std::mt19937_64 rng(2024);
    int checked = 0;
    for (const auto& [type1, type2] : std::vector<std::pair<int, int>>{{4, 3}, {3, 3}, {5, 2}})
    {
        const Study study = parseStudy(articleJson(type1, type2), "article.json");
        const std::vector<LaunchOrder> orders = allOrders(lotCounts(study));
        for (int k = 0; k < 4; ++k)
        {
            const Tool tool(study, layoutAt(study, rng() % layoutCount(study)));
            const std::size_t length = rng() % static_cast<std::size_t>(type1 + type2);
            const LaunchOrder& pick = orders[rng() % orders.size()];
            const LaunchOrder prefix(pick.begin(), pick.begin() + static_cast<std::ptrdiff_t>(length));
            LotSimulator sim(tool, study.simulation.dispatch, type1 + type2);
            std::vector<int> remaining = lotCounts(study);
            LotSimulator::Status status = sim.advance();
            for (const int r : prefix)
            {
                ASSERT_EQ(status, LotSimulator::Status::NeedsType);
                sim.launch(r);
                --remaining[static_cast<std::size_t>(r)];
                status = sim.advance();
            }
            if (status != LotSimulator::Status::NeedsType)
                continue;
            const Ticks low = sim.lowerBound(remaining), high = sim.upperBound(remaining);
            for (const LaunchOrder& order : orders)
            {
                if (!std::equal(prefix.begin(), prefix.end(), order.begin()))
                    continue;
                const SimulationResult lot = simulate(tool, order);
                if (lot.deadlocked)
                    continue;
                ++checked;
                EXPECT_LE(low, lot.lotTicks) << tool.layout().name << " prefix " << length;
                EXPECT_GE(high, lot.lotTicks) << tool.layout().name << " prefix " << length;
            }
        }
    }
    EXPECT_GT(checked, 50);
}
