#include "cluster/model.h"

#include "common/error.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <numbers>

namespace verstak::cluster {

int Station::portOn(int cluster) const
{
    for (const auto& ref : ports)
        if (ref.cluster == cluster)
            return ref.port;
    return -1;
}

double Tool::rotationAngle(int ports, int fromPort, int toPort)
{
    const int steps = std::abs(fromPort - toPort);
    return 2.0 * std::numbers::pi * std::min(steps, ports - steps) / ports;
}

Tool::Tool(const Study& study, const Layout& layout) : study_(&study), layout_(layout)
{
    stations_.push_back({Station::Kind::Input, "input", {study.input}, 0.0});
    stations_.push_back({Station::Kind::Output, "output", {study.output}, 0.0});
    for (std::size_t m = 0; m < study.modules.size(); ++m)
        stations_.push_back({Station::Kind::Module, "module " + study.modules[m], {layout.modulePorts[m]}, 0.0});
    const int firstLink = static_cast<int>(stations_.size());
    for (const auto& link : study.links)
        stations_.push_back({Station::Kind::Link, "link " + link.id, {link.a, link.b}, link.dwellTime});

    const std::size_t clusters = study.clusters.size();
    stationsOn_.resize(clusters);
    for (std::size_t s = 0; s < stations_.size(); ++s)
        for (const auto& ref : stations_[s].ports)
            stationsOn_[static_cast<std::size_t>(ref.cluster)].push_back(static_cast<int>(s));
    for (std::size_t c = 0; c < clusters; ++c)
    {
        const int n = study.clusters[c].ports;
        ports_.push_back(n);
        std::vector<double> table(static_cast<std::size_t>(n * n));
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j)
                table[static_cast<std::size_t>(i * n + j)] = rotationAngle(n, i, j) / study.clusters[c].robot.omega;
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
        std::vector<double> process = {0.0};
        for (const auto& op : recipe.route)
        {
            targets.push_back(moduleStation(op.module));
            process.push_back(op.duration);
        }
        targets.push_back(kOutput);
        process.push_back(0.0);

        WaferPath path;
        std::vector<double> processAt;
        path.stations.push_back(kInput);
        processAt.push_back(0.0);
        for (std::size_t k = 1; k < targets.size(); ++k)
        {
            for (int link : linkChain(path.stations.back(), targets[k]))
            {
                path.stations.push_back(link);
                processAt.push_back(stations_[static_cast<std::size_t>(link)].dwellTime);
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
        paths_.push_back(std::move(path));
    }
}

namespace {

/// One kind of visit to a station: all wafers of one type at one position of its path.
/// Times are from that type's path alone (no waiting anywhere), which is the earliest any
/// wafer of the type can do each step.
struct Visit
{
    int type = 0;
    int position = 0;         ///< index in the type's path
    int count = 0;            ///< wafers of the type = visits of this kind
    double head = 0.0;        ///< earliest start of the placement into the station
    double occupancy = 0.0;   ///< place + operation/dwell + pick: the station is unusable for others
    double tail = 0.0;        ///< shortest time from the end of the pick-out to the lot's end
};

/// Single machine with heads and tails (Carlier's bound): for any subset J of the jobs,
/// min_J head + Σ_J occupancy + min_J tail. Jobs of one kind share head and tail, so
/// subsets of kinds suffice; with many kinds only the whole set is tried.
double singleMachineBound(const std::vector<Visit>& visits)
{
    const std::size_t kinds = visits.size();
    const std::size_t subsets = kinds <= 12 ? (std::size_t{1} << kinds) : 2;
    double best = 0.0;
    for (std::size_t mask = 1; mask < subsets; ++mask)
    {
        const std::size_t members = kinds <= 12 ? mask : (std::size_t{1} << kinds) - 1;
        double head = std::numeric_limits<double>::infinity(), tail = head, work = 0.0;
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
    double at = 0.0;
    double occupancy = 0.0;
    double tail = 0.0;
};

/// Carlier's bound on one machine for jobs with individual releases: for every release
/// threshold, the jobs released at or after it.
double releaseBound(std::vector<Release>& jobs)
{
    std::sort(jobs.begin(), jobs.end(), [](const Release& x, const Release& y) { return x.at < y.at; });
    double work = 0.0, tail = std::numeric_limits<double>::infinity(), best = 0.0;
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
/// before b where it visits both. Returns 0 when the pair does not qualify. Stops as soon
/// as some order gives ≤ `floor` (the bound so far): the pair cannot raise it then.
double pairBound(const std::vector<const Visit*>& onA, const std::vector<const Visit*>& onB, double floor)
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
        return 0.0;
    // Time from the end of a wafer's pick out of a to the start of its placement into b
    // along the path alone: the least any wafer of the type can take in between.
    auto lag = [&](std::size_t r) { return onB[r]->head - (onA[r]->head + onA[r]->occupancy); };
    std::vector<Release> jobs;
    double best = std::numeric_limits<double>::infinity();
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
        double t = 0.0;
        for (const int type : sequence)
        {
            const auto r = static_cast<std::size_t>(type);
            t = std::max(t, onA[r]->head) + onA[r]->occupancy;
            if (onB[r])
                jobs.push_back({t + lag(r), onB[r]->occupancy, onB[r]->tail});
        }
        best = std::min(best, releaseBound(jobs));
        if (best <= floor)
            break;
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
LowerBound lowerBound(const Tool& tool)
{
    const Study& study = tool.study();
    LowerBound bound;
    const std::size_t stations = tool.stations().size();
    const std::size_t types = study.recipes.size();
    constexpr double infinity = std::numeric_limits<double>::infinity();
    auto raise = [&](double value, const std::string& what) {
        if (value > bound.value)
        {
            bound.value = value;
            bound.bottleneck = what;
        }
    };

    std::vector<std::vector<Visit>> visits(stations);
    struct RobotLoad
    {
        double handling = 0.0;
        double head = infinity, tail = infinity;
        std::map<int, std::pair<std::int64_t, std::int64_t>> actions; ///< port → (picks, places)
    };
    std::vector<RobotLoad> robots(study.clusters.size());
    for (std::size_t r = 0; r < types; ++r)
    {
        const Recipe& recipe = study.recipes[r];
        if (recipe.count == 0)
            continue;
        const WaferPath& path = tool.paths()[r];
        const auto& first = path.transfers.front();
        const Robot& firstRobot = study.clusters[static_cast<std::size_t>(first.robot)].robot;
        // placedAt[k] / pickedAt[k]: earliest end of the placement into / pick out of path.stations[k].
        std::vector<double> placedAt(path.stations.size(), 0.0), pickedAt(path.stations.size(), 0.0);
        double t = tool.rotationTime(first.robot, firstRobot.homePort, first.fromPort);
        for (std::size_t k = 0; k < path.transfers.size(); ++k)
        {
            const Transfer& tr = path.transfers[k];
            const Robot& robot = study.clusters[static_cast<std::size_t>(tr.robot)].robot;
            t += robot.pickTime;
            pickedAt[k] = t;
            t += tool.rotationTime(tr.robot, tr.fromPort, tr.toPort) + robot.placeTime;
            placedAt[k + 1] = t;
            t += tr.processAtTo;
        }
        const double flow = placedAt.back();
        raise(flow, "path of type " + recipe.type + " alone");
        for (std::size_t k = 0; k < path.transfers.size(); ++k)
        {
            const Transfer& tr = path.transfers[k];
            const Robot& robot = study.clusters[static_cast<std::size_t>(tr.robot)].robot;
            RobotLoad& load = robots[static_cast<std::size_t>(tr.robot)];
            load.handling += recipe.count * (robot.pickTime + robot.placeTime);
            load.head = std::min(load.head, pickedAt[k] - robot.pickTime);
            load.tail = std::min(load.tail, flow - placedAt[k + 1]);
            load.actions[tr.fromPort].first += recipe.count;
            load.actions[tr.toPort].second += recipe.count;
        }
        for (std::size_t k = 1; k + 1 < path.stations.size(); ++k)
        {
            const double placeIn = study.clusters[static_cast<std::size_t>(path.transfers[k - 1].robot)].robot.placeTime;
            const double pickOut = study.clusters[static_cast<std::size_t>(path.transfers[k].robot)].robot.pickTime;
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
        const double pitch = ring.ports > 1 ? tool.rotationTime(static_cast<int>(c), 0, 1) : 0.0;
        raise(load.head + load.handling + static_cast<double>(runs - 1) * pitch + load.tail, "robot " + ring.id);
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
            if (ordered)
                raise(pairBound(byType[a], byType[b], bound.value),
                      tool.stations()[a].name + " → " + tool.stations()[b].name);
        }
    return bound;
}

} // namespace verstak::cluster
