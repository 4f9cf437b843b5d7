// Cluster layout search: the incumbent, symmetry reduction, bounds and parts against a
// brute force (every layout, every launch order simulated from the start), and the
// search-layout command's parts against its one-process run.
#include "cluster/layoutsearch.h"
#include "cluster/run.h"
#include "cluster/search.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

using namespace verstak;
using namespace verstak::cluster;

namespace {

Json articleJson(int type1, int type2)
{
    Json json = loadJsonFile(std::string(VERSTAK_SOURCE_DIR) + "/resources/studies/cluster/article.json");
    json["recipes"][0]["count"] = type1;
    json["recipes"][1]["count"] = type2;
    json["schedule_search"]["method"] = "exhaustive";
    return json;
}

/// One 8-port ring: input at 0 (the robot's home), output at 4, so the reflection
/// p → −p mod 8 keeps both; six movable modules, of which D, E, F are never visited.
Json mirrorJson()
{
    return Json::parse(R"({
      "verstak": 1, "domain": "cluster", "name": "mirror ring",
      "tool": {"clusters": [{"id": "C1", "ports": 8, "robot": {"arms": 2, "omega_rad_s": 1.5707963267948966,
                                                                "pick_s": 1, "place_s": 1, "home_port": 0}}],
               "links": [], "input": {"cluster": "C1", "port": 0}, "output": {"cluster": "C1", "port": 4}},
      "modules": ["A", "B", "C", "D", "E", "F"],
      "layouts": [{"name": "base", "assignment": {"A": {"cluster": "C1", "port": 1}, "B": {"cluster": "C1", "port": 2},
        "C": {"cluster": "C1", "port": 3}, "D": {"cluster": "C1", "port": 5}, "E": {"cluster": "C1", "port": 6},
        "F": {"cluster": "C1", "port": 7}}}],
      "recipes": [{"type": "1", "count": 2, "route": [{"module": "A", "duration_s": 7}, {"module": "B", "duration_s": 9}]},
                  {"type": "2", "count": 2, "route": [{"module": "C", "duration_s": 4}, {"module": "A", "duration_s": 3}]}],
      "simulation": {"dispatch": "route_order", "max_events": 100000},
      "schedule_search": {"method": "exhaustive", "exhaustive_limit": 1000, "threads": 1, "seed": 1, "restarts": 2,
                          "local_search_evaluations": 5, "histogram_bins": 5},
      "layout_search": {"movable_modules": ["A", "B", "C", "D", "E", "F"], "base_layout": 0,
                        "local_search_layouts": 20}})");
}

/// Every layout's best order by the exhaustive reference: the best (time, index).
Incumbent bruteForce(const Study& study, std::vector<Ticks>* perLayout = nullptr)
{
    Incumbent best;
    Progress progress;
    for (std::uint64_t i = 0; i < layoutCount(study); ++i)
    {
        const Tool tool(study, layoutAt(study, i));
        try
        {
            const OrderSearchResult r = searchOrders(tool, progress, 1);
            const Incumbent here{true, r.bestTicks, i, r.best};
            if (perLayout)
                perLayout->push_back(r.bestTicks);
            if (beats(here, best))
                best = here;
        }
        catch (const DeadlockError&)
        {
            if (perLayout)
                perLayout->push_back(-1);
        }
    }
    return best;
}

LayoutSearchResult searchAll(const Study& study, std::uint64_t partSize)
{
    Progress progress;
    const LayoutHeuristic heuristic = layoutLocalSearch(study, progress, 1);
    std::vector<LayoutPart> parts;
    const std::uint64_t total = layoutCount(study);
    for (std::uint64_t first = 0; first < total; first += partSize)
        parts.push_back(searchLayoutPart(study, first, std::min(total, first + partSize), heuristic.best, true, progress));
    return mergeLayoutParts(study, heuristic, 0, total, parts);
}

} // namespace

TEST(ClusterLayouts, IndexRoundTrip)
{
    Json json = articleJson(2, 2);
    json["layout_search"]["movable_modules"] = Json::parse(R"(["1","2","3","4","5","6","7","8","9","10"])");
    const Study study = parseStudy(json, "article.json");
    std::mt19937_64 rng(7);
    for (int k = 0; k < 200; ++k)
    {
        const std::uint64_t index = rng() % layoutCount(study);
        EXPECT_EQ(layoutIndexOf(study, layoutAt(study, index).modulePorts), index);
    }
    EXPECT_EQ(layoutIndexOf(study, study.layouts[0].modulePorts), 0u);
}

TEST(ClusterLayouts, SearchEqualsBruteForceOnTheArticlesFourModules)
{
    // Modules 1, 3, 6, 7 movable (24 layouts, the article's four among them), 4 + 3 wafers.
    const Study study = parseStudy(articleJson(4, 3), "article.json");
    std::vector<Ticks> perLayout;
    const Incumbent truth = bruteForce(study, &perLayout);
    for (const std::uint64_t partSize : {1u, 5u, 24u})
    {
        const LayoutSearchResult search = searchAll(study, partSize);
        ASSERT_TRUE(search.best.found);
        EXPECT_TRUE(search.complete);
        EXPECT_EQ(search.best.ticks, truth.ticks) << partSize;
        EXPECT_EQ(search.best.index, truth.index) << partSize;
        EXPECT_EQ(search.best.order, truth.order) << partSize;
        EXPECT_EQ(search.totals.symmetric, 0); // this tool has no symmetry
        EXPECT_EQ(search.totals.cutByBound + search.totals.searched, 24);
        // Every layout cut by its bound or found no better is no better than the best.
        for (const LayoutRecord& r : search.records)
        {
            const Ticks t = perLayout[static_cast<std::size_t>(r.index)];
            if (t < 0)
                continue;
            EXPECT_GE(t, r.bound) << r.index;
            if (r.status == LayoutRecord::Status::Improved)
            {
                EXPECT_EQ(r.ticks, t) << r.index;
            }
            EXPECT_GE(t, search.best.ticks) << r.index;
        }
        EXPECT_LE(search.layoutFreeBound, *std::min_element(perLayout.begin(), perLayout.end()));
    }
    // The local search starts at the base layout and never ends worse.
    Progress progress;
    const LayoutHeuristic h = layoutLocalSearch(study, progress, 2);
    EXPECT_EQ(h.base.ticks, perLayout[0]);
    EXPECT_LE(h.best.ticks, h.base.ticks);
    EXPECT_EQ(h.best.ticks, perLayout[static_cast<std::size_t>(h.best.index)]);
    const LayoutHeuristic one = layoutLocalSearch(study, progress, 1);
    EXPECT_EQ(one.best.index, h.best.index); // threads do not change it
    EXPECT_EQ(one.path, h.path);
}

TEST(ClusterLayouts, SymmetricToolSearchesOneLayoutPerOrbit)
{
    const Study study = parseStudy(mirrorJson(), "mirror.json");
    const LayoutSymmetries symmetries(study);
    EXPECT_EQ(symmetries.groupOrder(), 2u * 6u); // the mirror × exchanges of D, E, F
    std::vector<Ticks> perLayout;
    const Incumbent truth = bruteForce(study, &perLayout);
    // The claim behind the reduction: mirrored layouts, and layouts that differ only in
    // where D, E, F stand, have the same best lot time.
    std::uint64_t canonical = 0;
    for (std::uint64_t i = 0; i < layoutCount(study); ++i)
    {
        canonical += symmetries.isCanonical(study, i);
        Layout mirrored = layoutAt(study, i);
        for (auto& p : mirrored.modulePorts)
            p.port = (8 - p.port) % 8;
        std::swap(mirrored.modulePorts[3], mirrored.modulePorts[4]);
        const std::uint64_t j = layoutIndexOf(study, mirrored.modulePorts);
        EXPECT_EQ(perLayout[static_cast<std::size_t>(i)], perLayout[static_cast<std::size_t>(j)]) << i << " vs " << j;
    }
    EXPECT_EQ(canonical, 720u / 12u); // no layout is its own mirror: every orbit has 12
    const LayoutSearchResult search = searchAll(study, 50);
    EXPECT_EQ(static_cast<std::uint64_t>(search.totals.symmetric), 720u - canonical);
    EXPECT_EQ(search.best.ticks, truth.ticks);
    EXPECT_EQ(search.best.index, truth.index); // the smallest index of the best orbit
}

TEST(ClusterLayouts, CommandPartsInAnyOrderEqualTheOneProcessRun)
{
    // The route of verstak-cli under mpirun: prepare once, parts dealt out in any order
    // to any process, JSON in between, merged in part order at rank 0.
    const Domain cluster = domain();
    const Command* search = findCommand(cluster, "search-layout");
    ASSERT_NE(search, nullptr);
    ASSERT_TRUE(search->runPart && search->mergeParts && search->partCount && search->prepare);
    CommandInput in;
    in.path = "article.json";
    in.study = articleJson(3, 3);
    in.options = {{"first", "2"}, {"count", "17"}, {"threads", "2"}};
    Progress progress;
    const RunOutput whole = search->run(in, progress);
    const int parts = search->partCount(in);
    EXPECT_EQ(parts, 17);
    CommandInput worker = in;
    worker.prepared = Json::parse(search->prepare(in, progress).dump());
    std::vector<int> order(static_cast<std::size_t>(parts));
    for (int p = 0; p < parts; ++p)
        order[static_cast<std::size_t>(p)] = parts - 1 - p;
    std::vector<Json> results(static_cast<std::size_t>(parts));
    for (const int p : order)
        results[static_cast<std::size_t>(p)] = Json::parse(search->runPart(worker, p, parts, progress).dump());
    const RunOutput merged = search->mergeParts(worker, results);
    EXPECT_EQ(merged.result.dump(), whole.result.dump());
    EXPECT_EQ(whole.result["range"], Json::parse("[2, 19]"));
    EXPECT_EQ(whole.result["layouts"].size(), 17u);
    EXPECT_FALSE(whole.result["complete"].get<bool>());
    EXPECT_TRUE(whole.result.contains("remaining_gap"));
}
