#include "cluster/model.h"

#include "common/error.h"
#include "common/output.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <numbers>
#include <numeric>

namespace verstak::cluster {

int Station::portOn(int cluster) const
{
    for (const auto& ref : ports)
        if (ref.cluster == cluster)
            return ref.port;
    return -1;
}

int Tool::pitches(int ports, int fromPort, int toPort)
{
    const int steps = std::abs(fromPort - toPort);
    return std::min(steps, ports - steps);
}

namespace {

TimeQuantity quantity(std::string what, double seconds)
{
    return {std::move(what), seconds, rationalOf(seconds, kMaxDurationDenominator)};
}

/// The time of one port pitch, (2π/n)/ω: exact when ω/π = p/q is rational, 2q/(np).
TimeQuantity pitchQuantity(const Study& study, std::size_t c)
{
    const ClusterRing& ring = study.clusters[c];
    TimeQuantity q{"tool.clusters[" + std::to_string(c) + "].robot.omega_rad_s (port pitch 2π/" +
                       std::to_string(ring.ports) + "/ω)",
                   2.0 * std::numbers::pi / ring.ports / ring.robot.omega, std::nullopt};
    if (const auto r = rationalOf(ring.robot.omega / std::numbers::pi, kMaxOmegaDenominator); r && r->num > 0)
    {
        std::int64_t num = 2 * r->den, den = static_cast<std::int64_t>(ring.ports) * r->num;
        const std::int64_t g = std::gcd(num, den);
        q.exact = Rational{num / g, den / g};
    }
    return q;
}

std::string field(const char* group, std::size_t i, const char* name)
{
    return std::string(group) + "[" + std::to_string(i) + "]." + name;
}

} // namespace

TimeBase studyTimeBase(const Study& study)
{
    std::vector<TimeQuantity> quantities;
    for (std::size_t c = 0; c < study.clusters.size(); ++c)
    {
        quantities.push_back(quantity(field("tool.clusters", c, "robot.pick_s"), study.clusters[c].robot.pickTime));
        quantities.push_back(quantity(field("tool.clusters", c, "robot.place_s"), study.clusters[c].robot.placeTime));
        quantities.push_back(pitchQuantity(study, c));
    }
    for (std::size_t l = 0; l < study.links.size(); ++l)
        quantities.push_back(quantity(field("tool.links", l, "dwell_s"), study.links[l].dwellTime));
    for (std::size_t r = 0; r < study.recipes.size(); ++r)
        for (std::size_t k = 0; k < study.recipes[r].route.size(); ++k)
            quantities.push_back(quantity(field("recipes", r, "route[") + std::to_string(k) + "].duration_s",
                                          study.recipes[r].route[k].duration));
    TimeBase base(quantities);
    // Every step advances time by at most the longest single action or operation, so
    // max_events steps must fit in 63 bits of ticks.
    double longest = 0.0;
    for (const auto& q : quantities)
        longest = std::max(longest, q.seconds);
    for (const auto& ring : study.clusters)
        longest = std::max(longest, std::numbers::pi / ring.robot.omega + ring.robot.pickTime + ring.robot.placeTime);
    const double horizon = (longest + 1.0) * static_cast<double>(base.ticksPerSecond()) *
                           static_cast<double>(study.simulation.maxEvents);
    if (horizon >= 4.0e18)
        throw InputError("simulation.max_events",
                         std::to_string(study.simulation.maxEvents) + " steps of up to " + formatNumber(longest) +
                             " s do not fit in 64-bit ticks of " + base.tickText() + "; lower the bound");
    return base;
}

Tool::Tool(const Study& study, const Layout& layout) : Tool(study, layout, studyTimeBase(study)) {}

Tool::Tool(const Study& study, const Layout& layout, const TimeBase& timeBase)
    : study_(&study), layout_(layout), timeBase_(timeBase)
{
    stations_.push_back({Station::Kind::Input, "input", {study.input}});
    stations_.push_back({Station::Kind::Output, "output", {study.output}});
    for (std::size_t m = 0; m < study.modules.size(); ++m)
        stations_.push_back({Station::Kind::Module, "module " + study.modules[m], {layout.modulePorts[m]}});
    const int firstLink = static_cast<int>(stations_.size());
    for (const auto& link : study.links)
        stations_.push_back({Station::Kind::Link, "link " + link.id, {link.a, link.b}});

    const std::size_t clusters = study.clusters.size();
    stationsOn_.resize(clusters);
    for (std::size_t s = 0; s < stations_.size(); ++s)
        for (const auto& ref : stations_[s].ports)
            stationsOn_[static_cast<std::size_t>(ref.cluster)].push_back(static_cast<int>(s));
    for (std::size_t c = 0; c < clusters; ++c)
    {
        const int n = study.clusters[c].ports;
        ports_.push_back(n);
        pick_.push_back(timeBase_.ticks(quantity("", study.clusters[c].robot.pickTime)));
        place_.push_back(timeBase_.ticks(quantity("", study.clusters[c].robot.placeTime)));
        // k pitches = k × the pitch in ticks, so rotation times stay a metric when rounded.
        const Ticks pitch = timeBase_.ticks(pitchQuantity(study, c));
        std::vector<Ticks> table(static_cast<std::size_t>(n * n));
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j)
                table[static_cast<std::size_t>(i * n + j)] = pitches(n, i, j) * pitch;
        rotation_.push_back(std::move(table));
    }

    // Shortest chain of links from a station's rings to another station's rings (BFS
    // over clusters; links in study order, so the choice is deterministic).
    auto linkChain = [&](int from, int to) {
        std::vector<int> via(clusters, -2); // link index that reached the cluster; −1 = start
        std::deque<int> queue;
        for (const auto& ref : stations_[static_cast<std::size_t>(from)].ports)
        {
            via[static_cast<std::size_t>(ref.cluster)] = -1;
            queue.push_back(ref.cluster);
        }
        std::vector<int> chain;
        while (!queue.empty())
        {
            const int c = queue.front();
            queue.pop_front();
            if (stations_[static_cast<std::size_t>(to)].portOn(c) >= 0)
            {
                for (int at = c; via[static_cast<std::size_t>(at)] >= 0;)
                {
                    const int l = via[static_cast<std::size_t>(at)];
                    chain.push_back(firstLink + l);
                    const auto& link = study.links[static_cast<std::size_t>(l)];
                    at = link.a.cluster == at ? link.b.cluster : link.a.cluster;
                }
                std::reverse(chain.begin(), chain.end());
                return chain;
            }
            for (std::size_t l = 0; l < study.links.size(); ++l)
            {
                const auto& link = study.links[l];
                const int other = link.a.cluster == c ? link.b.cluster : link.b.cluster == c ? link.a.cluster : -1;
                if (other >= 0 && via[static_cast<std::size_t>(other)] == -2)
                {
                    via[static_cast<std::size_t>(other)] = static_cast<int>(l);
                    queue.push_back(other);
                }
            }
        }
        throw InputError("tool.links", "no chain of links from " + stations_[static_cast<std::size_t>(from)].name +
                                           " to " + stations_[static_cast<std::size_t>(to)].name);
    };

    for (const auto& recipe : study.recipes)
    {
        std::vector<int> targets = {kInput};
        std::vector<Ticks> process = {0};
        for (const auto& op : recipe.route)
        {
            targets.push_back(moduleStation(op.module));
            process.push_back(timeBase_.ticks(quantity("", op.duration)));
        }
        targets.push_back(kOutput);
        process.push_back(0);

        WaferPath path;
        std::vector<Ticks> processAt;
        path.stations.push_back(kInput);
        processAt.push_back(0);
        for (std::size_t k = 1; k < targets.size(); ++k)
        {
            for (int link : linkChain(path.stations.back(), targets[k]))
            {
                path.stations.push_back(link);
                processAt.push_back(timeBase_.ticks(
                    quantity("", study.links[static_cast<std::size_t>(link - firstLink)].dwellTime)));
            }
            path.stations.push_back(targets[k]);
            processAt.push_back(process[k]);
        }
        for (std::size_t k = 0; k + 1 < path.stations.size(); ++k)
        {
            const Station& from = stations_[static_cast<std::size_t>(path.stations[k])];
            const Station& to = stations_[static_cast<std::size_t>(path.stations[k + 1])];
            Transfer transfer;
            transfer.from = path.stations[k];
            transfer.to = path.stations[k + 1];
            transfer.robot = -1;
            for (const auto& ref : from.ports)
                if (to.portOn(ref.cluster) >= 0)
                {
                    transfer.robot = ref.cluster;
                    break;
                }
            transfer.fromPort = from.portOn(transfer.robot);
            transfer.toPort = to.portOn(transfer.robot);
            transfer.processAtTo = processAt[k + 1];
            path.transfers.push_back(transfer);
        }
        path.pickedAt.assign(path.stations.size(), 0);
        path.placedAt.assign(path.stations.size(), 0);
        const Transfer& first = path.transfers.front();
        Ticks t = rotationTime(first.robot, study.clusters[static_cast<std::size_t>(first.robot)].robot.homePort,
                               first.fromPort);
        for (std::size_t k = 0; k < path.transfers.size(); ++k)
        {
            const Transfer& tr = path.transfers[k];
            t += pickTime(tr.robot);
            path.pickedAt[k] = t;
            t += rotationTime(tr.robot, tr.fromPort, tr.toPort) + placeTime(tr.robot);
            path.placedAt[k + 1] = t;
            t += tr.processAtTo;
        }
        path.flow = path.placedAt.back();
        const std::size_t transfers = path.transfers.size();
        path.handlingFrom.assign(transfers + 1, std::vector<Ticks>(clusters, 0));
        path.tailFrom.assign(transfers + 1, std::vector<Ticks>(clusters, std::numeric_limits<Ticks>::max()));
        for (std::size_t k = transfers; k-- > 0;)
        {
            path.handlingFrom[k] = path.handlingFrom[k + 1];
            path.tailFrom[k] = path.tailFrom[k + 1];
            const auto r = static_cast<std::size_t>(path.transfers[k].robot);
            path.handlingFrom[k][r] += pickTime(static_cast<int>(r)) + placeTime(static_cast<int>(r));
            path.tailFrom[k][r] = std::min(path.tailFrom[k][r], path.flow - path.placedAt[k + 1]);
        }
        paths_.push_back(std::move(path));
    }
}

namespace {

constexpr Ticks kNever = std::numeric_limits<Ticks>::max();

/// One kind of visit to a station: all wafers of one type at one position of its path.
/// Times are from that type's path alone (no waiting anywhere), which is the earliest any
/// wafer of the type can do each step.
struct Visit
{
    int type = 0;
    int position = 0;         ///< index in the type's path
    int count = 0;            ///< wafers of the type = visits of this kind
    Ticks head = 0;           ///< earliest start of the placement into the station
    Ticks occupancy = 0;      ///< place + operation/dwell + pick: the station is unusable for others
    Ticks tail = 0;           ///< shortest time from the end of the pick-out to the lot's end
};

/// Single machine with heads and tails (Carlier's bound): for any subset J of the jobs,
/// min_J head + Σ_J occupancy + min_J tail. Jobs of one kind share head and tail, so
/// subsets of kinds suffice; with many kinds only the whole set is tried.
Ticks singleMachineBound(const std::vector<Visit>& visits)
{
    const std::size_t kinds = visits.size();
    const std::size_t subsets = kinds <= 12 ? (std::size_t{1} << kinds) : 2;
    Ticks best = 0;
    for (std::size_t mask = 1; mask < subsets; ++mask)
    {
        const std::size_t members = kinds <= 12 ? mask : (std::size_t{1} << kinds) - 1;
        Ticks head = kNever, tail = kNever, work = 0;
        for (std::size_t k = 0; k < kinds; ++k)
            if (members >> k & 1u)
            {
                head = std::min(head, visits[k].head);
                tail = std::min(tail, visits[k].tail);
                work += visits[k].count * visits[k].occupancy;
            }
        best = std::max(best, head + work + tail);
    }
    return best;
}

/// Job of the second machine in the two-machine relaxation.
struct Release
{
    Ticks at = 0;
    Ticks occupancy = 0;
    Ticks tail = 0;
};

/// Carlier's bound on one machine for jobs with individual releases: for every release
/// threshold, the jobs released at or after it.
Ticks releaseBound(std::vector<Release>& jobs)
{
    std::sort(jobs.begin(), jobs.end(), [](const Release& x, const Release& y) { return x.at < y.at; });
    Ticks work = 0, tail = kNever, best = 0;
    for (std::size_t i = jobs.size(); i-- > 0;)
    {
        work += jobs[i].occupancy;
        tail = std::min(tail, jobs[i].tail);
        best = std::max(best, jobs[i].at + work + tail);
    }
    return best;
}

/// Sequences of the first machine tried at most (distinct orders of the wafer types on
/// it); a pair with more is left out of the bound, which stays valid without it.
constexpr double kPairSequenceLimit = 20000.0;

/// Two-machine relaxation for stations a → b. `onA[r]` / `onB[r]`: the visit of type r to
/// a / b (type index −1 = none). Every type visits each of them at most once, and a
/// before b where it visits both. Returns 0 when the pair does not qualify, and as soon
/// as some order gives ≤ `floor`: the pair cannot raise the bound above the floor then.
Ticks pairBound(const std::vector<const Visit*>& onA, const std::vector<const Visit*>& onB, Ticks floor)
{
    std::vector<int> sequence;
    double lgammaSum = 0.0;
    int total = 0;
    bool linked = false;
    for (std::size_t r = 0; r < onA.size(); ++r)
    {
        if (onA[r])
        {
            sequence.insert(sequence.end(), static_cast<std::size_t>(onA[r]->count), static_cast<int>(r));
            lgammaSum += std::lgamma(onA[r]->count + 1.0);
            total += onA[r]->count;
        }
        linked |= onA[r] && onB[r];
    }
    if (!linked || std::exp(std::lgamma(total + 1.0) - lgammaSum) > kPairSequenceLimit)
        return 0;
    // Time from the end of a wafer's pick out of a to the start of its placement into b
    // along the path alone: the least any wafer of the type can take in between.
    auto lag = [&](std::size_t r) { return onB[r]->head - (onA[r]->head + onA[r]->occupancy); };
    std::vector<Release> jobs;
    Ticks best = kNever;
    do
    {
        jobs.clear();
        for (std::size_t r = 0; r < onB.size(); ++r)
            if (onB[r] && !onA[r])
                jobs.insert(jobs.end(), static_cast<std::size_t>(onB[r]->count),
                            {onB[r]->head, onB[r]->occupancy, onB[r]->tail});
        // Machine a processes the sequence as early as the heads allow; any real schedule
        // with this order on a finishes each visit no earlier, and releaseBound() only
        // grows with the releases.
        Ticks t = 0;
        for (const int type : sequence)
        {
            const auto r = static_cast<std::size_t>(type);
            t = std::max(t, onA[r]->head) + onA[r]->occupancy;
            if (onB[r])
                jobs.push_back({t + lag(r), onB[r]->occupancy, onB[r]->tail});
        }
        best = std::min(best, releaseBound(jobs));
        if (best <= floor)
            return 0; // some order stays at or below the floor: nothing to add (the rest unseen)
    } while (std::next_permutation(sequence.begin(), sequence.end()));
    return best;
}

} // namespace

// Why every part is a lower bound. Times along one type's path alone are the earliest
// possible for each step of any wafer of that type: a wafer's steps form a chain — pick
// (pick_s, after the robot faced the port), turn to the next port (≥ its rotation time:
// the ring metric obeys the triangle inequality, so detours only add), place (place_s),
// operation or dwell, pick again — and waiting only delays it. So for each visit of a
// station, head (earliest start of the place phase into it) and tail (shortest remainder
// after the pick-out phase ends) are valid, whatever the order and the dispatching.
//
// Station: it holds one wafer; the place phase into it starts only once the previous
// wafer's pick has ended (the simulation places only into an empty station), and the pick
// ends no earlier than the operation after the placement. So visits occupy disjoint
// intervals of length ≥ place + operation + pick, the first starting no earlier than the
// least head and the last followed by at least the least tail. Restricting to any subset
// of the visits keeps this true (Carlier's one-machine bound).
//
// Robot: its picks and places are sequential, each takes its pick_s/place_s at one port.
// Split its action sequence into runs at one port; between two runs it turns at least
// one port pitch (2π/ports/ω). In one run it cannot turn, so it places only wafers it
// held on arrival (h ≤ arms; no transfer starts and ends at the same port) and picks at
// most arms − h + places: a run has at most `arms` actions at a port with only picks
// (input) or only places (output), at most 2·arms at a port with both. Hence the runs at
// port p are ≥ ⌈actions_p / max-run_p⌉. Its first action is a pick, which starts no
// earlier than the least head of its pick phases; its last action is a place, after
// which that wafer still needs at least the least tail from a placement it makes.
//
// Pair a → b: both stations are single machines as above; a wafer that visits a and then
// b reaches b at least `lag` after its pick out of a ends. Every real schedule puts the
// visits to a in some order of wafer types; for that order the earliest schedule on a
// gives the least release of every wafer to b, and the one-machine bound on b with those
// releases bounds the lot time. The minimum over all orders on a is therefore a bound.
LowerBound lowerBound(const Tool& tool, Ticks target, bool pairs)
{
    const Study& study = tool.study();
    LowerBound bound;
    const std::size_t stations = tool.stations().size();
    const std::size_t types = study.recipes.size();
    auto raise = [&](Ticks value, const std::string& what) {
        if (value > bound.ticks)
        {
            bound.ticks = value;
            bound.bottleneck = what;
        }
    };

    std::vector<std::vector<Visit>> visits(stations);
    struct RobotLoad
    {
        Ticks handling = 0;
        Ticks head = kNever, tail = kNever;
        std::map<int, std::pair<std::int64_t, std::int64_t>> actions; ///< port → (picks, places)
    };
    std::vector<RobotLoad> robots(study.clusters.size());
    for (std::size_t r = 0; r < types; ++r)
    {
        const Recipe& recipe = study.recipes[r];
        if (recipe.count == 0)
            continue;
        const WaferPath& path = tool.paths()[r];
        const std::vector<Ticks>& placedAt = path.placedAt;
        const std::vector<Ticks>& pickedAt = path.pickedAt;
        const Ticks flow = path.flow;
        raise(flow, "path of type " + recipe.type + " alone");
        for (std::size_t k = 0; k < path.transfers.size(); ++k)
        {
            const Transfer& tr = path.transfers[k];
            RobotLoad& load = robots[static_cast<std::size_t>(tr.robot)];
            load.handling += recipe.count * (tool.pickTime(tr.robot) + tool.placeTime(tr.robot));
            load.head = std::min(load.head, pickedAt[k] - tool.pickTime(tr.robot));
            load.tail = std::min(load.tail, flow - placedAt[k + 1]);
            load.actions[tr.fromPort].first += recipe.count;
            load.actions[tr.toPort].second += recipe.count;
        }
        for (std::size_t k = 1; k + 1 < path.stations.size(); ++k)
        {
            const Ticks placeIn = tool.placeTime(path.transfers[k - 1].robot);
            const Ticks pickOut = tool.pickTime(path.transfers[k].robot);
            visits[static_cast<std::size_t>(path.stations[k])].push_back(
                {static_cast<int>(r), static_cast<int>(k), recipe.count, placedAt[k] - placeIn,
                 placeIn + path.transfers[k - 1].processAtTo + pickOut, flow - pickedAt[k]});
        }
    }

    for (std::size_t s = 0; s < stations; ++s)
        if (!visits[s].empty())
            raise(singleMachineBound(visits[s]), tool.stations()[s].name);

    for (std::size_t c = 0; c < robots.size(); ++c)
    {
        const RobotLoad& load = robots[c];
        if (load.actions.empty())
            continue;
        const ClusterRing& ring = study.clusters[c];
        std::int64_t runs = 0;
        for (const auto& [port, counts] : load.actions)
        {
            const std::int64_t perRun = ring.robot.arms * ((counts.first > 0) + (counts.second > 0));
            runs += (counts.first + counts.second + perRun - 1) / perRun;
        }
        const Ticks pitch = ring.ports > 1 ? tool.rotationTime(static_cast<int>(c), 0, 1) : 0;
        raise(load.head + load.handling + (runs - 1) * pitch + load.tail, "robot " + ring.id);
    }

    if (!pairs || bound.ticks >= target)
    {
        bound.value = tool.seconds(bound.ticks);
        return bound;
    }
    // Pairs of stations visited at most once by every type, in the same order by all.
    std::vector<std::vector<const Visit*>> byType(stations, std::vector<const Visit*>(types, nullptr));
    std::vector<char> single(stations, 1);
    for (std::size_t s = 0; s < stations; ++s)
        for (const Visit& v : visits[s])
        {
            auto& slot = byType[s][static_cast<std::size_t>(v.type)];
            if (slot)
                single[s] = 0;
            slot = &v;
        }
    for (std::size_t a = 0; a < stations; ++a)
        for (std::size_t b = 0; b < stations; ++b)
        {
            if (a == b || !single[a] || !single[b] || visits[a].empty() || visits[b].empty())
                continue;
            bool ordered = true;
            for (std::size_t r = 0; r < types; ++r)
                if (byType[a][r] && byType[b][r] && byType[b][r]->position < byType[a][r]->position)
                    ordered = false;
            if (bound.ticks >= target)
                break; // the question is answered
            if (ordered)
                raise(pairBound(byType[a], byType[b], std::max(bound.ticks, target == kNever ? 0 : target - 1)),
                      tool.stations()[a].name + " → " + tool.stations()[b].name);
        }
    bound.value = tool.seconds(bound.ticks);
    return bound;
}

} // namespace verstak::cluster
