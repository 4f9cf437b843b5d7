// Cluster study: a multicluster tool (rings of equally spaced ports around dual-arm
// robots, linked by transfer buffers, with input and output load locks), module-to-port
// layouts, recipes (routes with durations), the lot, and the search settings.
//
// Every modelling constant is a field of the study file — robot speed, pick and place
// times, the robot's rest port, buffer dwell, dispatching rule, event bound, search
// limits — so nothing that shapes a lot time is hidden in code. parseStudy() validates
// everything with errors that name the field.
#pragma once

#include "io/json.h"

#include <cstdint>
#include <string>
#include <vector>

namespace verstak::cluster {

/// A place on a ring: cluster index and port index (0-based) around its robot.
struct PortRef
{
    int cluster = 0;
    int port = 0;
    bool operator==(const PortRef&) const = default;
};

struct Robot
{
    int arms = 2;             ///< end effectors: 2 = dual-arm (swap possible), 1 = single-arm
    double omega = 0.0;       ///< rotation speed ω, rad/s
    double pickTime = 0.0;    ///< s, taking a wafer from a port once the robot faces it
    double placeTime = 0.0;   ///< s, putting a wafer into a port once the robot faces it
    int homePort = 0;         ///< where the robot faces at t = 0
};

struct ClusterRing
{
    std::string id;
    int ports = 0;            ///< equally spaced: neighbouring ports are 2π/ports apart
    Robot robot;
};

/// A transfer buffer between two clusters; it occupies one port on each ring and holds
/// one wafer at a time.
struct Link
{
    std::string id;
    PortRef a;
    PortRef b;
    double dwellTime = 0.0;   ///< s a wafer stays in the buffer before it may be picked
};

struct Operation
{
    int module = 0;           ///< index into Study::modules
    double duration = 0.0;    ///< s
};

struct Recipe
{
    std::string type;         ///< wafer type id, e.g. "1"
    std::vector<Operation> route;
    int count = 0;            ///< wafers of this type in the lot
};

struct Layout
{
    std::string name;
    std::vector<PortRef> modulePorts;  ///< per module (same order as Study::modules)
};

/// How an idle robot chooses among wafers it could pick up (placements of wafers it
/// already holds always come first, nearest port first).
enum class DispatchRule
{
    EarliestReady, ///< the wafer that has been waiting longest (earliest finish time)
    RouteOrder,    ///< the wafer furthest along its route (downstream first), then earliest ready
    LaunchOrder,   ///< the wafer launched first (FIFO over the lot)
};
std::string dispatchRuleId(DispatchRule rule);

struct SimulationSettings
{
    DispatchRule dispatch = DispatchRule::RouteOrder;
    std::int64_t maxEvents = 0;  ///< bound on simulation steps: exceeding it is an error, never a hang
};

/// How every launch order of a lot is searched (when there are ≤ exhaustive_limit).
enum class OrderMethod
{
    Exhaustive,     ///< every order simulated from the start: the reference
    PrefixTree,     ///< every order, common prefixes simulated once: the same lot times, fewer events
    BranchAndBound, ///< prefix tree cut by bounds: the same best and worst order, no histogram
};
std::string orderMethodId(OrderMethod method);

struct ScheduleSearchSettings
{
    OrderMethod method = OrderMethod::Exhaustive;
    std::int64_t exhaustiveLimit = 0;   ///< enumerate all orders when their number is ≤ this
    int threads = 0;                    ///< 0 = all hardware threads
    std::uint64_t seed = 0;             ///< heuristic: random-restart local search seed
    int restarts = 0;                   ///< heuristic: restarts (each also one histogram sample)
    int localSearchEvaluations = 0;     ///< heuristic: simulations per restart
    int histogramBins = 0;
};

struct LayoutSearchSettings
{
    std::vector<int> movableModules;    ///< permuted over their ports in the base layout
    int baseLayout = 0;                 ///< index into Study::layouts
    int localSearchLayouts = 0;         ///< budget of the incumbent's local search (layouts searched)
};

struct Study
{
    std::string name;
    std::string description;
    std::vector<ClusterRing> clusters;
    std::vector<Link> links;
    PortRef input;
    PortRef output;
    std::vector<std::string> modules;   ///< module names, e.g. "1".."10"
    std::vector<Layout> layouts;
    std::vector<Recipe> recipes;
    SimulationSettings simulation;
    ScheduleSearchSettings scheduleSearch;
    LayoutSearchSettings layoutSearch;
};

/// Read and validate a study. InputError names the field, e.g.
/// "study.json: recipes[0].route[3].module: unknown module 'X'".
Study parseStudy(const Json& study, const std::string& source);

/// "1-2-3-…" route text of a recipe with module names.
std::string routeText(const Study& study, const Recipe& recipe);

} // namespace verstak::cluster
