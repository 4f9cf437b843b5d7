#include "ins/trajectory.h"

#include "ins/earth.h"

#include <cmath>

namespace verstak::ins {

std::vector<TrajectoryPoint> sampleTrajectory(const TrajectorySpec& spec, double step, std::size_t steps)
{
    std::vector<TrajectoryPoint> points;
    points.reserve(steps + 1);
    double speed = spec.speed, heading = spec.heading, lat = spec.latitude, east = 0.0, north = 0.0;
    std::size_t segment = 0;
    double segmentStart = 0.0;
    auto motionAt = [&](double t, double& accel, double& turn) {
        while (segment < spec.segments.size() && t >= segmentStart + spec.segments[segment].duration)
            segmentStart += spec.segments[segment++].duration;
        accel = segment < spec.segments.size() ? spec.segments[segment].accel : 0.0;
        turn = segment < spec.segments.size() ? spec.segments[segment].turnRate : 0.0;
    };
    for (std::size_t k = 0; k <= steps; ++k)
    {
        const double t = static_cast<double>(k) * step;
        double accel = 0.0, turn = 0.0;
        motionAt(t, accel, turn);
        TrajectoryPoint p;
        p.t = t;
        p.latitude = lat;
        p.east = east;
        p.north = north;
        p.vE = speed * std::sin(heading);
        p.vN = speed * std::cos(heading);
        p.aE = accel * std::sin(heading) + speed * turn * std::cos(heading);
        p.aN = accel * std::cos(heading) - speed * turn * std::sin(heading);
        points.push_back(p);
        // Advance over [t, t + step] with the motion of this instant (midpoint rule for the track).
        const double newSpeed = std::max(0.0, speed + accel * step);
        const double newHeading = heading + turn * step;
        const double meanSpeed = 0.5 * (speed + newSpeed), meanHeading = 0.5 * (heading + newHeading);
        east += meanSpeed * std::sin(meanHeading) * step;
        north += meanSpeed * std::cos(meanHeading) * step;
        lat += meanSpeed * std::cos(meanHeading) * step / (meridianRadius(lat) + 0.0);
        speed = newSpeed;
        heading = newHeading;
    }
    return points;
}

} // namespace verstak::ins
