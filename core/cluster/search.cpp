#include "cluster/search.h"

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

int threadCount(const Study& study, int requested)
{
    return resolveThreadCount(requested > 0 ? requested : study.scheduleSearch.threads);
}

/// Run job(i) for i in [0, count) on `threads` threads (the caller's thread is one of
/// them). Progress goes to `progress` mapped into [from, to]; cancellation stops the
/// workers, then Cancelled is thrown here. The first exception of a job is rethrown.
template <typename Job>
void parallelFor(std::size_t count, int threads, Progress& progress, double from, double to, const std::string& message,
                 Job job)
{
    constexpr std::size_t chunk = 16;
    std::atomic<std::size_t> next{0};
    std::atomic<std::size_t> finished{0};
    std::atomic<bool> stop{false};
    std::atomic<bool> cancelled{false}; // a progress callback said Cancelled
    std::exception_ptr failure;
    std::mutex failureMutex;
    auto worker = [&](bool reports) {
        while (!stop.load())
        {
            const std::size_t begin = next.fetch_add(chunk);
            if (begin >= count)
                break;
            const std::size_t endIndex = std::min(count, begin + chunk);
            try
            {
                for (std::size_t i = begin; i < endIndex; ++i)
                    job(i);
            }
            catch (...)
            {
                std::lock_guard lock(failureMutex);
                if (!failure)
                    failure = std::current_exception();
                stop.store(true);
            }
            const std::size_t done = finished.fetch_add(endIndex - begin) + (endIndex - begin);
            if (progress.cancelled())
                stop.store(true);
            else if (reports)
            {
                try
                {
                    progress.report(from + (to - from) * static_cast<double>(done) / static_cast<double>(count),
                                    message);
                }
                catch (const Cancelled&)
                {
                    cancelled.store(true);
                    stop.store(true);
                }
            }
        }
    };
    const auto needed = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(threads), (count + chunk - 1) / chunk));
    runOnThreads(needed, [&](int t) { worker(t == 0); }, [&] { stop.store(true); });
    progress.checkCancelled();
    if (cancelled.load())
        throw Cancelled();
    if (failure)
        std::rethrow_exception(failure);
}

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
    double startTime = 0.0;
    bool startDeadlocked = false;
    LaunchOrder best, worst;
    double bestTime = std::numeric_limits<double>::infinity();
    double worstTime = -std::numeric_limits<double>::infinity();
    std::int64_t evaluated = 0;
    std::int64_t deadlocked = 0;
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
    auto evaluate = [&](const LaunchOrder& order, double& time) {
        ++out.evaluated;
        const SimulationResult sim = simulate(tool, order);
        if (sim.deadlocked)
        {
            ++out.deadlocked;
            if (out.deadlockState.empty())
                out.deadlockState = sim.deadlockState;
            return false;
        }
        time = sim.lotTime;
        return true;
    };
    double startTime = 0.0;
    out.startDeadlocked = !evaluate(start, startTime);
    out.startTime = startTime;
    const bool mixed = counts.size() > 1 && std::count_if(counts.begin(), counts.end(), [](int c) { return c > 0; }) > 1;
    // Random pair-swap hill climbing, once towards the minimum and once towards the maximum.
    for (const bool minimise : {true, false})
    {
        LaunchOrder current = start;
        bool currentValid = !out.startDeadlocked;
        double currentTime = startTime;
        for (int e = 0; mixed && e < evaluations; ++e)
        {
            const std::size_t i = uniformIndex(rng, current.size());
            const std::size_t j = uniformIndex(rng, current.size());
            if (current[i] == current[j])
                continue; // same type: the same order
            std::swap(current[i], current[j]);
            double time = 0.0;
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

OrderSearchResult searchOrdersIn(const Tool& tool, Progress& progress, int threads, double from, double to)
{
    const Study& study = tool.study();
    const std::vector<int> counts = lotCounts(study);
    OrderSearchResult result;
    result.ordersTotal = countOrders(counts);
    const int workers = threadCount(study, threads);
    std::string firstDeadlock;

    std::vector<double> histogramTimes;
    if (result.ordersTotal <= static_cast<std::uint64_t>(study.scheduleSearch.exhaustiveLimit))
    {
        const std::vector<LaunchOrder> orders = allOrders(counts);
        std::vector<double> times(orders.size(), 0.0);
        std::vector<char> deadlocked(orders.size(), 0);
        std::vector<std::string> states(orders.size());
        parallelFor(orders.size(), workers, progress, from, to, "cluster: simulating all launch orders",
                    [&](std::size_t i) {
                        SimulationResult sim = simulate(tool, orders[i]);
                        times[i] = sim.lotTime;
                        deadlocked[i] = sim.deadlocked;
                        if (sim.deadlocked)
                            states[i] = std::move(sim.deadlockState);
                    });
        result.evaluated = static_cast<std::int64_t>(orders.size());
        std::size_t best = orders.size(), worst = orders.size();
        for (std::size_t i = 0; i < orders.size(); ++i)
        {
            if (deadlocked[i])
            {
                if (firstDeadlock.empty())
                    firstDeadlock = states[i];
                ++result.deadlocked;
                continue;
            }
            histogramTimes.push_back(times[i]);
            if (best == orders.size() || times[i] < times[best])
                best = i;
            if (worst == orders.size() || times[i] > times[worst])
                worst = i;
        }
        if (best < orders.size())
        {
            result.best = orders[best];
            result.bestTime = times[best];
            result.worst = orders[worst];
            result.worstTime = times[worst];
        }
    }
    else
    {
        result.exhaustive = false;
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
            if (firstDeadlock.empty())
                firstDeadlock = o.deadlockState;
            if (!o.startDeadlocked)
                histogramTimes.push_back(o.startTime);
            if (!o.best.empty() && (result.best.empty() || o.bestTime < result.bestTime))
            {
                result.best = o.best;
                result.bestTime = o.bestTime;
            }
            if (!o.worst.empty() && (result.worst.empty() || o.worstTime > result.worstTime))
            {
                result.worst = o.worst;
                result.worstTime = o.worstTime;
            }
        }
    }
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

LayoutSearchResult searchLayouts(const Study& study, std::uint64_t first, std::uint64_t end, Progress& progress,
                                 int threads)
{
    LayoutSearchResult result;
    end = std::min(end, layoutCount(study));
    first = std::min(first, end);
    result.first = first;
    result.end = end;
    result.minLowerBound = std::numeric_limits<double>::infinity();
    result.pruneAbove = std::numeric_limits<double>::infinity();
    // +1: the base layout's search when the range does not contain it.
    const bool baseOutside = first > 0 && first < end;
    const double span = static_cast<double>(end - first + (baseOutside ? 1 : 0));
    double done = 0.0;
    auto searchLayout = [&](const Tool& tool) {
        const double from = done / std::max(1.0, span);
        done += 1.0;
        return searchOrdersIn(tool, progress, threads, from, done / std::max(1.0, span));
    };
    if (baseOutside)
    {
        progress.report(0.0, "cluster: base layout (pruning threshold)");
        try
        {
            result.pruneAbove = searchLayout(Tool(study, layoutAt(study, 0))).bestTime;
        }
        catch (const DeadlockError&)
        {
        }
    }
    for (std::uint64_t index = first; index < end; ++index)
    {
        progress.report(done / span, "cluster: layout " + std::to_string(index));
        const Layout layout = layoutAt(study, index);
        const Tool tool(study, layout);
        LayoutRecord record;
        record.index = index;
        record.lowerBound = lowerBound(tool).value;
        result.minLowerBound = std::min(result.minLowerBound, record.lowerBound);
        // Strict '>': a layout whose bound equals the threshold might tie the base.
        if (record.lowerBound > result.pruneAbove)
        {
            ++result.pruned;
            result.records.push_back(record);
            done += 1.0;
            continue;
        }
        record.evaluated = true;
        ++result.evaluated;
        try
        {
            const OrderSearchResult orders = searchLayout(tool);
            record.bestTime = orders.bestTime;
            if (!result.found || orders.bestTime < result.bestTime)
            {
                result.found = true;
                result.bestIndex = index;
                result.bestLayout = layout;
                result.bestTime = orders.bestTime;
                result.bestLowerBound = record.lowerBound;
                result.bestOrder = orders.best;
            }
            if (index == 0)
                result.pruneAbove = orders.bestTime;
        }
        catch (const DeadlockError&)
        {
            record.deadlocked = true;
            ++result.deadlocked;
        }
        result.records.push_back(record);
    }
    if (first == end)
        result.minLowerBound = 0.0;
    progress.report(1.0, "cluster: layout search done");
    return result;
}

LayoutSearchResult mergeLayoutSearches(const std::vector<LayoutSearchResult>& parts)
{
    LayoutSearchResult merged;
    if (parts.empty())
        return merged;
    merged.first = std::numeric_limits<std::uint64_t>::max();
    merged.minLowerBound = std::numeric_limits<double>::infinity();
    merged.pruneAbove = std::numeric_limits<double>::infinity();
    for (const auto& part : parts)
    {
        merged.first = std::min(merged.first, part.first);
        merged.end = std::max(merged.end, part.end);
        merged.evaluated += part.evaluated;
        merged.pruned += part.pruned;
        merged.deadlocked += part.deadlocked;
        if (part.first < part.end)
            merged.pruneAbove = part.pruneAbove; // the same in every part: the base layout's time
        if (part.first < part.end)
            merged.minLowerBound = std::min(merged.minLowerBound, part.minLowerBound);
        merged.records.insert(merged.records.end(), part.records.begin(), part.records.end());
        const bool better = part.found && (!merged.found || part.bestTime < merged.bestTime ||
                                           (part.bestTime == merged.bestTime && part.bestIndex < merged.bestIndex));
        if (better)
        {
            merged.found = true;
            merged.bestIndex = part.bestIndex;
            merged.bestLayout = part.bestLayout;
            merged.bestTime = part.bestTime;
            merged.bestLowerBound = part.bestLowerBound;
            merged.bestOrder = part.bestOrder;
        }
    }
    if (!std::isfinite(merged.minLowerBound))
        merged.minLowerBound = 0.0;
    std::sort(merged.records.begin(), merged.records.end(),
              [](const LayoutRecord& a, const LayoutRecord& b) { return a.index < b.index; });
    return merged;
}

} // namespace verstak::cluster
