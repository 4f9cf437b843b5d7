// Bounds on the lot time of every continuation of a partly simulated lot, for the branch
// and bound over launch-order prefixes (cluster/ordersearch.h).
//
// Lower bound. Times along a type's path alone (WaferPath::pickedAt/placedAt) are the
// least any wafer of the type needs between its steps, whatever waits (the ring metric
// obeys the triangle inequality, so detours only add; see lowerBound() in model.cpp). For
// a wafer already launched, an anchor from its state now shifts that timeline:
//   in a station, not being picked — its pick ends ≥ max(now, end of operation) + pick;
//   being picked / placed         — that action ends when the robot's action ends;
//   held on an arm                — its placement ends ≥ (robot free) + place (the robot
//                                   may already face the station: no turn assumed).
// Unlaunched wafers leave the input one pick after another on its robot, the first no
// earlier than that robot is free. The bound is the largest of
//   * each wafer's anchor + the rest of its path alone (for unlaunched wafers: the j-th
//     pick out of the input ends ≥ free + (j+1)·pick, longest remaining paths first);
//   * per station: it is free from `avail` on (after its occupant's pick or the
//     placement in progress and its operation); every future visit occupies it for
//     place + operation + pick from its earliest head on, disjointly, and leaves at least
//     its tail: for the visits with head ≥ h, max(avail, h) + Σ occupancy + min tail
//     (Carlier's bound), over every h;
//   * per robot: free + Σ (pick + place) of the actions it has left + the least tail
//     after one of its placements;
//   * the lot time so far.
//
// Upper bound. Between two events something is always in progress — a robot action or
// an operation/dwell — or the lot has deadlocked (then it has no lot time). So the rest of
// a lot that finishes takes at most the sum of the remaining lengths of everything in
// progress and still to come, each turn counted as the longest turn of its ring.
#include "cluster/simulation.h"

#include <algorithm>
#include <limits>

namespace verstak::cluster {

namespace {

constexpr Ticks kNever = std::numeric_limits<Ticks>::max();

struct FutureVisit
{
    int station;
    Ticks head;
    Ticks occupancy;
    Ticks tail;
    Ticks count;
};

} // namespace

Ticks LotSimulator::lowerBound(const std::vector<int>& remaining) const
{
    const Tool& tool = *tool_;
    const std::size_t stationCount = tool.stations().size();
    const std::size_t robotCount = robots_.size();
    Ticks bound = std::max(lotTime_, now_);

    // Scratch space per thread: the bound runs at every node of the order tree.
    thread_local std::vector<Ticks> robotFree, handling, robotTail, avail;
    thread_local std::vector<std::vector<FutureVisit>> visitsAt;
    thread_local std::vector<int> actingRobot;
    robotFree.assign(robotCount, 0);
    handling.assign(robotCount, 0);
    robotTail.assign(robotCount, kNever);
    for (std::size_t r = 0; r < robotCount; ++r)
        robotFree[r] = robots_[r].action != Action::None ? std::max(now_, robots_[r].until) : now_;
    avail.assign(stationCount, now_);
    if (visitsAt.size() < stationCount)
        visitsAt.resize(stationCount);
    for (std::size_t s = 0; s < stationCount; ++s)
        visitsAt[s].clear();

    // Everything a wafer of path `path` still does after station index k, with `shift`
    // on its path-alone timeline: visits of stations k+1.., robot actions of transfers
    // `firstTransfer`.. (`placeOnly`: the first of them has its pick done already).
    auto addRest = [&](const WaferPath& path, std::size_t k, Ticks shift, std::size_t firstTransfer, bool placeOnly,
                       Ticks count) {
        const std::size_t last = path.stations.size() - 1;
        for (std::size_t j = k + 1; j < last; ++j)
        {
            const Transfer& in = path.transfers[j - 1];
            const Transfer& out = path.transfers[j];
            visitsAt[static_cast<std::size_t>(path.stations[j])].push_back(
                {path.stations[j], shift + path.placedAt[j] - tool.placeTime(in.robot),
                 tool.placeTime(in.robot) + in.processAtTo + tool.pickTime(out.robot), path.flow - path.pickedAt[j],
                 count});
        }
        for (std::size_t r = 0; r < robotCount; ++r)
        {
            handling[r] += count * path.handlingFrom[firstTransfer][r];
            robotTail[r] = std::min(robotTail[r], path.tailFrom[firstTransfer][r]);
        }
        if (placeOnly && firstTransfer < path.transfers.size())
        {
            const int r = path.transfers[firstTransfer].robot;
            handling[static_cast<std::size_t>(r)] -= count * tool.pickTime(r);
        }
    };

    // Which robot action concerns which wafer.
    actingRobot.assign(type_.size(), -1);
    for (std::size_t r = 0; r < robotCount; ++r)
        if (robots_[r].action != Action::None)
            actingRobot[static_cast<std::size_t>(robots_[r].wafer)] = static_cast<int>(r);

    for (int w = 0; w < launched_; ++w)
    {
        const auto wi = static_cast<std::size_t>(w);
        const WaferPath& path = tool.paths()[static_cast<std::size_t>(type_[wi])];
        const auto k = static_cast<std::size_t>(step_[wi]);
        if (k >= path.transfers.size())
            continue; // done
        const Transfer& tr = path.transfers[k];
        const int acting = actingRobot[wi];
        const auto station = static_cast<std::size_t>(path.stations[k]);
        Ticks shift = 0;
        if (occupant_[station] == w)
        {
            // In its station (or being picked out of it).
            Ticks pickEnd = 0;
            if (acting >= 0)
                pickEnd = robots_[static_cast<std::size_t>(acting)].until;
            else
            {
                Ticks ends = readyAt_[wi];
                if (!finished_[wi])
                    for (const Finishing& f : finishing_)
                        if (f.wafer == w)
                            ends = f.at;
                pickEnd = std::max(now_, ends) + tool.pickTime(tr.robot);
            }
            shift = pickEnd - path.pickedAt[k];
            if (path.stations[k] != Tool::kInput)
                avail[station] = std::max(avail[station], pickEnd);
            addRest(path, k, shift, k, acting >= 0, 1);
        }
        else if (acting >= 0)
        {
            // Being placed into its next station: busy until its pick out of there ends.
            const Ticks placeEnd = robots_[static_cast<std::size_t>(acting)].until;
            shift = placeEnd - path.placedAt[k + 1];
            if (k + 1 < path.transfers.size())
            {
                const auto next = static_cast<std::size_t>(path.stations[k + 1]);
                avail[next] = std::max(avail[next], placeEnd + tr.processAtTo + tool.pickTime(path.transfers[k + 1].robot));
            }
            addRest(path, k + 1, shift, k + 1, false, 1);
        }
        else
        {
            // Held on an arm: placed no earlier than its robot is free plus the place.
            const Ticks placeEnd = robotFree[static_cast<std::size_t>(tr.robot)] + tool.placeTime(tr.robot);
            shift = placeEnd - path.placedAt[k + 1];
            addRest(path, k, shift, k, true, 1);
        }
        bound = std::max(bound, shift + path.flow);
    }

    // Unlaunched wafers: one pick after another out of the input.
    const int inputRobot = tool.paths().front().transfers.front().robot;
    const Ticks inputFree = robotFree[static_cast<std::size_t>(inputRobot)];
    const Ticks inputPick = tool.pickTime(inputRobot);
    thread_local std::vector<std::pair<Ticks, int>> tails; // rest after the input pick, count
    tails.clear();
    for (std::size_t r = 0; r < remaining.size(); ++r)
    {
        if (remaining[r] <= 0)
            continue;
        const WaferPath& path = tool.paths()[r];
        addRest(path, 0, inputFree + inputPick - path.pickedAt[0], 0, false, remaining[r]);
        tails.emplace_back(path.flow - path.pickedAt[0], remaining[r]);
    }
    std::sort(tails.begin(), tails.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    Ticks picks = 0;
    for (const auto& [tail, count] : tails)
    {
        picks += count; // the last wafer of this type leaves the input no earlier than this
        bound = std::max(bound, inputFree + picks * inputPick + tail);
    }

    // Stations: Carlier's bound over the visits with head ≥ h, for every h.
    for (std::size_t s = 0; s < stationCount; ++s)
    {
        std::vector<FutureVisit>& visits = visitsAt[s];
        // Few visits per station: insertion sort by head, latest first.
        for (std::size_t i = 1; i < visits.size(); ++i)
            for (std::size_t j = i; j > 0 && visits[j - 1].head < visits[j].head; --j)
                std::swap(visits[j - 1], visits[j]);
        Ticks work = 0, tail = kNever;
        for (const FutureVisit& v : visits)
        {
            work += v.count * v.occupancy;
            tail = std::min(tail, v.tail);
            bound = std::max(bound, std::max(avail[s], v.head) + work + tail);
        }
    }
    for (std::size_t r = 0; r < robotCount; ++r)
        if (handling[r] > 0)
            bound = std::max(bound, robotFree[r] + handling[r] + robotTail[r]);
    return bound;
}

Ticks LotSimulator::upperBound(const std::vector<int>& remaining) const
{
    const Tool& tool = *tool_;
    Ticks total = 0;
    std::vector<Ticks> longestTurn(robots_.size(), 0);
    for (std::size_t r = 0; r < robots_.size(); ++r)
    {
        const int ports = tool.study().clusters[r].ports;
        longestTurn[r] = tool.rotationTime(static_cast<int>(r), 0, ports / 2);
        if (robots_[r].action != Action::None)
            total += robots_[r].until - now_;
    }
    for (const Finishing& f : finishing_)
        total += std::max<Ticks>(0, f.at - now_);
    // Transfers from index `first` on: their picks (unless the first one's is done or
    // under way), places and the operations after them.
    auto addRest = [&](const WaferPath& path, std::size_t first, bool pickDone, Ticks count) {
        for (std::size_t j = first; j < path.transfers.size(); ++j)
        {
            const Transfer& tr = path.transfers[j];
            const auto r = static_cast<std::size_t>(tr.robot);
            Ticks work = tr.processAtTo + longestTurn[r] + tool.placeTime(tr.robot);
            if (!(j == first && pickDone))
                work += longestTurn[r] + tool.pickTime(tr.robot);
            total += count * work;
        }
    };
    std::vector<int> actingRobot(type_.size(), -1);
    for (std::size_t r = 0; r < robots_.size(); ++r)
        if (robots_[r].action != Action::None)
            actingRobot[static_cast<std::size_t>(robots_[r].wafer)] = static_cast<int>(r);
    for (int w = 0; w < launched_; ++w)
    {
        const auto wi = static_cast<std::size_t>(w);
        const WaferPath& path = tool.paths()[static_cast<std::size_t>(type_[wi])];
        const auto k = static_cast<std::size_t>(step_[wi]);
        if (k >= path.transfers.size())
            continue;
        const int acting = actingRobot[wi];
        const bool inStation = occupant_[static_cast<std::size_t>(path.stations[k])] == w;
        if (inStation)
            addRest(path, k, acting >= 0, 1);
        else if (acting >= 0)
        {
            total += path.transfers[k].processAtTo; // after the placement under way
            addRest(path, k + 1, false, 1);
        }
        else
            addRest(path, k, true, 1);
    }
    for (std::size_t r = 0; r < remaining.size(); ++r)
        if (remaining[r] > 0)
            addRest(tool.paths()[r], 0, false, remaining[r]);
    return now_ + total;
}

} // namespace verstak::cluster
