#include "cluster/simulation.h"

#include "common/output.h"

#include <algorithm>
#include <limits>

namespace verstak::cluster {

namespace {
constexpr Ticks kNever = std::numeric_limits<Ticks>::max();
} // namespace

LotSimulator::LotSimulator(const Tool& tool, DispatchRule rule, int wafers, bool record)
    : tool_(&tool), rule_(rule), record_(record)
{
    const auto n = static_cast<std::size_t>(std::max(0, wafers));
    type_.assign(n, -1);
    step_.assign(n, 0);
    finished_.assign(n, 0);
    picking_.assign(n, 0);
    readyAt_.assign(n, 0);
    heldSince_.assign(n, 0);
    startAt_.assign(n, 0);
    doneAt_.assign(n, 0);
    occupant_.assign(tool.stations().size(), -1);
    reserved_.assign(tool.stations().size(), -1);
    finishing_.reserve(tool.stations().size());
    for (const auto& ring : tool.study().clusters)
    {
        RobotState robot;
        robot.port = ring.robot.homePort;
        robot.armCount = ring.robot.arms;
        robots_.push_back(robot);
    }
    if (n > 0)
    {
        occupant_[Tool::kInput] = 0;
        finished_[0] = 1;
    }
}

LotSimulator::Status LotSimulator::advance()
{
    const int n = wafers();
    const std::int64_t maxSteps = tool_->study().simulation.maxEvents;
    for (;;)
    {
        if (dispatchPending_)
        {
            const int head = occupant_[Tool::kInput];
            if (head >= 0 && type_[static_cast<std::size_t>(head)] < 0)
                return Status::NeedsType;
            for (std::size_t r = 0; r < robots_.size(); ++r)
                dispatch(static_cast<int>(r));
            dispatchPending_ = false;
        }
        if (done_ == n)
            return Status::Finished;
        Ticks next = kNever;
        for (const Finishing& f : finishing_)
            next = std::min(next, f.at);
        for (const auto& robot : robots_)
            if (robot.action != Action::None)
                next = std::min(next, robot.until);
        if (next == kNever)
            return Status::Deadlocked;
        if (++steps_ > maxSteps)
            throw InputError("simulation.max_events",
                             "the lot did not finish within " + std::to_string(maxSteps) +
                                 " simulation steps (raise the bound if the lot is that large)");
        now_ = next;
        for (std::size_t r = 0; r < robots_.size(); ++r)
            if (robots_[r].action != Action::None && robots_[r].until == next)
                complete(static_cast<int>(r));
        for (std::size_t i = 0; i < finishing_.size();)
            if (finishing_[i].at == next)
            {
                const auto w = static_cast<std::size_t>(finishing_[i].wafer);
                finished_[w] = 1;
                readyAt_[w] = next;
                finishing_[i] = finishing_.back();
                finishing_.pop_back();
            }
            else
                ++i;
        dispatchPending_ = true;
    }
}

void LotSimulator::launch(int recipe)
{
    const int head = occupant_[Tool::kInput];
    if (head < 0 || type_[static_cast<std::size_t>(head)] >= 0)
        throw std::logic_error("LotSimulator::launch: no wafer waits for its type");
    type_[static_cast<std::size_t>(head)] = recipe;
    ++launched_;
}

const Transfer& LotSimulator::transferOf(int w) const
{
    const auto wi = static_cast<std::size_t>(w);
    const auto& path = tool_->paths()[static_cast<std::size_t>(type_[wi])];
    return path.transfers[static_cast<std::size_t>(step_[wi])];
}

bool LotSimulator::isFree(int station) const
{
    return station == Tool::kOutput ||
           (occupant_[static_cast<std::size_t>(station)] < 0 && reserved_[static_cast<std::size_t>(station)] < 0);
}

std::string LotSimulator::armName(int r, int arm) const
{
    return "robot " + tool_->study().clusters[static_cast<std::size_t>(r)].id + " arm " + (arm == 0 ? "A" : "B");
}

void LotSimulator::addEvent(std::string resource, int w, const char* kind, const char* action, Ticks start, Ticks end,
                            int port)
{
    if (record_ && end > start)
    {
        const auto& type = tool_->study().recipes[static_cast<std::size_t>(type_[static_cast<std::size_t>(w)])].type;
        events_.push_back({std::move(resource), w + 1, type, kind, action, tool_->seconds(start), tool_->seconds(end), port});
    }
}

void LotSimulator::dispatch(int r)
{
    RobotState& robot = robots_[static_cast<std::size_t>(r)];
    if (robot.action != Action::None)
        return;

    // 1. Place a held wafer whose next station is open: nearest first, then launched first.
    int placeArm = -1;
    Ticks placeTurn = kNever;
    for (int a = 0; a < robot.armCount; ++a)
    {
        const int x = robot.arms[a];
        if (x < 0)
            continue;
        const Transfer& tr = transferOf(x);
        const auto d = static_cast<std::size_t>(tr.to);
        const bool open = tr.to == Tool::kOutput || (occupant_[d] < 0 && (reserved_[d] < 0 || reserved_[d] == x));
        const Ticks turn = tool_->rotationTime(r, robot.port, tr.toPort);
        if (open && (turn < placeTurn || (turn == placeTurn && x < robot.arms[placeArm])))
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
        if (record_)
            addEvent(armName(r, placeArm), x, "wait", "held", heldSince_[static_cast<std::size_t>(x)], now_);
        startAction(robot, Action::Place, x, placeArm, tr.to, placeTurn + tool_->placeTime(r));
        return;
    }

    // 2. Pick a finished wafer with a free arm (A before B), by rank.
    int freeArm = -1, freeArms = 0;
    for (int a = robot.armCount - 1; a >= 0; --a)
        if (robot.arms[a] < 0)
        {
            freeArm = a;
            ++freeArms;
        }
    if (freeArm < 0)
        return;
    struct Key
    {
        int rank = 4;
        Ticks first = 0, second = 0;
        int wafer = 0;
        bool operator<(const Key& o) const
        {
            if (rank != o.rank)
                return rank < o.rank;
            if (first != o.first)
                return first < o.first;
            if (second != o.second)
                return second < o.second;
            return wafer < o.wafer;
        }
    };
    Key bestKey;
    int bestWafer = -1, bestStation = -1, bestSwapFor = -1;
    for (const int s : tool_->stationsOn(r))
    {
        const auto si = static_cast<std::size_t>(s);
        const int w = occupant_[si];
        if (w < 0 || !finished_[static_cast<std::size_t>(w)] || picking_[static_cast<std::size_t>(w)])
            continue;
        const Transfer& tr = transferOf(w);
        if (tr.robot != r)
            continue;
        int rank = -1, swapFor = -1;
        for (int a = 0; a < robot.armCount; ++a)
        {
            const int x = robot.arms[a];
            if (x >= 0 && transferOf(x).to == s && (reserved_[si] < 0 || reserved_[si] == x) &&
                (swapFor < 0 || x < swapFor))
                swapFor = x;
        }
        if (swapFor >= 0)
            rank = 0;
        else if (isFree(tr.to))
            rank = 1;
        else if (robot.armCount == 2 && freeArms == 2)
        {
            // Swap set-up: worthwhile only if this robot then takes the wafer out of D.
            const int v = occupant_[static_cast<std::size_t>(tr.to)];
            if (v >= 0 && reserved_[static_cast<std::size_t>(tr.to)] < 0 && transferOf(v).robot == r)
                rank = 2;
        }
        if (rank < 0)
            continue;
        const Ticks ready = readyAt_[static_cast<std::size_t>(w)];
        Key key;
        switch (rule_)
        {
        case DispatchRule::EarliestReady:
            key = {rank, ready, 0, w};
            break;
        case DispatchRule::RouteOrder:
            key = {rank, -static_cast<Ticks>(step_[static_cast<std::size_t>(w)]), ready, w};
            break;
        case DispatchRule::LaunchOrder:
            key = {rank, static_cast<Ticks>(w), 0, w};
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
    if (bestKey.rank <= 1 && tr.to != Tool::kOutput && isFree(tr.to))
        reserved_[static_cast<std::size_t>(tr.to)] = bestWafer;
    if (bestSwapFor >= 0)
        reserved_[static_cast<std::size_t>(bestStation)] = bestSwapFor;
    if (record_ && bestStation != Tool::kInput)
        addEvent(tool_->stations()[static_cast<std::size_t>(bestStation)].name, bestWafer, "wait", "blocked",
                 readyAt_[static_cast<std::size_t>(bestWafer)], now_);
    startAction(robot, Action::Pick, bestWafer, freeArm, bestStation,
                tool_->rotationTime(r, robot.port, tr.fromPort) + tool_->pickTime(r));
}

void LotSimulator::startAction(RobotState& robot, Action action, int w, int arm, int station, Ticks duration)
{
    robot.action = action;
    robot.wafer = w;
    robot.arm = arm;
    robot.station = station;
    robot.actionStart = now_;
    robot.until = now_ + duration;
}

void LotSimulator::complete(int r)
{
    RobotState& robot = robots_[static_cast<std::size_t>(r)];
    const int w = robot.wafer;
    const auto wi = static_cast<std::size_t>(w);
    const Transfer& tr = transferOf(w);
    if (robot.action == Action::Pick)
    {
        const auto s = static_cast<std::size_t>(robot.station);
        occupant_[s] = -1;
        if (robot.station == Tool::kInput)
            startAt_[wi] = now_;
        if (robot.station == Tool::kInput && w + 1 < wafers())
        {
            occupant_[s] = w + 1; // the next wafer of the launch order moves up
            finished_[wi + 1] = 1;
            readyAt_[wi + 1] = now_;
        }
        picking_[wi] = 0;
        finished_[wi] = 0;
        robot.arms[robot.arm] = w;
        heldSince_[wi] = now_;
        robot.port = tr.fromPort;
        if (record_)
            addEvent(armName(r, robot.arm), w, "move", "pick", robot.actionStart, now_, tr.fromPort);
    }
    else
    {
        robot.arms[robot.arm] = -1;
        robot.port = tr.toPort;
        if (record_)
            addEvent(armName(r, robot.arm), w, "move", "place", robot.actionStart, now_, tr.toPort);
        ++step_[wi];
        if (tr.to == Tool::kOutput)
        {
            ++done_;
            doneAt_[wi] = now_;
            lotTime_ = std::max(lotTime_, now_);
        }
        else
        {
            const auto d = static_cast<std::size_t>(tr.to);
            occupant_[d] = w;
            reserved_[d] = -1;
            const Station& station = tool_->stations()[d];
            if (record_)
                addEvent(station.name, w, "process", station.kind == Station::Kind::Link ? "dwell" : "operation", now_,
                     now_ + tr.processAtTo);
            finishing_.push_back({now_ + tr.processAtTo, w});
        }
    }
    robot.action = Action::None;
}

std::vector<GanttEvent> LotSimulator::takeEvents()
{
    std::stable_sort(events_.begin(), events_.end(),
                     [](const GanttEvent& a, const GanttEvent& b) { return a.start < b.start; });
    return std::move(events_);
}

std::string LotSimulator::waferText(int w) const
{
    const int type = type_[static_cast<std::size_t>(w)];
    return "wafer " + std::to_string(w + 1) +
           (type >= 0 ? " (type " + tool_->study().recipes[static_cast<std::size_t>(type)].type + ")" : "");
}

std::string LotSimulator::waitsFor(int w) const
{
    if (type_[static_cast<std::size_t>(w)] < 0)
        return "not launched";
    const Transfer& tr = transferOf(w);
    const auto d = static_cast<std::size_t>(tr.to);
    std::string text = "waits for " + tool_->stations()[d].name;
    if (occupant_[d] >= 0)
        text += " (held by " + waferText(occupant_[d]) + ")";
    else if (reserved_[d] >= 0)
        text += " (reserved for " + waferText(reserved_[d]) + ")";
    if (tr.robot >= 0)
        text += " via robot " + tool_->study().clusters[static_cast<std::size_t>(tr.robot)].id;
    return text;
}

std::string LotSimulator::deadlockState() const
{
    std::string text;
    auto add = [&text](const std::string& line) { text += (text.empty() ? "" : "; ") + line; };
    for (std::size_t s = 0; s < tool_->stations().size(); ++s)
    {
        const int w = occupant_[s];
        if (w < 0 || s == static_cast<std::size_t>(Tool::kInput))
            continue;
        add(tool_->stations()[s].name + " holds " + waferText(w) + ", finished, " + waitsFor(w));
    }
    for (std::size_t r = 0; r < robots_.size(); ++r)
        for (int a = 0; a < robots_[r].armCount; ++a)
            if (robots_[r].arms[a] >= 0)
                add(armName(static_cast<int>(r), a) + " holds " + waferText(robots_[r].arms[a]) + ", " +
                    waitsFor(robots_[r].arms[a]));
    const int head = occupant_[Tool::kInput];
    if (head >= 0)
        add("input: wafers " + std::to_string(head + 1) + ".." + std::to_string(wafers()) + " not launched, next " +
            waferText(head) + " " + waitsFor(head));
    add(std::to_string(done_) + " of " + std::to_string(wafers()) + " wafers finished at t = " +
        formatNumber(tool_->seconds(lotTime_), 8) + " s");
    return text;
}

SimulationResult simulate(const Tool& tool, const LaunchOrder& order, DispatchRule rule, bool recordEvents)
{
    for (const int recipe : order)
        if (recipe < 0 || recipe >= static_cast<int>(tool.paths().size()))
            throw InputError("launch order", "no wafer type with index " + std::to_string(recipe));
    LotSimulator lot(tool, rule, static_cast<int>(order.size()), recordEvents);
    SimulationResult result;
    LotSimulator::Status status;
    while ((status = lot.advance()) == LotSimulator::Status::NeedsType)
        lot.launch(order[static_cast<std::size_t>(lot.launched())]);
    result.deadlocked = status == LotSimulator::Status::Deadlocked;
    if (result.deadlocked)
        result.deadlockState = lot.deadlockState();
    result.lotTicks = lot.lotTicks();
    result.lotTime = tool.seconds(result.lotTicks);
    result.waferStart = lot.waferStart();
    result.waferDone = lot.waferDone();
    result.steps = lot.steps();
    if (recordEvents)
        result.events = lot.takeEvents();
    return result;
}

SimulationResult simulate(const Tool& tool, const LaunchOrder& order, bool recordEvents)
{
    return simulate(tool, order, tool.study().simulation.dispatch, recordEvents);
}

} // namespace verstak::cluster
