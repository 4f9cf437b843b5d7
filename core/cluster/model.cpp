#include "cluster/model.h"

#include "common/error.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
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

LowerBound lowerBound(const Tool& tool)
{
    const Study& study = tool.study();
    LowerBound bound;
    const std::size_t stations = tool.stations().size();
    constexpr double infinity = std::numeric_limits<double>::infinity();
    std::vector<double> leadIn(stations, infinity), leadOut(stations, infinity), occupancy(stations, 0.0);
    std::vector<double> robotWork(study.clusters.size(), 0.0);
    auto raise = [&](double value, const std::string& what) {
        if (value > bound.value)
        {
            bound.value = value;
            bound.bottleneck = what;
        }
    };

    for (std::size_t r = 0; r < study.recipes.size(); ++r)
    {
        const Recipe& recipe = study.recipes[r];
        if (recipe.count == 0)
            continue;
        const WaferPath& path = tool.paths()[r];
        const auto& first = path.transfers.front();
        const Robot& firstRobot = study.clusters[static_cast<std::size_t>(first.robot)].robot;
        // placedAt[k]: earliest end of the placement into path.stations[k].
        std::vector<double> placedAt(path.stations.size(), 0.0);
        double t = tool.rotationTime(first.robot, firstRobot.homePort, first.fromPort);
        for (std::size_t k = 0; k < path.transfers.size(); ++k)
        {
            const Transfer& tr = path.transfers[k];
            const Robot& robot = study.clusters[static_cast<std::size_t>(tr.robot)].robot;
            t += robot.pickTime + tool.rotationTime(tr.robot, tr.fromPort, tr.toPort) + robot.placeTime;
            placedAt[k + 1] = t;
            t += tr.processAtTo;
            robotWork[static_cast<std::size_t>(tr.robot)] += recipe.count * (robot.pickTime + robot.placeTime);
        }
        const double flow = placedAt.back();
        raise(flow, "path of type " + recipe.type + " alone");
        for (std::size_t k = 1; k + 1 < path.stations.size(); ++k)
        {
            const auto s = static_cast<std::size_t>(path.stations[k]);
            const Transfer& out = path.transfers[k];
            const double pickOut = study.clusters[static_cast<std::size_t>(out.robot)].robot.pickTime;
            const double pickedAt = placedAt[k] + path.transfers[k - 1].processAtTo + pickOut;
            leadIn[s] = std::min(leadIn[s], placedAt[k]);
            leadOut[s] = std::min(leadOut[s], flow - pickedAt);
            occupancy[s] += recipe.count * (path.transfers[k - 1].processAtTo + pickOut);
        }
    }
    for (std::size_t s = 0; s < stations; ++s)
        if (std::isfinite(leadIn[s]))
            raise(leadIn[s] + occupancy[s] + leadOut[s], tool.stations()[s].name);
    for (std::size_t c = 0; c < robotWork.size(); ++c)
        raise(robotWork[c], "robot " + study.clusters[c].id);
    return bound;
}

} // namespace verstak::cluster
