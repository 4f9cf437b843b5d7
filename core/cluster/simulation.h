// Deterministic discrete-event simulation of one lot on one tool.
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
// * Dual-arm swap: a robot holding wafer X for station S, where a finished wafer W sits,
//   picks W with its free arm and then places X into S without turning (both end
//   effectors reach the port it faces). A dual-arm robot with both arms free may also pick
//   a finished wafer whose next station is still occupied, to swap it in there.
// * Blocking: a finished wafer stays in its station until a robot picks it; a robot picks
//   a wafer only if its next station is free (and reserves it), or for a swap as above.
// * An idle robot first places a wafer it holds whose station is free (nearest port
//   first), else picks by rank: swap picks, then picks into free stations, then swap
//   preparations; within a rank by the study's dispatching rule, then by launch position.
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
    double start = 0.0;
    double end = 0.0;
    int port = -1;          ///< moves: the port the robot faces during the pick or place
};

struct SimulationResult
{
    bool deadlocked = false;
    std::string deadlockState;      ///< set when deadlocked
    double lotTime = 0.0;           ///< end of the last placement into the output load lock
    std::int64_t steps = 0;
    std::vector<GanttEvent> events; ///< only when asked for
};

/// Simulate one lot with the study's dispatching rule and event bound. Throws InputError
/// ("simulation.max_events") if the bound is exceeded; a deadlock is a result, not a throw.
SimulationResult simulate(const Tool& tool, const LaunchOrder& order, bool recordEvents = false);
/// The same with another dispatching rule.
SimulationResult simulate(const Tool& tool, const LaunchOrder& order, DispatchRule rule, bool recordEvents);

} // namespace verstak::cluster
