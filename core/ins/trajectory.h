// The vehicle's horizontal motion for a simulated scenario: an initial speed and heading,
// then segments of constant along-track acceleration and turn rate (straight flight,
// turns, manoeuvres; no segments and zero speed = static). The error models need the
// accelerations and the latitude; the map plot needs the track.
#pragma once

#include <vector>

namespace verstak::ins {

struct MotionSegment
{
    double duration = 0.0; ///< s
    double accel = 0.0;    ///< m/s², along track
    double turnRate = 0.0; ///< rad/s, positive to the right (clockwise seen from above)
};

struct TrajectorySpec
{
    double latitude = 0.0; ///< rad, at the start
    double speed = 0.0;    ///< m/s, at the start
    double heading = 0.0;  ///< rad from north, clockwise
    std::vector<MotionSegment> segments; ///< after the last one the motion goes on uniformly
};

struct TrajectoryPoint
{
    double t = 0.0;
    double latitude = 0.0;           ///< rad
    double east = 0.0, north = 0.0;  ///< m from the start
    double vE = 0.0, vN = 0.0;       ///< m/s
    double aE = 0.0, aN = 0.0;       ///< m/s², including the centripetal part of turns
};

/// The trajectory at t = k·step, k = 0..steps.
std::vector<TrajectoryPoint> sampleTrajectory(const TrajectorySpec& spec, double step, std::size_t steps);

} // namespace verstak::ins
