// bench_cluster: speed of the cluster domain's discrete-event simulation and of the
// exhaustive launch-order search on the article's lot (8 + 7 wafers, C(15,7) = 6435
// orders), plus the lot times it finds for the article's four layouts.
//
//   bench_cluster [--repeats N]
//
// Rows: single-core simulated lots per second (every order once, one thread); wall time
// of searchOrders over all 6435 orders of layout 1 with 1 and 2 threads (best of N,
// default 3); then per layout min/max lot time, lower bound and the article's values;
// then the layout search: layouts/s, layouts pruned by the bound, the bound's gap.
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
        const Study study = parseStudy(loadJsonFile(path), path);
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
            std::printf("%s, %.2f, %.2f, %.2f, %.2f, %.2f\n", study.layouts[i].name.c_str(), result.bestTime,
                        result.worstTime, lowerBound(layoutTool).value, i < 4 ? article[i][0] : 0.0,
                        i < 4 ? article[i][1] : 0.0);
        }

        // Layout search over all permutations of the movable modules: layouts per second
        // in this process (the MPI scaling is scripts/bench-cluster-mpi), how many layouts
        // the lower bound prunes, and how far below the best lot time it stays.
        std::printf("# layout search, layouts, pruned, wall s, layouts/s, bound gap min %%, mean %%, max %%\n");
        for (const auto& [label, lot] : std::vector<std::pair<std::string, std::pair<int, int>>>{
                 {"article lot 8 + 7", {8, 7}}, {"lot 2 + 0", {2, 0}}})
        {
            Json json = loadJsonFile(path);
            json["recipes"][0]["count"] = lot.first;
            json["recipes"][1]["count"] = lot.second;
            const Study variant = parseStudy(json, path);
            Progress progress;
            start = std::chrono::steady_clock::now();
            const LayoutSearchResult search = searchLayouts(variant, 0, layoutCount(variant), progress, 0);
            const double wall = secondsSince(start);
            double low = 1e300, high = 0.0, sum = 0.0;
            int gaps = 0;
            for (const auto& record : search.records)
                if (record.evaluated && !record.deadlocked)
                {
                    const double gap = 100.0 * (record.bestTime - record.lowerBound) / record.lowerBound;
                    low = std::min(low, gap);
                    high = std::max(high, gap);
                    sum += gap;
                    ++gaps;
                }
            std::printf("%s, %zu, %lld, %.3f, %.2f, %.2f, %.2f, %.2f\n", label.c_str(), search.records.size(),
                        static_cast<long long>(search.pruned), wall, static_cast<double>(search.records.size()) / wall,
                        low, sum / std::max(1, gaps), high);
        }
    }
    catch (const std::exception& error)
    {
        std::fprintf(stderr, "bench_cluster: %s\n", error.what());
        return 1;
    }
    return 0;
}
