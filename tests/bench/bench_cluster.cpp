// bench_cluster: speed of the cluster domain's discrete-event simulation and of the
// exhaustive launch-order search on the article's lot (8 + 7 wafers, C(15,7) = 6435
// orders), plus the lot times it finds for the article's four layouts.
//
//   bench_cluster [--repeats N]
//
// Rows: single-core simulated lots per second (every order once, one thread); wall time
// of searchOrders over all 6435 orders of layout 1 with 1 and 2 threads (best of N,
// default 3); then per layout min/max lot time, lower bound and the article's values;
// then per layout the events of the exhaustive reference, the prefix tree and the branch
// and bound for the best order; then the layout search (one thread): layouts/s.
#include "cluster/layoutsearch.h"
#include "cluster/ordersearch.h"
#include "cluster/run.h"
#include "cluster/search.h"
#include "cluster/simulation.h"
#include "cluster/study.h"
#include "common/progress.h"
#include "io/json.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <random>
#include <string>
#include <utility>
#include <vector>

using namespace verstak;
using namespace verstak::cluster;

namespace {

double secondsSince(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

} // namespace

int main(int argc, char** argv)
{
    int repeats = 3;
    for (int i = 1; i + 1 < argc; ++i)
        if (std::strcmp(argv[i], "--repeats") == 0)
            repeats = std::max(1, std::atoi(argv[i + 1]));
    try
    {
        const std::string path = std::string(VERSTAK_SOURCE_DIR) + "/resources/studies/cluster/article.json";
        Study study = parseStudy(loadJsonFile(path), path);
        study.scheduleSearch.method = OrderMethod::Exhaustive; // the reference, over the threads
        const Tool tool(study, study.layouts[0]);
        const auto orders = allOrders(lotCounts(study));

        auto start = std::chrono::steady_clock::now();
        double checksum = 0.0;
        std::int64_t steps = 0;
        for (const auto& order : orders)
        {
            const SimulationResult sim = simulate(tool, order);
            checksum += sim.lotTime;
            steps += sim.steps;
        }
        const double serial = secondsSince(start);
        std::printf("# case, value, unit\n");
        std::printf("simulated lots per second (1 core), %.0f, lots/s\n", static_cast<double>(orders.size()) / serial);
        std::printf("simulation steps per second (1 core), %.3g, steps/s\n", static_cast<double>(steps) / serial);
        std::printf("mean lot time (checksum), %.6f, s\n", checksum / static_cast<double>(orders.size()));

        for (const int threads : {1, 2})
        {
            double best = 1e300;
            Progress progress;
            for (int r = 0; r < repeats; ++r)
            {
                start = std::chrono::steady_clock::now();
                const OrderSearchResult result = searchOrders(tool, progress, threads);
                best = std::min(best, secondsSince(start));
                if (result.evaluated != static_cast<std::int64_t>(orders.size()))
                    throw std::runtime_error("search did not evaluate every order");
            }
            std::printf("all %zu orders of layout 1, %d thread%s, %.4f, s\n", orders.size(), threads,
                        threads == 1 ? "" : "s", best);
        }

        const double article[4][2] = {{1311.94, 1508.14}, {1396.07, 1878.46}, {1343.56, 1656.40}, {1391.12, 1850.89}};
        std::printf("# layout, min lot time s, max lot time s, lower bound s, article min s, article max s\n");
        for (std::size_t i = 0; i < study.layouts.size(); ++i)
        {
            const Tool layoutTool(study, study.layouts[i]);
            Progress progress;
            const OrderSearchResult result = searchOrders(layoutTool, progress, 0);
            std::printf("%s, %.3f, %.3f, %.3f, %.2f, %.2f\n", study.layouts[i].name.c_str(), result.bestTime,
                        result.worstTime, lowerBound(layoutTool).value, i < 4 ? article[i][0] : 0.0,
                        i < 4 ? article[i][1] : 0.0);
        }

        // The launch-order search of each layout three ways: every order from the start
        // (the reference), the prefix tree (shared prefixes), and branch and bound for the
        // best order alone (as the layout search runs it) — events and wall time.
        std::printf("# layout, method, orders simulated, orders cut, simulation events, wall s, events vs exhaustive\n");
        for (std::size_t i = 0; i < study.layouts.size(); ++i)
        {
            const Tool layoutTool(study, study.layouts[i]);
            Progress progress;
            std::int64_t reference = 0;
            for (const auto& [name, method] : std::vector<std::pair<const char*, OrderMethod>>{
                     {"exhaustive", OrderMethod::Exhaustive}, {"prefix tree", OrderMethod::PrefixTree}})
            {
                Study variant = study;
                variant.scheduleSearch.method = method;
                const Tool variantTool(variant, variant.layouts[i]);
                start = std::chrono::steady_clock::now();
                const OrderSearchResult r = searchOrders(variantTool, progress, 1);
                const double wall = secondsSince(start);
                reference = reference ? reference : r.steps;
                std::printf("%zu, %s, %lld, %llu, %lld, %.3f, %.3f\n", i + 1, name, static_cast<long long>(r.evaluated),
                            static_cast<unsigned long long>(r.ordersPruned), static_cast<long long>(r.steps), wall,
                            static_cast<double>(r.steps) / static_cast<double>(reference));
            }
            OrderTreeOptions minOnly;
            minOnly.wantMax = false;
            start = std::chrono::steady_clock::now();
            const OrderTreeResult best = searchOrderTree(layoutTool, minOnly, progress);
            const double wall = secondsSince(start);
            std::printf("%zu, branch and bound (best only), %lld, %llu, %lld, %.3f, %.3f\n", i + 1,
                        static_cast<long long>(best.orders), static_cast<unsigned long long>(best.ordersPruned),
                        static_cast<long long>(best.steps), wall,
                        static_cast<double>(best.steps) / static_cast<double>(reference));
        }

        // Layout search in this process, one thread (scripts/bench-cluster-mpi: processes):
        // modules 1, 3, 6, 7 movable (24 layouts) and five modules (120).
        std::printf("# layout search, layouts, searched, cut by bound, wall s, layouts/s, best lot time s\n");
        for (const auto& [label, movable] : std::vector<std::pair<std::string, const char*>>{
                 {"4 movable (1 3 6 7)", R"(["1","3","6","7"])"}, {"5 movable (1 3 5 7 8)", R"(["1","3","5","7","8"])"}})
        {
            Json json = loadJsonFile(path);
            json["layout_search"]["movable_modules"] = Json::parse(movable);
            json["schedule_search"]["threads"] = 1;
            CommandInput in;
            in.path = path;
            in.study = json;
            in.options = {{"threads", "1"}};
            Progress progress;
            const Domain cluster = domain(); // findCommand points into it: keep it alive
            const Command* search = findCommand(cluster, "search-layout");
            start = std::chrono::steady_clock::now();
            const RunOutput out = search->run(in, progress);
            const double wall = secondsSince(start);
            const double layouts = out.result["layouts_total"].get<double>();
            std::printf("%s, %.0f, %lld, %lld, %.2f, %.2f, %.3f\n", label.c_str(), layouts,
                        out.result["searched"].get<long long>(), out.result["cut_by_bound"].get<long long>(), wall,
                        layouts / wall, out.result["best_lot_time"].get<double>());
        }
    }
    catch (const std::exception& error)
    {
        std::fprintf(stderr, "bench_cluster: %s\n", error.what());
        return 1;
    }
    // Projection of the full 10! search from measured rates: the local search's
    // incumbent over all ten modules, then a uniform sample of layouts searched against it
    // as the exhaustive pass does (the article's tool has no symmetry, so every layout is
    // searched; a better incumbent found on the way only cuts more).
    try
    {
        const std::string path = std::string(VERSTAK_SOURCE_DIR) + "/resources/studies/cluster/article.json";
        Json json = loadJsonFile(path);
        json["layout_search"]["movable_modules"] = Json::parse(R"(["1","2","3","4","5","6","7","8","9","10"])");
        const Study study = parseStudy(json, path);
        Progress progress;
        auto start = std::chrono::steady_clock::now();
        const LayoutHeuristic h = layoutLocalSearch(study, progress, 1);
        const double heuristicWall = secondsSince(start);
        const TimeBase timeBase = studyTimeBase(study);
        std::mt19937_64 rng(20240615);
        constexpr int samples = 200;
        int cut = 0;
        std::int64_t steps = 0;
        start = std::chrono::steady_clock::now();
        for (int k = 0; k < samples; ++k)
        {
            const LayoutEvaluation e = evaluateLayout(study, timeBase, rng() % layoutCount(study), h.best, progress);
            cut += e.cutByBound;
            steps += e.tree.steps;
        }
        const double perLayout = secondsSince(start) / samples;
        const double total = perLayout * static_cast<double>(layoutCount(study));
        std::printf("# full search, 10! layouts: incumbent %.3f s (base %.3f s, %lld layouts, %.1f s), sample %d layouts: "
                    "%.1f ms/layout, %d cut by bound, %.0f events/layout\n",
                    timeBase.seconds(h.best.ticks), timeBase.seconds(h.base.ticks),
                    static_cast<long long>(h.layoutsSearched), heuristicWall, samples, perLayout * 1e3, cut,
                    static_cast<double>(steps) / samples);
        std::printf("# cores, projected wall h for all 3628800 layouts\n");
        for (const int cores : {1, 2, 16, 64, 256, 1024})
            std::printf("%d, %.2f\n", cores, total / cores / 3600.0);
    }
    catch (const std::exception& error)
    {
        std::fprintf(stderr, "bench_cluster: %s\n", error.what());
        return 1;
    }
    return 0;
}
