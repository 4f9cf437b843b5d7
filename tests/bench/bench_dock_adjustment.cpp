// bench_dock_adjustment: the rigorous adjustment of a 200-point, 6-station network
// (2400 angles + 18 given station coordinates, 618 unknowns; Gauss–Newton to 1e-10 m,
// cofactors, residuals, redundancy numbers, w-tests), in observations per second, next to
// the minimum-distance solution and the plane + trigonometric-height solution of the same
// points in the same run (thread CPU time, best of several).
//
//   bench_dock_adjustment [--points N] [--stations K] [--repeat R]
#include "../core/dock_synthetic.h"

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <string>

using namespace dock_test;

namespace {

/// The thread's CPU time, s: on a machine shared with builds the wall clock mostly measures
/// the others (both solutions run on one thread).
double cpuSeconds()
{
    timespec now{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
    return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

std::string fixed(double value, int decimals)
{
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
    return buffer;
}

/// The best of `repeat` timings of `work`, seconds.
template <typename Work>
double best(int repeat, Work&& work)
{
    double seconds = 1e30;
    for (int r = 0; r < repeat; ++r)
    {
        const double start = cpuSeconds();
        work();
        seconds = std::min(seconds, cpuSeconds() - start);
    }
    return seconds;
}

} // namespace

int main(int argc, char** argv)
{
    int points = 200, stations = 6, repeat = 5;
    for (int i = 1; i + 1 < argc; i += 2)
    {
        const std::string option = argv[i];
        if (option == "--points")
            points = std::stoi(argv[i + 1]);
        else if (option == "--stations")
            stations = std::stoi(argv[i + 1]);
        else if (option == "--repeat")
            repeat = std::stoi(argv[i + 1]);
        else
        {
            std::cerr << "unknown option " << option << "\n";
            return 2;
        }
    }
    try
    {
        Study study = parseStudy(network(stations, points, 5.0, Vec3(3, 3, 2)), "bench.json");
        std::mt19937_64 random(2024);
        study.measured = parseMeasuredAnglesCsv(csv(sightings(study, &random)), "bench.csv");
        const std::size_t angles = 2 * study.measured.size();

        Solved solved;
        const double adjustSeconds = best(repeat, [&] { solved = solve(study); });
        const Adjustment& a = solved.adjustment;
        const std::size_t observations = a.observations.size();

        std::vector<PointSolution> answers(solved.targets.size());
        const double minSeconds = best(repeat * 20, [&] {
            for (std::size_t t = 0; t < solved.targets.size(); ++t)
                answers[t] = *minimumDistancePoint(study, solved.targets[t].sightings, RayWeighting::Equal);
        });
        double largest = 0.0;
        for (std::size_t t = 0; t < answers.size(); ++t)
            largest = std::max(largest, (answers[t].point - a.points[t].position).norm());
        const double planeSeconds = best(repeat * 20, [&] {
            for (std::size_t t = 0; t < solved.targets.size(); ++t)
                answers[t] = *planeTrigPoint(study, solved.targets[t].sightings);
        });

        std::cout << "bench_dock_adjustment — " << points << " points, " << stations << " stations, " << angles
                  << " angles + " << observations - angles << " station coordinates, " << a.unknowns
                  << " unknowns, r = " << a.redundancy << ", " << a.iterations << " iterations, σ̂0² = "
                  << fixed(a.sigma0Squared, 3) << "\n\n";
        std::cout << "| solution | time, ms | observations/s | vs minimum distance |\n|---|---|---|---|\n";
        std::cout << "| least-squares adjustment (with cofactors, residuals, r_i, w-tests) | "
                  << fixed(adjustSeconds * 1e3, 2) << " | " << fixed(observations / adjustSeconds, 0) << " | "
                  << fixed(adjustSeconds / minSeconds, 1) << "× the time |\n";
        std::cout << "| minimum distance (per point) | " << fixed(minSeconds * 1e3, 3) << " | "
                  << fixed(angles / minSeconds, 0) << " | 1 |\n";
        std::cout << "| plane intersection + trigonometric heights | " << fixed(planeSeconds * 1e3, 3) << " | "
                  << fixed(angles / planeSeconds, 0) << " | " << fixed(planeSeconds / minSeconds, 2) << "× |\n";
        std::cout << "\nlargest difference minimum distance − adjustment: " << fixed(largest * 1e3, 3) << " mm\n";
        return 0;
    }
    catch (const std::exception& error)
    {
        std::cerr << "bench_dock_adjustment: " << error.what() << "\n";
        return 1;
    }
}
