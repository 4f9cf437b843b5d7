// Branch and bound over launch-order prefixes.
//
// Every launch order with a common prefix shares the simulation of that prefix: the tree
// of prefixes is walked depth first, a node's LotSimulator is copied for each child type
// and continued (cluster/simulation.h), so a prefix is simulated once, not once per
// order. A node (a prefix) is cut when no order below it can change the answer: its lower
// bound (LotSimulator::lowerBound) is no better than the best order found, and — when the
// worst order is wanted too — its upper bound no worse than the worst found.
//
// Ties are broken as in the exhaustive enumeration: among orders with equal lot times
// the first in lexicographic order of recipe indices wins (for the best and the worst).
// With children visited best-bound first (min-only searches), a subtree whose prefix is
// lexicographically after the incumbent's is cut already at an equal bound.
#pragma once

#include "cluster/simulation.h"
#include "common/progress.h"

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace verstak::cluster {

struct OrderTreeOptions
{
    bool wantMax = true;        ///< also find the worst order (else the best only)
    bool prune = true;          ///< false: visit every order (the prefix tree alone)
    bool collectTimes = false;  ///< keep every order's lot time (needs prune = false)
    /// Only orders strictly faster than this matter for the best (a bound from elsewhere,
    /// e.g. another layout); orders at or above it are not reported.
    Ticks minCutoff = std::numeric_limits<Ticks>::max();
};

struct OrderTreeResult
{
    bool foundBest = false, foundWorst = false;
    Ticks bestTicks = 0, worstTicks = 0;
    LaunchOrder best, worst;
    std::int64_t orders = 0;          ///< complete orders simulated (leaves)
    std::int64_t deadlocked = 0;      ///< of those, lots that deadlocked
    std::int64_t nodes = 0;           ///< prefixes simulated (including leaves)
    std::int64_t prunedNodes = 0;     ///< prefixes cut by the bounds
    std::uint64_t ordersPruned = 0;   ///< complete orders below the cut prefixes
    std::int64_t steps = 0;           ///< simulation steps (events) in all
    std::string firstDeadlock;        ///< the state of the first deadlocked order found
    std::vector<Ticks> times;         ///< collectTimes: per order in lexicographic order (−1 = deadlock)
};

/// Walk the launch-order tree of the study's lot on `tool`. Cancellation and progress
/// (fraction of the orders covered) through `progress`, mapped into [from, to].
OrderTreeResult searchOrderTree(const Tool& tool, const OrderTreeOptions& options, Progress& progress,
                                double from = 0.0, double to = 1.0);

} // namespace verstak::cluster
