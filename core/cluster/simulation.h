// Deterministic discrete-event simulation of one lot on one tool, in exact integer ticks
// (cluster/timebase.h): two events at the same instant have equal times.
//
// Model (all times from the study):
// * The input load lock holds the whole lot; wafers leave it in the launch order. The
//   output load lock takes any number of wafers. Modules and link buffers hold one wafer.
// * A robot faces one port at a time. It starts facing its home port and rests where its
//   last action ended. Picking at port p: turn from where it faces to p (angle/ω), then
//   pick_s. Placing at port q: turn to q, then place_s. A transfer S→D by itself therefore
//   takes angle(S, D)/ω + pick_s + place_s after the robot faces S.
// * Both end effectors reach the port the robot faces; a pick uses arm A if it is free,
//   else arm B. Gantt rows are per arm: moves (pick/place) and 'held' waits on it.
// * A wafer occupies a station from the end of its placement to the end of its pick.
// * Blocking: a finished wafer stays in its station until a robot picks it. A robot picks
//   a wafer only if its next station is free (neither occupied nor reserved), and then
//   reserves that station for it — or for a swap (below).
// * Dual-arm swap: a robot holding wafer X for station S, where a finished wafer W sits,
//   picks W with its free arm and then places X into S without turning (both end
//   effectors reach the port it faces). S is reserved for X from the start of that pick,
//   so no other robot (at a link buffer used in both directions) can fill it meanwhile;
//   if W's next station is free it is reserved for W as well.
//
// Dispatching — an idle robot, at every event, in cluster order (a robot that chooses
// first may reserve a station the next one wanted):
//  1. Place a held wafer whose next station is open (free, or reserved for that wafer;
//     the output always), the nearest port first; two equally near: the wafer launched
//     first.
//  2. Else pick, with a free arm, a finished wafer W from a station S it serves, by rank:
//       0 swap pick   — a wafer X the robot holds waits for S (whether or not W's next
//                       station is free: freeing S for X comes first);
//       1 free pick   — W's next station is free;
//       2 swap set-up — both arms free, W's next station D holds a wafer that this robot
//                       moves next, and D is not reserved (the robot then swaps W into D).
//     Within a rank by the study's dispatching rule (earliest_ready: the wafer finished
//     first; route_order: the wafer furthest along its path, then finished first;
//     launch_order), then by launch position.
// * Same-instant events: at time t, first the robot actions that end at t complete (in
//   cluster order), then every operation or dwell that ends at t finishes, then the idle
//   robots dispatch as above.
// * Deadlock: nothing is in progress and the lot is not finished. The result then says
//   which wafer holds which station or arm and what each waits for. More steps than
//   simulation.max_events is reported as an InputError naming that field.
#pragma once

#include "cluster/model.h"
#include "common/error.h"

#include <cstdint>
#include <string>
#include <vector>

namespace verstak::cluster {

/// A lot that cannot finish with this layout, launch order and dispatching rule.
class DeadlockError : public InputError
{
public:
    DeadlockError(const std::string& where, const std::string& state)
        : InputError(where, "deadlock — " + state), state_(state)
    {
    }
    const std::string& state() const { return state_; }

private:
    std::string state_;
};

/// Launch order: recipe index of each wafer, first launched first.
using LaunchOrder = std::vector<int>;

struct GanttEvent
{
    std::string resource;   ///< "module 3", "link L12", "robot C1 arm A"
    int wafer = 0;          ///< launch position, 1-based
    std::string type;       ///< wafer type id
    std::string kind;       ///< "process", "move" or "wait"
    std::string action;     ///< process: "operation"/"dwell"; move: "pick"/"place"; wait: "blocked"/"held"
    double start = 0.0;     ///< s
    double end = 0.0;
    int port = -1;          ///< moves: the port the robot faces during the pick or place
};

struct SimulationResult
{
    bool deadlocked = false;
    std::string deadlockState;      ///< set when deadlocked
    Ticks lotTicks = 0;             ///< end of the last placement into the output load lock
    double lotTime = 0.0;           ///< the same in s
    std::vector<Ticks> waferStart;  ///< per launch position: end of its pick out of the input
    std::vector<Ticks> waferDone;   ///< per launch position: end of its placement into the output
    std::int64_t steps = 0;
    std::vector<GanttEvent> events; ///< only when asked for
};

/// The simulation as a state that can be copied and continued: it runs until the wafer
/// at the head of the input needs its type (launch()), so every launch order with a
/// common prefix shares the simulation of that prefix (snapshot = copy).
class LotSimulator
{
public:
    enum class Status { NeedsType, Finished, Deadlocked };

    LotSimulator(const Tool& tool, DispatchRule rule, int wafers, bool record = false);

    /// Run until the head of the input needs its type, or the lot finishes or deadlocks.
    /// Throws InputError ("simulation.max_events") beyond the study's step bound.
    Status advance();
    /// The type (recipe index) of the wafer now at the head of the input.
    void launch(int recipe);

    int launched() const { return launched_; }
    int wafers() const { return static_cast<int>(type_.size()); }
    Ticks now() const { return now_; }
    Ticks lotTicks() const { return lotTime_; }
    std::int64_t steps() const { return steps_; }
    const std::vector<Ticks>& waferStart() const { return startAt_; }
    const std::vector<Ticks>& waferDone() const { return doneAt_; }
    std::string deadlockState() const;
    std::vector<GanttEvent> takeEvents();

    /// Lower bound on the lot time of every continuation, `remaining[r]` = wafers of
    /// type r still to launch (the head included). Valid at a NeedsType pause (the
    /// argument is in simulation_bounds.cpp).
    Ticks lowerBound(const std::vector<int>& remaining) const;
    /// Upper bound on the lot time of every continuation that does not deadlock.
    Ticks upperBound(const std::vector<int>& remaining) const;

private:
    enum class Action : std::uint8_t { None, Pick, Place };
    struct RobotState
    {
        int port = 0;
        int armCount = 2;
        int arms[2] = {-1, -1};      ///< wafer on each end effector, −1 = empty
        Action action = Action::None;
        Ticks actionStart = 0;
        Ticks until = 0;
        int wafer = -1;
        int arm = -1;
        int station = -1;
    };
    struct Finishing
    {
        Ticks at;
        int wafer;
    };

    const Transfer& transferOf(int w) const;
    bool isFree(int station) const;
    void dispatch(int r);
    void startAction(RobotState& robot, Action action, int w, int arm, int station, Ticks duration);
    void complete(int r);
    void addEvent(std::string resource, int w, const char* kind, const char* action, Ticks start, Ticks end,
                  int port = -1);
    std::string armName(int r, int arm) const;
    std::string waferText(int w) const;
    std::string waitsFor(int w) const;

    const Tool* tool_;
    DispatchRule rule_;
    bool record_;
    bool dispatchPending_ = true;
    int launched_ = 0;
    int done_ = 0;
    Ticks now_ = 0;
    Ticks lotTime_ = 0;
    std::int64_t steps_ = 0;
    std::vector<int> type_;          ///< per launch position, −1 until launched
    std::vector<int> step_;          ///< index of the wafer's next transfer
    std::vector<char> finished_, picking_;
    std::vector<Ticks> readyAt_, heldSince_, startAt_, doneAt_;
    std::vector<int> occupant_, reserved_;
    std::vector<RobotState> robots_;
    std::vector<Finishing> finishing_;
    std::vector<GanttEvent> events_;
};

/// Simulate one lot with the study's dispatching rule and event bound. Throws InputError
/// ("simulation.max_events") if the bound is exceeded; a deadlock is a result, not a throw.
SimulationResult simulate(const Tool& tool, const LaunchOrder& order, bool recordEvents = false);
/// The same with another dispatching rule.
SimulationResult simulate(const Tool& tool, const LaunchOrder& order, DispatchRule rule, bool recordEvents);

} // namespace verstak::cluster
