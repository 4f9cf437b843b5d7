// Layout search over the module-to-port assignments of layout_search.movable_modules
// (index = Lehmer code of the permutation, 0 = the base layout; layoutAt()).
//
// 1. Incumbent: the base layout's best order, improved by a local search over swaps of
//    two movable modules (steepest descent; every neighbour searched with the incumbent
//    as cutoff) — a good answer early, so that the exhaustive pass cuts hard.
// 2. Exhaustive pass, split into parts of consecutive indices (any number of threads or
//    processes, dealt out on demand). In a part, layout by layout in index order:
//      * a layout that a symmetry of the tool maps onto one with a smaller index is
//        skipped (same lot time for every order; see LayoutSymmetries);
//      * a layout whose lower bound cannot beat the running incumbent is cut;
//      * else the branch and bound over its launch orders (ordersearch.h) looks only for
//        an order that beats the running incumbent, which it then becomes.
//    "Beats" is by (lot time, layout index), so ties go to the smallest index and the
//    answer does not depend on the part size or on who searched which part. Each part
//    starts from the local search's incumbent, so its counts do not either.
// 3. Merge: the best over the incumbent and the parts. When every layout was covered the
//    answer is proven optimal: each layout is symmetric to a searched one, or its bound
//    or its order search shows it is no better.
#pragma once

#include "cluster/ordersearch.h"
#include "cluster/search.h"

#include <cstdint>
#include <string>
#include <vector>

namespace verstak::cluster {

/// The best layout known: the lot time of its best order, its index, that order.
struct Incumbent
{
    bool found = false;
    Ticks ticks = 0;
    std::uint64_t index = 0;
    LaunchOrder order;
};
/// a beats b: found, and faster, or as fast with a smaller layout index.
bool beats(const Incumbent& a, const Incumbent& b);

/// Index of a layout of the search space (the inverse of layoutAt()); the layout must
/// place the movable modules on the base layout's movable ports and the others as there.
std::uint64_t layoutIndexOf(const Study& study, const std::vector<PortRef>& modulePorts);

/// Symmetries of the tool that leave every lot time unchanged: per ring, the rotations
/// and reflections of its ports that fix every port not taken by a movable module (load
/// locks, links, fixed modules) and its robot's home port — they keep every turn time —
/// and any exchange of movable modules that no recipe visits. Rings are not exchanged
/// (the robots dispatch in ring order).
class LayoutSymmetries
{
public:
    explicit LayoutSymmetries(const Study& study);
    /// Elements of the group, the identity included (exchanges of unvisited modules counted).
    std::uint64_t groupOrder() const { return order_; }
    /// Whether `index` is the smallest index of its orbit (the one that is searched).
    bool isCanonical(const Study& study, std::uint64_t index) const;
    std::string description() const;

private:
    std::vector<std::vector<std::vector<int>>> portMaps_; ///< [element][cluster][port] → port
    std::vector<int> unvisited_;                            ///< positions in movable_modules
    std::uint64_t order_ = 1;
};

/// Result of the search of one layout against an incumbent.
struct LayoutEvaluation
{
    Ticks bound = 0;            ///< the layout's lower bound
    bool cutByBound = false;    ///< bound ≥ what it needed to beat
    bool beatsIncumbent = false;
    bool deadlocked = false;    ///< every launch order deadlocks
    Ticks ticks = 0;            ///< beatsIncumbent: its best lot time
    LaunchOrder order;
    OrderTreeResult tree;       ///< statistics of its order search
};
LayoutEvaluation evaluateLayout(const Study& study, const TimeBase& timeBase, std::uint64_t index,
                                const Incumbent& incumbent, Progress& progress);

/// Step 1.
struct LayoutHeuristic
{
    Incumbent base;                      ///< the base layout's best order (index 0)
    Incumbent best;
    std::int64_t layoutsSearched = 0;    ///< layouts whose orders were searched
    std::int64_t steps = 0;              ///< simulation events
    std::vector<std::uint64_t> path;     ///< indices of the improvements, in order
};
LayoutHeuristic layoutLocalSearch(const Study& study, Progress& progress, int threads = -1);

/// What became of one layout of a part (kept for small searches: tables and figures).
struct LayoutRecord
{
    enum class Status { Symmetric, CutByBound, NoBetter, Improved, Deadlocked };
    std::uint64_t index = 0;
    Status status = Status::NoBetter;
    Ticks bound = 0;
    Ticks ticks = 0;                     ///< Improved: its best lot time
};
std::string layoutStatusId(LayoutRecord::Status status);

/// Step 2 for the indices [first, end).
struct LayoutPart
{
    std::uint64_t first = 0, end = 0;
    std::int64_t symmetric = 0, cutByBound = 0, searched = 0, deadlocked = 0, improved = 0;
    std::int64_t orders = 0, prunedPrefixes = 0, prefixes = 0, steps = 0;
    std::uint64_t ordersPruned = 0;
    Ticks minBound = 0;                  ///< the least bound of the part's canonical layouts
    Incumbent best;                      ///< found: a layout of the part beat the incumbent
    std::vector<LayoutRecord> records;   ///< when asked for
};
LayoutPart searchLayoutPart(const Study& study, std::uint64_t first, std::uint64_t end, const Incumbent& start,
                            bool keepRecords, Progress& progress);

/// Step 3 over parts covering [first, end), in part order.
struct LayoutSearchResult
{
    std::uint64_t first = 0, end = 0, total = 0;
    std::uint64_t symmetryOrder = 1;
    std::string symmetry;
    LayoutHeuristic heuristic;
    Incumbent best;                      ///< over the heuristic and the parts
    bool complete = false;               ///< [first, end) is every layout: best is optimal
    Ticks bestBound = 0;                 ///< the best layout's own lower bound
    Ticks minBound = 0;                  ///< least bound over the searched range's canonical layouts
    Ticks layoutFreeBound = 0;           ///< a bound valid for every layout (for the unsearched rest)
    LayoutPart totals;                   ///< counts summed over the parts
    std::vector<LayoutRecord> records;
};
LayoutSearchResult mergeLayoutParts(const Study& study, const LayoutHeuristic& heuristic, std::uint64_t first,
                                    std::uint64_t end, const std::vector<LayoutPart>& parts);

/// A lower bound on the lot time that holds for every layout of the search: the
/// module and path parts of lowerBound() with no turns and no link crossings.
Ticks layoutFreeBound(const Study& study);

} // namespace verstak::cluster
