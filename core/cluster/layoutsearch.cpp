#include "cluster/layoutsearch.h"

#include "cluster/parallel.h"

#include <algorithm>
#include <limits>
#include <map>
#include <numeric>
#include <set>

namespace verstak::cluster {

namespace {

constexpr Ticks kNever = std::numeric_limits<Ticks>::max();

std::uint64_t factorial(std::size_t n)
{
    std::uint64_t f = 1;
    for (std::size_t i = 2; i <= n; ++i)
        f *= i;
    return f;
}

/// π of a layout index: movable module i stands on the base port of movable module π[i].
std::vector<int> permutationAt(std::size_t n, std::uint64_t index)
{
    std::vector<int> available(n);
    std::iota(available.begin(), available.end(), 0);
    std::vector<int> perm(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        const std::uint64_t block = factorial(n - 1 - i);
        const auto digit = static_cast<std::size_t>(index / block);
        index %= block;
        perm[i] = available[digit];
        available.erase(available.begin() + static_cast<std::ptrdiff_t>(digit));
    }
    return perm;
}

std::uint64_t indexOfPermutation(const std::vector<int>& perm)
{
    const std::size_t n = perm.size();
    std::uint64_t index = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        std::uint64_t smaller = 0; // later positions with a smaller value = the Lehmer digit
        for (std::size_t j = i + 1; j < n; ++j)
            smaller += perm[j] < perm[i];
        index += smaller * factorial(n - 1 - i);
    }
    return index;
}

const Layout& baseLayout(const Study& study)
{
    return study.layouts[static_cast<std::size_t>(study.layoutSearch.baseLayout)];
}

/// The movable modules' ports in the base layout, by position in movable_modules.
std::vector<PortRef> movablePorts(const Study& study)
{
    std::vector<PortRef> ports;
    for (const int m : study.layoutSearch.movableModules)
        ports.push_back(baseLayout(study).modulePorts[static_cast<std::size_t>(m)]);
    return ports;
}

Ticks cutoffFor(const Incumbent& incumbent, std::uint64_t index)
{
    if (!incumbent.found)
        return kNever;
    // A layout with a smaller index than the incumbent's wins a tie, so it needs ≤.
    return incumbent.ticks + (index < incumbent.index ? 1 : 0);
}

} // namespace

bool beats(const Incumbent& a, const Incumbent& b)
{
    return a.found && (!b.found || a.ticks < b.ticks || (a.ticks == b.ticks && a.index < b.index));
}

std::uint64_t layoutIndexOf(const Study& study, const std::vector<PortRef>& modulePorts)
{
    const std::vector<PortRef> ports = movablePorts(study);
    std::vector<int> perm;
    for (const int m : study.layoutSearch.movableModules)
    {
        const PortRef& at = modulePorts[static_cast<std::size_t>(m)];
        const auto it = std::find(ports.begin(), ports.end(), at);
        if (it == ports.end())
            throw InputError("layout", "module " + study.modules[static_cast<std::size_t>(m)] +
                                           " is not on a port of the movable modules");
        perm.push_back(static_cast<int>(it - ports.begin()));
    }
    return indexOfPermutation(perm);
}

// ---- symmetries ----------------------------------------------------------------------

LayoutSymmetries::LayoutSymmetries(const Study& study)
{
    const std::vector<PortRef> movable = movablePorts(study);
    // Per ring: ports that must stay where they are, and the movable ones.
    std::vector<std::set<int>> fixed(study.clusters.size()), moving(study.clusters.size());
    auto fix = [&](const PortRef& p) { fixed[static_cast<std::size_t>(p.cluster)].insert(p.port); };
    fix(study.input);
    fix(study.output);
    for (const auto& link : study.links)
        fix(link.a), fix(link.b);
    for (std::size_t c = 0; c < study.clusters.size(); ++c)
        fixed[c].insert(study.clusters[c].robot.homePort);
    for (std::size_t m = 0; m < study.modules.size(); ++m)
        if (std::find(study.layoutSearch.movableModules.begin(), study.layoutSearch.movableModules.end(),
                      static_cast<int>(m)) == study.layoutSearch.movableModules.end())
            fix(baseLayout(study).modulePorts[m]);
    for (const PortRef& p : movable)
        moving[static_cast<std::size_t>(p.cluster)].insert(p.port);

    // Ring isometries: p → k + p or k − p (mod n) that fix `fixed` and keep `moving`.
    std::vector<std::vector<std::vector<int>>> perRing(study.clusters.size());
    for (std::size_t c = 0; c < study.clusters.size(); ++c)
    {
        const int n = study.clusters[c].ports;
        for (int k = 0; k < n; ++k)
            for (const int sign : {1, -1})
            {
                std::vector<int> map(static_cast<std::size_t>(n));
                for (int p = 0; p < n; ++p)
                    map[static_cast<std::size_t>(p)] = ((k + sign * p) % n + n) % n;
                bool keeps = true;
                for (const int p : fixed[c])
                    keeps &= map[static_cast<std::size_t>(p)] == p;
                for (const int p : moving[c])
                    keeps &= moving[c].count(map[static_cast<std::size_t>(p)]) > 0;
                if (keeps && std::find(perRing[c].begin(), perRing[c].end(), map) == perRing[c].end())
                    perRing[c].push_back(map);
            }
    }
    // Their products over the rings.
    portMaps_ = {{}};
    for (std::size_t c = 0; c < study.clusters.size(); ++c)
    {
        std::vector<std::vector<std::vector<int>>> grown;
        for (const auto& element : portMaps_)
            for (const auto& map : perRing[c])
            {
                auto next = element;
                next.push_back(map);
                grown.push_back(std::move(next));
            }
        portMaps_ = std::move(grown);
    }
    // Movable modules that no recipe visits.
    std::set<int> visited;
    for (const auto& recipe : study.recipes)
        for (const auto& op : recipe.route)
            visited.insert(op.module);
    const auto& list = study.layoutSearch.movableModules;
    for (std::size_t i = 0; i < list.size(); ++i)
        if (!visited.count(list[i]))
            unvisited_.push_back(static_cast<int>(i));
    order_ = static_cast<std::uint64_t>(portMaps_.size()) * factorial(unvisited_.size());
}

bool LayoutSymmetries::isCanonical(const Study& study, std::uint64_t index) const
{
    if (order_ == 1)
        return true;
    const std::size_t n = study.layoutSearch.movableModules.size();
    const std::vector<PortRef> ports = movablePorts(study);
    const std::vector<int> perm = permutationAt(n, index);
    for (const auto& element : portMaps_)
    {
        std::vector<int> image(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            const PortRef& p = ports[static_cast<std::size_t>(perm[i])];
            const PortRef mapped{p.cluster, element[static_cast<std::size_t>(p.cluster)][static_cast<std::size_t>(p.port)]};
            image[i] = static_cast<int>(std::find(ports.begin(), ports.end(), mapped) - ports.begin());
        }
        // Unvisited modules exchanged freely: the smallest index gives them their ports
        // in increasing order.
        std::vector<int> values;
        for (const int i : unvisited_)
            values.push_back(image[static_cast<std::size_t>(i)]);
        std::sort(values.begin(), values.end());
        for (std::size_t k = 0; k < unvisited_.size(); ++k)
            image[static_cast<std::size_t>(unvisited_[k])] = values[k];
        if (indexOfPermutation(image) < index)
            return false;
    }
    return true;
}

std::string LayoutSymmetries::description() const
{
    if (order_ == 1)
        return "none: no rotation or reflection of a ring keeps its load locks, links, home port and fixed modules, "
               "and every movable module is visited";
    return std::to_string(order_) + " symmetries (" + std::to_string(portMaps_.size()) +
           " ring rotations/reflections × " + std::to_string(factorial(unvisited_.size())) +
           " exchanges of unvisited modules): one layout of each orbit is searched";
}

// ---- one layout ----------------------------------------------------------------------

LayoutEvaluation evaluateLayout(const Study& study, const TimeBase& timeBase, std::uint64_t index,
                                const Incumbent& incumbent, Progress& progress)
{
    Layout layout = baseLayout(study);
    const std::vector<PortRef> ports = movablePorts(study);
    const std::vector<int> perm = permutationAt(ports.size(), index);
    for (std::size_t i = 0; i < perm.size(); ++i)
        layout.modulePorts[static_cast<std::size_t>(study.layoutSearch.movableModules[i])] =
            ports[static_cast<std::size_t>(perm[i])];
    layout.name = "#" + std::to_string(index);
    const Tool tool(study, layout, timeBase);
    const Ticks cutoff = cutoffFor(incumbent, index);
    LayoutEvaluation e;
    // The pair relaxations cost more than the rest of the bound and add a few per cent:
    // only worth it when the cheap bound comes that close to the cutoff.
    e.bound = lowerBound(tool, cutoff, false).ticks;
    if (e.bound < cutoff && cutoff != kNever && e.bound >= cutoff - cutoff / 20)
        e.bound = lowerBound(tool, cutoff).ticks;
    if (e.bound >= cutoff)
    {
        e.cutByBound = true;
        return e;
    }
    OrderTreeOptions options;
    options.wantMax = false;
    options.minCutoff = cutoff;
    e.tree = searchOrderTree(tool, options, progress);
    e.beatsIncumbent = e.tree.foundBest;
    e.ticks = e.tree.bestTicks;
    e.order = e.tree.best;
    e.deadlocked = !e.tree.foundBest && e.tree.orders > 0 && e.tree.deadlocked == e.tree.orders &&
                   e.tree.ordersPruned == 0;
    return e;
}

// ---- step 1: local search --------------------------------------------------------------

LayoutHeuristic layoutLocalSearch(const Study& study, Progress& progress, int threads)
{
    const TimeBase timeBase = studyTimeBase(study);
    const LayoutSymmetries symmetries(study);
    const std::size_t n = study.layoutSearch.movableModules.size();
    const int workers = searchThreads(study, threads);
    LayoutHeuristic h;
    progress.report(0.0, "cluster: base layout");
    {
        const LayoutEvaluation base = evaluateLayout(study, timeBase, 0, Incumbent{}, progress);
        h.steps += base.tree.steps;
        ++h.layoutsSearched;
        if (base.beatsIncumbent)
            h.base = {true, base.ticks, 0, base.order};
    }
    h.best = h.base;
    std::set<std::uint64_t> seen = {0};
    std::vector<int> current = permutationAt(n, 0);
    const int budget = study.layoutSearch.localSearchLayouts;
    while (h.layoutsSearched < budget)
    {
        // Every swap of two movable modules, as the searched layout of its orbit.
        std::vector<std::uint64_t> neighbours;
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = i + 1; j < n; ++j)
            {
                std::vector<int> swapped = current;
                std::swap(swapped[i], swapped[j]);
                const std::uint64_t index = indexOfPermutation(swapped);
                if (symmetries.isCanonical(study, index) && seen.insert(index).second &&
                    h.layoutsSearched + static_cast<std::int64_t>(neighbours.size()) < budget)
                    neighbours.push_back(index);
            }
        if (neighbours.empty())
            break;
        // All neighbours against the same incumbent: the outcome does not depend on threads.
        std::vector<LayoutEvaluation> results(neighbours.size());
        parallelFor(neighbours.size(), workers, progress, 0.0, 1.0, "cluster: local search over layouts",
                    [&](std::size_t k) {
                        Progress inner = cancellationOf(progress);
                        results[k] = evaluateLayout(study, timeBase, neighbours[k], h.best, inner);
                    },
                    1);
        Incumbent step = h.best;
        for (std::size_t k = 0; k < neighbours.size(); ++k)
        {
            h.steps += results[k].tree.steps;
            h.layoutsSearched += !results[k].cutByBound;
            const Incumbent candidate{results[k].beatsIncumbent, results[k].ticks, neighbours[k], results[k].order};
            if (beats(candidate, step))
                step = candidate;
        }
        if (!beats(step, h.best))
            break;
        h.best = step;
        h.path.push_back(step.index);
        current = permutationAt(n, step.index);
    }
    return h;
}

// ---- step 2: a part ---------------------------------------------------------------------

std::string layoutStatusId(LayoutRecord::Status status)
{
    switch (status)
    {
    case LayoutRecord::Status::Symmetric:
        return "symmetric";
    case LayoutRecord::Status::CutByBound:
        return "cut by bound";
    case LayoutRecord::Status::NoBetter:
        return "no better";
    case LayoutRecord::Status::Improved:
        return "improved";
    case LayoutRecord::Status::Deadlocked:
        return "deadlock";
    }
    return "?";
}

LayoutPart searchLayoutPart(const Study& study, std::uint64_t first, std::uint64_t end, const Incumbent& start,
                            bool keepRecords, Progress& progress)
{
    const TimeBase timeBase = studyTimeBase(study);
    const LayoutSymmetries symmetries(study);
    LayoutPart part;
    part.first = first;
    part.end = end;
    part.minBound = kNever;
    Incumbent running = start;
    for (std::uint64_t index = first; index < end; ++index)
    {
        progress.report(static_cast<double>(index - first) / static_cast<double>(std::max<std::uint64_t>(1, end - first)),
                        "cluster: layout " + std::to_string(index));
        LayoutRecord record;
        record.index = index;
        if (!symmetries.isCanonical(study, index))
        {
            ++part.symmetric;
            record.status = LayoutRecord::Status::Symmetric;
        }
        else
        {
            const LayoutEvaluation e = evaluateLayout(study, timeBase, index, running, progress);
            record.bound = e.bound;
            part.minBound = std::min(part.minBound, e.bound);
            part.orders += e.tree.orders;
            part.prefixes += e.tree.nodes;
            part.prunedPrefixes += e.tree.prunedNodes;
            part.ordersPruned += e.tree.ordersPruned;
            part.steps += e.tree.steps;
            if (e.cutByBound)
            {
                ++part.cutByBound;
                record.status = LayoutRecord::Status::CutByBound;
            }
            else
            {
                ++part.searched;
                record.status = e.deadlocked ? LayoutRecord::Status::Deadlocked : LayoutRecord::Status::NoBetter;
                part.deadlocked += e.deadlocked;
                if (e.beatsIncumbent)
                {
                    ++part.improved;
                    record.status = LayoutRecord::Status::Improved;
                    record.ticks = e.ticks;
                    running = {true, e.ticks, index, e.order};
                    part.best = running;
                }
            }
        }
        if (keepRecords)
            part.records.push_back(record);
    }
    if (part.minBound == kNever)
        part.minBound = 0;
    return part;
}

// ---- step 3: merge ----------------------------------------------------------------------

Ticks layoutFreeBound(const Study& study)
{
    const TimeBase base = studyTimeBase(study);
    Tool any(study, baseLayout(study), base); // for its tick conversions only
    Ticks pick = kNever, place = kNever;
    for (std::size_t c = 0; c < study.clusters.size(); ++c)
    {
        pick = std::min(pick, any.pickTime(static_cast<int>(c)));
        place = std::min(place, any.placeTime(static_cast<int>(c)));
    }
    struct Visit
    {
        Ticks head, occupancy, tail, count;
    };
    std::map<int, std::vector<Visit>> visits;
    Ticks bound = 0;
    for (std::size_t r = 0; r < study.recipes.size(); ++r)
    {
        const Recipe& recipe = study.recipes[r];
        if (recipe.count == 0)
            continue;
        std::vector<Ticks> process;
        for (const auto& op : recipe.route)
            process.push_back(base.ticks(TimeQuantity{"", op.duration, rationalOf(op.duration, kMaxDurationDenominator)}));
        // input → route → output: one pick and one place per transfer, no turns.
        Ticks flow = static_cast<Ticks>(recipe.route.size() + 1) * (pick + place);
        for (const Ticks p : process)
            flow += p;
        bound = std::max(bound, flow);
        Ticks t = 0;
        for (std::size_t k = 0; k < recipe.route.size(); ++k)
        {
            t += pick; // out of the previous station
            const Ticks head = t;
            const Ticks occupancy = place + process[k] + pick;
            visits[recipe.route[k].module].push_back({head, occupancy, flow - head - occupancy, recipe.count});
            t += place + process[k];
        }
    }
    for (auto& [module, list] : visits)
    {
        std::sort(list.begin(), list.end(), [](const Visit& a, const Visit& b) { return a.head > b.head; });
        Ticks work = 0, tail = kNever;
        for (const Visit& v : list)
        {
            work += v.count * v.occupancy;
            tail = std::min(tail, v.tail);
            bound = std::max(bound, v.head + work + tail);
        }
    }
    return bound;
}

LayoutSearchResult mergeLayoutParts(const Study& study, const LayoutHeuristic& heuristic, std::uint64_t first,
                                    std::uint64_t end, const std::vector<LayoutPart>& parts)
{
    LayoutSearchResult r;
    const LayoutSymmetries symmetries(study);
    r.first = first;
    r.end = end;
    r.total = layoutCount(study);
    r.symmetryOrder = symmetries.groupOrder();
    r.symmetry = symmetries.description();
    r.heuristic = heuristic;
    r.best = heuristic.best;
    r.complete = first == 0 && end == r.total;
    r.minBound = kNever;
    LayoutPart& t = r.totals;
    t.first = first;
    t.end = end;
    for (const LayoutPart& part : parts)
    {
        t.symmetric += part.symmetric;
        t.cutByBound += part.cutByBound;
        t.searched += part.searched;
        t.deadlocked += part.deadlocked;
        t.improved += part.improved;
        t.orders += part.orders;
        t.prefixes += part.prefixes;
        t.prunedPrefixes += part.prunedPrefixes;
        t.ordersPruned += part.ordersPruned;
        t.steps += part.steps;
        if (part.searched + part.cutByBound > 0)
            r.minBound = std::min(r.minBound, part.minBound);
        if (beats(part.best, r.best))
            r.best = part.best;
        r.records.insert(r.records.end(), part.records.begin(), part.records.end());
    }
    if (r.minBound == kNever)
        r.minBound = 0;
    r.layoutFreeBound = layoutFreeBound(study);
    if (r.best.found)
        r.bestBound = lowerBound(Tool(study, layoutAt(study, r.best.index))).ticks;
    return r;
}

} // namespace verstak::cluster
