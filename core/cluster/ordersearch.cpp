#include "cluster/ordersearch.h"

#include "cluster/search.h"

#include <algorithm>
#include <utility>

namespace verstak::cluster {

namespace {

using Status = LotSimulator::Status;

/// a < b lexicographically over their first min(|a|, |b|) entries, or equal there.
bool prefixAtMost(const LaunchOrder& prefix, const LaunchOrder& order)
{
    const std::size_t n = std::min(prefix.size(), order.size());
    return !std::lexicographical_compare(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(n), prefix.begin(),
                                         prefix.begin() + static_cast<std::ptrdiff_t>(n));
}

class TreeWalk
{
public:
    TreeWalk(const Tool& tool, const OrderTreeOptions& options, Progress& progress, double from, double to)
        : tool_(tool), options_(options), progress_(progress), from_(from), to_(to)
    {
    }

    OrderTreeResult run()
    {
        remaining_ = lotCounts(tool_.study());
        total_ = static_cast<double>(countOrders(remaining_));
        int wafers = 0;
        for (const int c : remaining_)
            wafers += c;
        LotSimulator root(tool_, tool_.study().simulation.dispatch, wafers);
        const Status status = advance(root);
        expand(root, status);
        return std::move(result_);
    }

private:
    Status advance(LotSimulator& sim)
    {
        const std::int64_t before = sim.steps();
        const Status status = sim.advance();
        result_.steps += sim.steps() - before;
        ++result_.nodes;
        if (result_.nodes % 256 == 0)
            progress_.report(from_ + (to_ - from_) * covered() / total_, "cluster: branch and bound over launch orders");
        return status;
    }

    double covered() const { return static_cast<double>(result_.orders) + static_cast<double>(result_.ordersPruned); }

    /// Whether some order below the current prefix could still become the best / worst.
    bool bestPossible(Ticks low) const
    {
        if (!result_.foundBest)
            return low < options_.minCutoff;
        return low < result_.bestTicks || (low == result_.bestTicks && prefixAtMost(prefix_, result_.best));
    }
    bool worstPossible(Ticks high) const
    {
        if (!result_.foundWorst)
            return true;
        return high > result_.worstTicks || (high == result_.worstTicks && prefixAtMost(prefix_, result_.worst));
    }
    /// `low`: the node's lower bound if known (≥ 0), else computed here.
    bool cut(const LotSimulator& sim, Ticks low)
    {
        if (!options_.prune)
            return false;
        if (bestPossible(low >= 0 ? low : sim.lowerBound(remaining_)))
            return false;
        if (options_.wantMax && worstPossible(sim.upperBound(remaining_)))
            return false;
        ++result_.prunedNodes;
        result_.ordersPruned += countOrders(remaining_);
        return true;
    }

    void leaf(const LotSimulator& sim, Status status)
    {
        if (status == Status::Deadlocked)
        {
            // The wafers after the head never show their type: every completion of this
            // prefix deadlocks alike.
            const std::uint64_t orders = countOrders(remaining_);
            result_.orders += static_cast<std::int64_t>(orders);
            result_.deadlocked += static_cast<std::int64_t>(orders);
            if (result_.firstDeadlock.empty())
                result_.firstDeadlock = sim.deadlockState();
            if (options_.collectTimes)
                result_.times.insert(result_.times.end(), orders, -1);
            return;
        }
        ++result_.orders;
        const Ticks t = sim.lotTicks();
        if (options_.collectTimes)
            result_.times.push_back(t);
        const bool better = result_.foundBest ? t < result_.bestTicks || (t == result_.bestTicks && prefix_ < result_.best)
                                              : t < options_.minCutoff;
        if (better)
        {
            result_.foundBest = true;
            result_.bestTicks = t;
            result_.best = prefix_;
        }
        if (options_.wantMax &&
            (!result_.foundWorst || t > result_.worstTicks || (t == result_.worstTicks && prefix_ < result_.worst)))
        {
            result_.foundWorst = true;
            result_.worstTicks = t;
            result_.worst = prefix_;
        }
    }

    /// `sim` has been advanced as far as the current prefix allows; `low` is its lower
    /// bound when already computed (else −1).
    void expand(LotSimulator& sim, Status status, Ticks low = -1)
    {
        if (status != Status::NeedsType)
        {
            leaf(sim, status);
            return;
        }
        if (cut(sim, low))
            return;
        std::vector<int> types;
        for (std::size_t r = 0; r < remaining_.size(); ++r)
            if (remaining_[r] > 0)
                types.push_back(static_cast<int>(r));
        struct Child
        {
            int type;
            LotSimulator sim;
            Status status;
            Ticks low;
        };
        std::vector<Child> children;
        children.reserve(types.size());
        for (std::size_t i = 0; i < types.size(); ++i)
        {
            const int r = types[i];
            children.push_back({r, i + 1 == types.size() ? std::move(sim) : sim, Status::NeedsType, -1});
            Child& child = children.back();
            child.sim.launch(r);
            child.status = advance(child.sim);
        }
        // Min-only searches dive into the child with the better bound first, for an early
        // incumbent; otherwise children go in type order (the leaves in lexicographic order).
        if (options_.prune && !options_.wantMax && children.size() > 1)
        {
            for (Child& child : children)
            {
                --remaining_[static_cast<std::size_t>(child.type)];
                child.low = child.status == Status::NeedsType ? child.sim.lowerBound(remaining_)
                            : child.status == Status::Finished ? child.sim.lotTicks()
                                                               : std::numeric_limits<Ticks>::max();
                ++remaining_[static_cast<std::size_t>(child.type)];
            }
            std::stable_sort(children.begin(), children.end(),
                             [](const Child& a, const Child& b) { return a.low < b.low; });
        }
        for (Child& child : children)
        {
            prefix_.push_back(child.type);
            --remaining_[static_cast<std::size_t>(child.type)];
            expand(child.sim, child.status, child.low);
            ++remaining_[static_cast<std::size_t>(child.type)];
            prefix_.pop_back();
        }
    }

    const Tool& tool_;
    const OrderTreeOptions& options_;
    Progress& progress_;
    double from_, to_;
    double total_ = 1.0;
    std::vector<int> remaining_;
    LaunchOrder prefix_;
    OrderTreeResult result_;
};

} // namespace

OrderTreeResult searchOrderTree(const Tool& tool, const OrderTreeOptions& options, Progress& progress, double from,
                                double to)
{
    TreeWalk walk(tool, options, progress, from, to);
    return walk.run();
}

} // namespace verstak::cluster
