// Launch-schedule search: all distinct orders of the lot (every order simulated, or the
// prefix tree of ordersearch.h, or its branch and bound), or random-restart local search
// when there are more than schedule_search.exhaustive_limit; and the layouts of the
// layout search (module permutations over their ports; the search is layoutsearch.h).
//
// Determinism: every order and every restart is evaluated independently and results are
// combined by (lot time, index), so the outcome does not depend on the thread count.
#pragma once

#include "cluster/model.h"
#include "cluster/simulation.h"
#include "common/progress.h"

#include <cstdint>
#include <vector>

namespace verstak::cluster {

/// Wafers per recipe in the lot (Study::recipes order).
std::vector<int> lotCounts(const Study& study);
/// Number of distinct launch orders (multinomial coefficient), saturating at UINT64_MAX.
std::uint64_t countOrders(const std::vector<int>& counts);
/// All distinct launch orders in lexicographic order (recipe indices).
std::vector<LaunchOrder> allOrders(const std::vector<int>& counts);

struct Histogram
{
    std::vector<double> edges;          ///< bins + 1 edges
    std::vector<std::int64_t> counts;   ///< per bin; the last bin includes its upper edge
};

struct OrderSearchResult
{
    bool exhaustive = true;             ///< every order covered (simulated or cut by a bound)
    std::string method;                 ///< exhaustive, prefix_tree, branch_and_bound, local_search
    std::uint64_t ordersTotal = 0;      ///< distinct orders of the lot
    std::int64_t evaluated = 0;         ///< complete orders simulated
    std::int64_t deadlocked = 0;        ///< of those, lots that deadlocked
    std::uint64_t ordersPruned = 0;     ///< branch and bound: orders below the cut prefixes
    std::int64_t nodes = 0;             ///< prefix tree: prefixes simulated
    std::int64_t prunedNodes = 0;       ///< branch and bound: prefixes cut
    std::int64_t steps = 0;             ///< simulation steps (events) in all
    LaunchOrder best, worst;
    Ticks bestTicks = 0, worstTicks = 0;
    double bestTime = 0.0, worstTime = 0.0;
    /// All orders (exhaustive, prefix tree): lot times of every order. Local search: of
    /// the random restart points (a uniform sample of orders). Branch and bound: empty.
    /// Deadlocked orders are not in it.
    Histogram histogram;
};

/// Threads for a search: `requested` if > 0, else schedule_search.threads, else all.
int searchThreads(const Study& study, int requested);

/// Search launch orders of the study's lot on `tool`. threads ≤ 0: the study's setting
/// (0 there = all hardware threads). Throws DeadlockError if every evaluated order
/// deadlocks (with the state of the first), Cancelled when cancelled.
OrderSearchResult searchOrders(const Tool& tool, Progress& progress, int threads = -1);

/// Layouts of the layout search: permutation `index` (Lehmer code, 0 = the base layout)
/// of the movable modules over the ports they have in the base layout.
std::uint64_t layoutCount(const Study& study);
Layout layoutAt(const Study& study, std::uint64_t index);

} // namespace verstak::cluster
