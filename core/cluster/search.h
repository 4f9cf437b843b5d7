// Launch-schedule search (all distinct orders of the lot, or random-restart local search
// when there are more than schedule_search.exhaustive_limit) and layout search (module
// permutations over their ports with lower-bound pruning, splittable by index range).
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
    bool exhaustive = true;
    std::uint64_t ordersTotal = 0;      ///< distinct orders of the lot
    std::int64_t evaluated = 0;         ///< simulations run
    std::int64_t deadlocked = 0;        ///< of those, lots that deadlocked
    LaunchOrder best, worst;
    double bestTime = 0.0, worstTime = 0.0;
    /// Exhaustive: lot times of all orders. Heuristic: of the random restart points (a
    /// uniform sample of orders). Deadlocked orders are not in it.
    Histogram histogram;
};

/// Search launch orders of the study's lot on `tool`. threads ≤ 0: the study's setting
/// (0 there = all hardware threads). Throws DeadlockError if every evaluated order
/// deadlocks (with the state of the first), Cancelled when cancelled.
OrderSearchResult searchOrders(const Tool& tool, Progress& progress, int threads = -1);

/// Layouts of the layout search: permutation `index` (Lehmer code, 0 = the base layout)
/// of the movable modules over the ports they have in the base layout.
std::uint64_t layoutCount(const Study& study);
Layout layoutAt(const Study& study, std::uint64_t index);

struct LayoutRecord
{
    std::uint64_t index = 0;
    double lowerBound = 0.0;
    bool evaluated = false;             ///< false: pruned (bound > the base layout's lot time)
    bool deadlocked = false;            ///< every order deadlocked
    double bestTime = 0.0;              ///< evaluated, not deadlocked
};

struct LayoutSearchResult
{
    std::uint64_t first = 0, end = 0;   ///< searched index range [first, end)
    bool found = false;                 ///< some layout in the range can finish the lot
    std::uint64_t bestIndex = 0;
    Layout bestLayout;
    double bestTime = 0.0;
    double bestLowerBound = 0.0;        ///< the bound of the best layout
    LaunchOrder bestOrder;
    double minLowerBound = 0.0;         ///< min bound over the range: no layout in it beats this
    double pruneAbove = 0.0;            ///< the base layout's best lot time (∞ if it deadlocks)
    std::int64_t evaluated = 0, pruned = 0, deadlocked = 0;
    std::vector<LayoutRecord> records;  ///< every layout of the range, in index order
};

/// Branch and bound over layout indices [first, end): compute the lower bound, skip a
/// layout whose bound exceeds the base layout's (index 0) best lot time, else search its
/// orders. The threshold is that fixed incumbent rather than the running best so that
/// which layouts are pruned — and hence every count and record — is the same for every
/// split of the index range (over threads, processes or machines); a range without index
/// 0 searches the base layout first, outside its records and counts.
LayoutSearchResult searchLayouts(const Study& study, std::uint64_t first, std::uint64_t end, Progress& progress,
                                 int threads = -1);
/// Combine the results of disjoint ranges (e.g. from several processes): best by
/// (lot time, index); the same result as one search over their union.
LayoutSearchResult mergeLayoutSearches(const std::vector<LayoutSearchResult>& parts);

} // namespace verstak::cluster
