#include "cluster/search.h"

#include "cluster/ordersearch.h"
#include "cluster/parallel.h"
#include "common/output.h"
#include "common/threads.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <numeric>
#include <random>
#include <thread>

namespace verstak::cluster {

std::vector<int> lotCounts(const Study& study)
{
    std::vector<int> counts;
    for (const auto& recipe : study.recipes)
        counts.push_back(recipe.count);
    return counts;
}

std::uint64_t countOrders(const std::vector<int>& counts)
{
    constexpr std::uint64_t saturated = std::numeric_limits<std::uint64_t>::max();
    std::uint64_t orders = 1;
    std::uint64_t placed = 0;
    for (const int count : counts)
    {
        // orders *= C(placed + count, count), built factor by factor and kept exact by
        // cancelling the divisor first (the running product is always a binomial).
        std::uint64_t binomial = 1;
        for (std::uint64_t i = 1; i <= static_cast<std::uint64_t>(count); ++i)
        {
            const std::uint64_t g = std::gcd(binomial, i);
            const std::uint64_t factor = (placed + i) / (i / g);
            binomial /= g;
            if (binomial > saturated / factor)
                return saturated;
            binomial *= factor;
        }
        if (orders > saturated / binomial)
            return saturated;
        orders *= binomial;
        placed += static_cast<std::uint64_t>(count);
    }
    return orders;
}

std::vector<LaunchOrder> allOrders(const std::vector<int>& counts)
{
    LaunchOrder order;
    for (std::size_t r = 0; r < counts.size(); ++r)
        order.insert(order.end(), static_cast<std::size_t>(counts[r]), static_cast<int>(r));
    std::vector<LaunchOrder> orders;
    do
        orders.push_back(order);
    while (std::next_permutation(order.begin(), order.end()));
    return orders;
}

namespace {

} // namespace

int searchThreads(const Study& study, int requested)
{
    return resolveThreadCount(requested > 0 ? requested : study.scheduleSearch.threads);
}

namespace {

Histogram makeHistogram(const std::vector<double>& times, int bins)
{
    Histogram histogram;
    if (times.empty())
        return histogram;
    double low = *std::min_element(times.begin(), times.end());
    double high = *std::max_element(times.begin(), times.end());
    if (high == low)
    {
        low -= 0.5; // one lot time only: a unit-wide range around it
        high += 0.5;
    }
    const double width = (high - low) / bins;
    for (int b = 0; b <= bins; ++b)
        histogram.edges.push_back(b == bins ? high : low + width * b);
    histogram.counts.assign(static_cast<std::size_t>(bins), 0);
    for (const double t : times)
    {
        const int b = std::min(bins - 1, static_cast<int>(std::floor((t - low) / width)));
        ++histogram.counts[static_cast<std::size_t>(std::max(0, b))];
    }
    return histogram;
}

/// Uniform index in [0, n) from the generator (no library distribution: those differ
/// between standard libraries, and the search must be reproducible everywhere).
std::size_t uniformIndex(std::mt19937_64& rng, std::size_t n)
{
    return static_cast<std::size_t>(rng() % n);
}

struct RestartOutcome
{
    Ticks startTime = 0;
    bool startDeadlocked = false;
    LaunchOrder best, worst;
    Ticks bestTime = 0, worstTime = 0;
    std::int64_t evaluated = 0;
    std::int64_t deadlocked = 0;
    std::int64_t steps = 0;
    std::string deadlockState;
};

RestartOutcome localSearch(const Tool& tool, const std::vector<int>& counts, std::uint64_t seed, int evaluations)
{
    std::mt19937_64 rng(seed);
    LaunchOrder start;
    for (std::size_t r = 0; r < counts.size(); ++r)
        start.insert(start.end(), static_cast<std::size_t>(counts[r]), static_cast<int>(r));
    for (std::size_t i = start.size(); i > 1; --i)
        std::swap(start[i - 1], start[uniformIndex(rng, i)]);

    RestartOutcome out;
    auto evaluate = [&](const LaunchOrder& order, Ticks& time) {
        ++out.evaluated;
        const SimulationResult sim = simulate(tool, order);
        out.steps += sim.steps;
        if (sim.deadlocked)
        {
            ++out.deadlocked;
            if (out.deadlockState.empty())
                out.deadlockState = sim.deadlockState;
            return false;
        }
        time = sim.lotTicks;
        return true;
    };
    Ticks startTime = 0;
    out.startDeadlocked = !evaluate(start, startTime);
    out.startTime = startTime;
    const bool mixed = counts.size() > 1 && std::count_if(counts.begin(), counts.end(), [](int c) { return c > 0; }) > 1;
    // Random pair-swap hill climbing, once towards the minimum and once towards the maximum.
    for (const bool minimise : {true, false})
    {
        LaunchOrder current = start;
        bool currentValid = !out.startDeadlocked;
        Ticks currentTime = startTime;
        for (int e = 0; mixed && e < evaluations; ++e)
        {
            const std::size_t i = uniformIndex(rng, current.size());
            const std::size_t j = uniformIndex(rng, current.size());
            if (current[i] == current[j])
                continue; // same type: the same order
            std::swap(current[i], current[j]);
            Ticks time = 0;
            const bool valid = evaluate(current, time);
            const bool better = valid && (!currentValid || (minimise ? time < currentTime : time > currentTime));
            if (better)
            {
                currentTime = time;
                currentValid = true;
            }
            else
                std::swap(current[i], current[j]);
        }
        if (currentValid && minimise)
        {
            out.best = current;
            out.bestTime = currentTime;
        }
        else if (currentValid)
        {
            out.worst = current;
            out.worstTime = currentTime;
        }
    }
    return out;
}

/// The reference: every order simulated from the start, in parallel; the best and the
/// worst are the first in lexicographic order among equal lot times.
void searchEveryOrder(const Tool& tool, Progress& progress, int workers, double from, double to,
                      OrderSearchResult& result, std::vector<double>& histogramTimes, std::string& firstDeadlock)
{
    const std::vector<LaunchOrder> orders = allOrders(lotCounts(tool.study()));
    std::vector<Ticks> times(orders.size(), 0);
    std::vector<std::int64_t> steps(orders.size(), 0);
    std::vector<char> deadlocked(orders.size(), 0);
    std::vector<std::string> states(orders.size());
    parallelFor(orders.size(), workers, progress, from, to, "cluster: simulating all launch orders",
                [&](std::size_t i) {
                    SimulationResult sim = simulate(tool, orders[i]);
                    times[i] = sim.lotTicks;
                    steps[i] = sim.steps;
                    deadlocked[i] = sim.deadlocked;
                    if (sim.deadlocked)
                        states[i] = std::move(sim.deadlockState);
                });
    result.method = "exhaustive";
    result.evaluated = static_cast<std::int64_t>(orders.size());
    result.nodes = result.evaluated;
    std::size_t best = orders.size(), worst = orders.size();
    for (std::size_t i = 0; i < orders.size(); ++i)
    {
        result.steps += steps[i];
        if (deadlocked[i])
        {
            if (firstDeadlock.empty())
                firstDeadlock = states[i];
            ++result.deadlocked;
            continue;
        }
        histogramTimes.push_back(tool.seconds(times[i]));
        if (best == orders.size() || times[i] < times[best])
            best = i;
        if (worst == orders.size() || times[i] > times[worst])
            worst = i;
    }
    if (best < orders.size())
    {
        result.best = orders[best];
        result.bestTicks = times[best];
        result.worst = orders[worst];
        result.worstTicks = times[worst];
    }
}

OrderSearchResult searchOrdersIn(const Tool& tool, Progress& progress, int threads, double from, double to)
{
    const Study& study = tool.study();
    const std::vector<int> counts = lotCounts(study);
    OrderSearchResult result;
    result.ordersTotal = countOrders(counts);
    const int workers = searchThreads(study, threads);
    std::string firstDeadlock;

    std::vector<double> histogramTimes;
    const bool allOrders = result.ordersTotal <= static_cast<std::uint64_t>(study.scheduleSearch.exhaustiveLimit);
    if (allOrders && study.scheduleSearch.method == OrderMethod::Exhaustive)
        searchEveryOrder(tool, progress, workers, from, to, result, histogramTimes, firstDeadlock);
    else if (allOrders)
    {
        OrderTreeOptions options;
        options.prune = study.scheduleSearch.method == OrderMethod::BranchAndBound;
        options.collectTimes = !options.prune;
        OrderTreeResult tree = searchOrderTree(tool, options, progress, from, to);
        result.method = orderMethodId(study.scheduleSearch.method);
        result.evaluated = tree.orders;
        result.deadlocked = tree.deadlocked;
        result.ordersPruned = tree.ordersPruned;
        result.nodes = tree.nodes;
        result.prunedNodes = tree.prunedNodes;
        result.steps = tree.steps;
        firstDeadlock = tree.firstDeadlock;
        for (const Ticks t : tree.times)
            if (t >= 0)
                histogramTimes.push_back(tool.seconds(t));
        if (tree.foundBest)
        {
            result.best = tree.best;
            result.bestTicks = tree.bestTicks;
            result.worst = tree.worst;
            result.worstTicks = tree.worstTicks;
        }
    }
    else
    {
        result.exhaustive = false;
        result.method = "local_search";
        const auto restarts = static_cast<std::size_t>(study.scheduleSearch.restarts);
        std::vector<RestartOutcome> outcomes(restarts);
        parallelFor(restarts, workers, progress, from, to, "cluster: local search over launch orders",
                    [&](std::size_t i) {
                        // Each restart has its own generator, so threads do not change results.
                        const std::uint64_t seed = study.scheduleSearch.seed * 0x9E3779B97F4A7C15ull + i;
                        outcomes[i] = localSearch(tool, counts, seed, study.scheduleSearch.localSearchEvaluations);
                    });
        for (const auto& o : outcomes)
        {
            result.evaluated += o.evaluated;
            result.deadlocked += o.deadlocked;
            result.steps += o.steps;
            if (firstDeadlock.empty())
                firstDeadlock = o.deadlockState;
            if (!o.startDeadlocked)
                histogramTimes.push_back(tool.seconds(o.startTime));
            if (!o.best.empty() && (result.best.empty() || o.bestTime < result.bestTicks))
            {
                result.best = o.best;
                result.bestTicks = o.bestTime;
            }
            if (!o.worst.empty() && (result.worst.empty() || o.worstTime > result.worstTicks))
            {
                result.worst = o.worst;
                result.worstTicks = o.worstTime;
            }
        }
    }
    result.bestTime = tool.seconds(result.bestTicks);
    result.worstTime = tool.seconds(result.worstTicks);
    if (result.best.empty() || result.worst.empty())
        throw DeadlockError(tool.layout().name, "every one of the " + std::to_string(result.evaluated) +
                                                    " simulated launch orders deadlocked; the first: " + firstDeadlock);
    result.histogram = makeHistogram(histogramTimes, study.scheduleSearch.histogramBins);
    return result;
}

std::uint64_t factorial(std::size_t n)
{
    std::uint64_t f = 1;
    for (std::size_t i = 2; i <= n; ++i)
        f *= i;
    return f;
}

} // namespace

OrderSearchResult searchOrders(const Tool& tool, Progress& progress, int threads)
{
    return searchOrdersIn(tool, progress, threads, 0.0, 1.0);
}

std::uint64_t layoutCount(const Study& study)
{
    return factorial(study.layoutSearch.movableModules.size());
}

Layout layoutAt(const Study& study, std::uint64_t index)
{
    const auto& movable = study.layoutSearch.movableModules;
    const Layout& base = study.layouts[static_cast<std::size_t>(study.layoutSearch.baseLayout)];
    if (index >= layoutCount(study))
        throw InputError("layout index", std::to_string(index) + " is out of range (there are " +
                                             std::to_string(layoutCount(study)) + " layouts)");
    std::vector<std::size_t> available(movable.size());
    std::iota(available.begin(), available.end(), std::size_t{0});
    Layout layout = base;
    std::string moves;
    std::uint64_t rest = index;
    for (std::size_t i = 0; i < movable.size(); ++i)
    {
        const std::uint64_t block = factorial(movable.size() - 1 - i);
        const auto digit = static_cast<std::size_t>(rest / block);
        rest %= block;
        const auto module = static_cast<std::size_t>(movable[i]);
        const PortRef port = base.modulePorts[static_cast<std::size_t>(movable[available[digit]])];
        available.erase(available.begin() + static_cast<std::ptrdiff_t>(digit));
        layout.modulePorts[module] = port;
        if (!(port == base.modulePorts[module]))
            moves += (moves.empty() ? "" : ", ") + study.modules[module] + "→" +
                     study.clusters[static_cast<std::size_t>(port.cluster)].id + ":" + std::to_string(port.port);
    }
    layout.name = "#" + std::to_string(index) + (moves.empty() ? " (base: " + base.name + ")" : " (" + moves + ")");
    return layout;
}

} // namespace verstak::cluster
