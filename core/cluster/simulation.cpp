#include "cluster/simulation.h"

#include "common/output.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>
#include <tuple>

namespace verstak::cluster {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

enum class Action { None, Pick, Place };

struct RobotState
{
    int port = 0;
    int armCount = 2;
    int arms[2] = {-1, -1};      ///< wafer on each end effector, −1 = empty
    Action action = Action::None;
    double actionStart = 0.0;
    double until = 0.0;
    int wafer = -1;
    int arm = -1;
    int station = -1;
};

class Engine
{
public:
    Engine(const Tool& tool, const LaunchOrder& order, DispatchRule rule, bool record)
        : tool_(tool), study_(tool.study()), order_(order), rule_(rule), record_(record)
    {
        const std::size_t wafers = order.size();
        step_.assign(wafers, 0);
        finished_.assign(wafers, 0);
        picking_.assign(wafers, 0);
        readyAt_.assign(wafers, 0.0);
        heldSince_.assign(wafers, 0.0);
        occupant_.assign(tool.stations().size(), -1);
        reserved_.assign(tool.stations().size(), -1);
        for (const auto& ring : study_.clusters)
        {
            RobotState robot;
            robot.port = ring.robot.homePort;
            robot.armCount = ring.robot.arms;
            robots_.push_back(robot);
        }
    }

    SimulationResult run(std::int64_t maxSteps)
    {
        SimulationResult result;
        const int wafers = static_cast<int>(order_.size());
        if (wafers > 0)
        {
            occupant_[Tool::kInput] = 0;
            finished_[0] = 1;
        }
        for (std::size_t r = 0; r < robots_.size(); ++r)
            dispatch(static_cast<int>(r), 0.0);
        while (done_ < wafers)
        {
            double next = finishing_.empty() ? kInfinity : finishing_.top().first;
            for (const auto& robot : robots_)
                if (robot.action != Action::None)
                    next = std::min(next, robot.until);
            if (next == kInfinity)
            {
                result.deadlocked = true;
                result.deadlockState = describeDeadlock();
                break;
            }
            if (++result.steps > maxSteps)
                throw InputError("simulation.max_events",
                                 "the lot did not finish within " + std::to_string(maxSteps) +
                                     " simulation steps (raise the bound if the lot is that large)");
            for (std::size_t r = 0; r < robots_.size(); ++r)
                if (robots_[r].action != Action::None && robots_[r].until == next)
                    complete(static_cast<int>(r), next);
            while (!finishing_.empty() && finishing_.top().first <= next)
            {
                const int w = finishing_.top().second;
                finishing_.pop();
                finished_[static_cast<std::size_t>(w)] = 1;
                readyAt_[static_cast<std::size_t>(w)] = next;
            }
            for (std::size_t r = 0; r < robots_.size(); ++r)
                dispatch(static_cast<int>(r), next);
        }
        result.lotTime = lotTime_;
        if (record_)
        {
            std::stable_sort(events_.begin(), events_.end(),
                             [](const GanttEvent& a, const GanttEvent& b) { return a.start < b.start; });
            result.events = std::move(events_);
        }
        return result;
    }

private:
    const Transfer& transferOf(int w) const
    {
        const auto& path = tool_.paths()[static_cast<std::size_t>(order_[static_cast<std::size_t>(w)])];
        return path.transfers[static_cast<std::size_t>(step_[static_cast<std::size_t>(w)])];
    }
    bool isFree(int station) const
    {
        return station == Tool::kOutput ||
               (occupant_[static_cast<std::size_t>(station)] < 0 && reserved_[static_cast<std::size_t>(station)] < 0);
    }
    const std::string& typeOf(int w) const
    {
        return study_.recipes[static_cast<std::size_t>(order_[static_cast<std::size_t>(w)])].type;
    }
    std::string armName(int r, int arm) const
    {
        return "robot " + study_.clusters[static_cast<std::size_t>(r)].id + " arm " + (arm == 0 ? "A" : "B");
    }
    void addEvent(std::string resource, int w, const char* kind, const char* action, double start, double end,
                  int port = -1)
    {
        if (record_ && end > start)
            events_.push_back({std::move(resource), w + 1, typeOf(w), kind, action, start, end, port});
    }

    void dispatch(int r, double t)
    {
        RobotState& robot = robots_[static_cast<std::size_t>(r)];
        if (robot.action != Action::None)
            return;
        const Robot& spec = study_.clusters[static_cast<std::size_t>(r)].robot;

        // 1. Place a held wafer whose next station is free or reserved for it, nearest first.
        int placeArm = -1;
        double placeTurn = kInfinity;
        for (int a = 0; a < robot.armCount; ++a)
        {
            const int x = robot.arms[a];
            if (x < 0)
                continue;
            const Transfer& tr = transferOf(x);
            const auto d = static_cast<std::size_t>(tr.to);
            const bool open = tr.to == Tool::kOutput || (occupant_[d] < 0 && (reserved_[d] < 0 || reserved_[d] == x));
            const double turn = tool_.rotationTime(r, robot.port, tr.toPort);
            if (open && turn < placeTurn)
            {
                placeArm = a;
                placeTurn = turn;
            }
        }
        if (placeArm >= 0)
        {
            const int x = robot.arms[placeArm];
            const Transfer& tr = transferOf(x);
            if (tr.to != Tool::kOutput)
                reserved_[static_cast<std::size_t>(tr.to)] = x;
            addEvent(armName(r, placeArm), x, "wait", "held", heldSince_[static_cast<std::size_t>(x)], t);
            start(robot, Action::Place, x, placeArm, tr.to, t, placeTurn + spec.placeTime);
            return;
        }

        // 2. Pick a finished wafer with a free arm.
        int freeArm = -1, freeArms = 0;
        for (int a = robot.armCount - 1; a >= 0; --a)
            if (robot.arms[a] < 0)
            {
                freeArm = a;
                ++freeArms;
            }
        if (freeArm < 0)
            return;
        using Key = std::tuple<int, double, double, int>;
        Key bestKey{4, 0.0, 0.0, 0};
        int bestWafer = -1, bestStation = -1, bestSwapFor = -1;
        for (const int s : tool_.stationsOn(r))
        {
            const int w = occupant_[static_cast<std::size_t>(s)];
            if (w < 0 || !finished_[static_cast<std::size_t>(w)] || picking_[static_cast<std::size_t>(w)])
                continue;
            const Transfer& tr = transferOf(w);
            if (tr.robot != r)
                continue;
            int rank = -1, swapFor = -1;
            if (isFree(tr.to))
                rank = 1;
            else
            {
                for (int a = 0; a < robot.armCount; ++a)
                {
                    const int x = robot.arms[a];
                    const int reservedFor = reserved_[static_cast<std::size_t>(s)];
                    if (x >= 0 && transferOf(x).to == s && (reservedFor < 0 || reservedFor == x))
                        swapFor = x;
                }
                if (swapFor >= 0)
                    rank = 0;
                else if (robot.armCount == 2 && freeArms == 2)
                {
                    // Swap preparation: worthwhile only if this robot can then take the
                    // wafer out of the next station.
                    const int v = occupant_[static_cast<std::size_t>(tr.to)];
                    if (v >= 0 && reserved_[static_cast<std::size_t>(tr.to)] < 0 && transferOf(v).robot == r)
                        rank = 2;
                }
            }
            if (rank < 0)
                continue;
            const double ready = readyAt_[static_cast<std::size_t>(w)];
            Key key;
            switch (rule_)
            {
            case DispatchRule::EarliestReady:
                key = {rank, ready, 0.0, w};
                break;
            case DispatchRule::RouteOrder:
                key = {rank, -static_cast<double>(step_[static_cast<std::size_t>(w)]), ready, w};
                break;
            case DispatchRule::LaunchOrder:
                key = {rank, static_cast<double>(w), 0.0, w};
                break;
            }
            if (key < bestKey)
            {
                bestKey = key;
                bestWafer = w;
                bestStation = s;
                bestSwapFor = swapFor;
            }
        }
        if (bestWafer < 0)
            return;
        const Transfer& tr = transferOf(bestWafer);
        picking_[static_cast<std::size_t>(bestWafer)] = 1;
        if (std::get<0>(bestKey) == 1 && tr.to != Tool::kOutput)
            reserved_[static_cast<std::size_t>(tr.to)] = bestWafer;
        if (bestSwapFor >= 0)
            reserved_[static_cast<std::size_t>(bestStation)] = bestSwapFor;
        if (bestStation != Tool::kInput)
            addEvent(tool_.stations()[static_cast<std::size_t>(bestStation)].name, bestWafer, "wait", "blocked",
                     readyAt_[static_cast<std::size_t>(bestWafer)], t);
        start(robot, Action::Pick, bestWafer, freeArm, bestStation, t,
              tool_.rotationTime(r, robot.port, tr.fromPort) + spec.pickTime);
    }

    static void start(RobotState& robot, Action action, int w, int arm, int station, double t, double duration)
    {
        robot.action = action;
        robot.wafer = w;
        robot.arm = arm;
        robot.station = station;
        robot.actionStart = t;
        robot.until = t + duration;
    }

    void complete(int r, double t)
    {
        RobotState& robot = robots_[static_cast<std::size_t>(r)];
        const int w = robot.wafer;
        const auto wi = static_cast<std::size_t>(w);
        const Transfer& tr = transferOf(w);
        if (robot.action == Action::Pick)
        {
            const auto s = static_cast<std::size_t>(robot.station);
            occupant_[s] = -1;
            if (robot.station == Tool::kInput && w + 1 < static_cast<int>(order_.size()))
            {
                occupant_[s] = w + 1; // the next wafer of the launch order moves up
                finished_[wi + 1] = 1;
                readyAt_[wi + 1] = t;
            }
            picking_[wi] = 0;
            finished_[wi] = 0;
            robot.arms[robot.arm] = w;
            heldSince_[wi] = t;
            robot.port = tr.fromPort;
            addEvent(armName(r, robot.arm), w, "move", "pick", robot.actionStart, t, tr.fromPort);
        }
        else
        {
            robot.arms[robot.arm] = -1;
            robot.port = tr.toPort;
            addEvent(armName(r, robot.arm), w, "move", "place", robot.actionStart, t, tr.toPort);
            ++step_[wi];
            if (tr.to == Tool::kOutput)
            {
                ++done_;
                lotTime_ = std::max(lotTime_, t);
            }
            else
            {
                const auto d = static_cast<std::size_t>(tr.to);
                occupant_[d] = w;
                reserved_[d] = -1;
                const Station& station = tool_.stations()[d];
                addEvent(station.name, w, "process", station.kind == Station::Kind::Link ? "dwell" : "operation", t,
                         t + tr.processAtTo);
                finishing_.push({t + tr.processAtTo, w});
            }
        }
        robot.action = Action::None;
    }

    std::string waferText(int w) const
    {
        return "wafer " + std::to_string(w + 1) + " (type " + typeOf(w) + ")";
    }

    std::string waitsFor(int w) const
    {
        const Transfer& tr = transferOf(w);
        const auto d = static_cast<std::size_t>(tr.to);
        std::string text = "waits for " + tool_.stations()[d].name;
        if (occupant_[d] >= 0)
            text += " (held by " + waferText(occupant_[d]) + ")";
        else if (reserved_[d] >= 0)
            text += " (reserved for " + waferText(reserved_[d]) + ")";
        if (tr.robot >= 0)
            text += " via robot " + study_.clusters[static_cast<std::size_t>(tr.robot)].id;
        return text;
    }

    std::string describeDeadlock() const
    {
        std::string text;
        auto add = [&text](const std::string& line) { text += (text.empty() ? "" : "; ") + line; };
        for (std::size_t s = 0; s < tool_.stations().size(); ++s)
        {
            const int w = occupant_[s];
            if (w < 0 || s == static_cast<std::size_t>(Tool::kInput))
                continue;
            add(tool_.stations()[s].name + " holds " + waferText(w) + ", finished, " + waitsFor(w));
        }
        for (std::size_t r = 0; r < robots_.size(); ++r)
            for (int a = 0; a < robots_[r].armCount; ++a)
                if (robots_[r].arms[a] >= 0)
                    add(armName(static_cast<int>(r), a) + " holds " + waferText(robots_[r].arms[a]) + ", " +
                        waitsFor(robots_[r].arms[a]));
        const int head = occupant_[Tool::kInput];
        if (head >= 0)
            add("input: wafers " + std::to_string(head + 1) + ".." + std::to_string(order_.size()) +
                " not launched, next " + waferText(head) + " " + waitsFor(head));
        add(std::to_string(done_) + " of " + std::to_string(order_.size()) + " wafers finished at t = " +
            formatNumber(lotTime_, 8) + " s");
        return text;
    }

    const Tool& tool_;
    const Study& study_;
    const LaunchOrder& order_;
    DispatchRule rule_;
    bool record_;
    std::vector<int> step_;
    std::vector<char> finished_, picking_;
    std::vector<double> readyAt_, heldSince_;
    std::vector<int> occupant_, reserved_;
    std::vector<RobotState> robots_;
    std::priority_queue<std::pair<double, int>, std::vector<std::pair<double, int>>, std::greater<>> finishing_;
    int done_ = 0;
    double lotTime_ = 0.0;
    std::vector<GanttEvent> events_;
};

} // namespace

SimulationResult simulate(const Tool& tool, const LaunchOrder& order, DispatchRule rule, bool recordEvents)
{
    for (const int recipe : order)
        if (recipe < 0 || recipe >= static_cast<int>(tool.paths().size()))
            throw InputError("launch order", "no wafer type with index " + std::to_string(recipe));
    Engine engine(tool, order, rule, recordEvents);
    return engine.run(tool.study().simulation.maxEvents);
}

SimulationResult simulate(const Tool& tool, const LaunchOrder& order, bool recordEvents)
{
    return simulate(tool, order, tool.study().simulation.dispatch, recordEvents);
}

} // namespace verstak::cluster
