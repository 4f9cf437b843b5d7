// The tool of one layout compiled for simulation: stations (input and output load
// locks, process modules, link buffers), each wafer type's full path through them with
// the robot and the ports of every transfer, and the rotation time tables.
//
// Path: input → route modules → output; where two consecutive stations are not on a
// common ring, the shortest chain of link buffers between their clusters is inserted.
// Robot geometry: the ports of a ring are equally spaced; a robot turns the shorter way
// round, so the angle between ports i and j of an n-port ring is 2π·min(|i−j|, n−|i−j|)/n.
#pragma once

#include "cluster/study.h"
#include "cluster/timebase.h"

#include <limits>
#include <string>
#include <vector>

namespace verstak::cluster {

struct Station
{
    enum class Kind { Input, Output, Module, Link };
    Kind kind = Kind::Module;
    std::string name;                 ///< "input", "output", "module 3", "link L12"
    std::vector<PortRef> ports;       ///< one port, or two for a link
    int portOn(int cluster) const;    ///< −1 when the station is not on that ring
};

/// One robot transfer of a wafer from path[k] to path[k+1].
struct Transfer
{
    int from = 0;                     ///< station index
    int to = 0;
    int robot = 0;                    ///< = cluster index of the common ring
    int fromPort = 0;
    int toPort = 0;
    Ticks processAtTo = 0;            ///< time spent at `to` after the placement (operation, dwell; 0 at output)
};

struct WaferPath
{
    std::vector<int> stations;        ///< input, …, output
    std::vector<Transfer> transfers;  ///< stations.size() − 1 transfers
    // The path alone (no waiting; its first robot faces its home port at t = 0): the
    // earliest any wafer of the type can reach each step.
    std::vector<Ticks> pickedAt;      ///< end of the pick out of stations[k] (last: unused)
    std::vector<Ticks> placedAt;      ///< end of the placement into stations[k] (0: unused)
    Ticks flow = 0;                   ///< placedAt.back()
    /// Per transfer index k and robot: Σ (pick + place) of the transfers k.. by that robot,
    /// and the least time after one of their placements to the end (flow − placedAt).
    std::vector<std::vector<Ticks>> handlingFrom, tailFrom;
};

/// The tick of a study's times (layout-independent: durations, pick/place, ω).
TimeBase studyTimeBase(const Study& study);

/// Keeps a pointer to the study: the study must outlive the tool. All times in ticks of
/// timeBase() (exact, see cluster/timebase.h).
class Tool
{
public:
    Tool(const Study& study, const Layout& layout);
    /// The same with the study's time base computed once (layout searches build many tools).
    Tool(const Study& study, const Layout& layout, const TimeBase& timeBase);

    static constexpr int kInput = 0;
    static constexpr int kOutput = 1;

    const Study& study() const { return *study_; }
    const Layout& layout() const { return layout_; }
    const std::vector<Station>& stations() const { return stations_; }
    const std::vector<WaferPath>& paths() const { return paths_; }  ///< per recipe
    int moduleStation(int module) const { return 2 + module; }
    const TimeBase& timeBase() const { return timeBase_; }
    double seconds(Ticks t) const { return timeBase_.seconds(t); }
    /// Rotation time of a cluster's robot between two of its ports: the number of port
    /// pitches the shorter way round × the pitch time.
    Ticks rotationTime(int cluster, int fromPort, int toPort) const
    {
        return rotation_[static_cast<std::size_t>(cluster)][static_cast<std::size_t>(fromPort * ports_[static_cast<std::size_t>(cluster)] + toPort)];
    }
    Ticks pickTime(int cluster) const { return pick_[static_cast<std::size_t>(cluster)]; }
    Ticks placeTime(int cluster) const { return place_[static_cast<std::size_t>(cluster)]; }
    /// Port pitches between two ports of a ring, the shorter way round.
    static int pitches(int ports, int fromPort, int toPort);
    /// Stations with a port on the ring of `cluster` (the ones its robot serves).
    const std::vector<int>& stationsOn(int cluster) const { return stationsOn_[static_cast<std::size_t>(cluster)]; }

private:
    const Study* study_;
    Layout layout_;
    TimeBase timeBase_;
    std::vector<Ticks> pick_, place_;
    std::vector<Station> stations_;
    std::vector<WaferPath> paths_;
    std::vector<int> ports_;
    std::vector<std::vector<Ticks>> rotation_;
    std::vector<std::vector<int>> stationsOn_;
};

/// Lower bound on the lot time of any launch order, any dispatching and any blocking on
/// this tool (the argument is in lowerBound() in model.cpp): the maximum of
///   * every wafer type's path alone;
///   * every module and link buffer: the single-machine bound over its visits (earliest
///     start of a placement into it + Σ (place + operation + pick) + shortest remaining
///     path), maximised over subsets of the visiting types;
///   * every robot: earliest first pick + Σ (pick + place) + the fewest turns between
///     ports its arms allow + shortest remaining path after its last placement;
///   * every pair of stations a → b that all wafers through them visit in that order: a
///     two-machine relaxation, minimised over every sequence of the wafers on a.
struct LowerBound
{
    Ticks ticks = 0;
    double value = 0.0;               ///< s
    std::string bottleneck;           ///< the resource (or "path of type X") that gives it
};
/// With `target`: the pair relaxations stop refining once the bound cannot reach it, so
/// the result is exact for the question "bound ≥ target?" and still a valid bound.
/// Without `pairs`: no pair relaxations (much cheaper, weaker; still a bound).
LowerBound lowerBound(const Tool& tool, Ticks target = std::numeric_limits<Ticks>::max(), bool pairs = true);

} // namespace verstak::cluster
