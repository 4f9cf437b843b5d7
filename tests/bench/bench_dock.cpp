// bench_dock: Monte Carlo trials per second of the full nonlinear measurement chain (all
// cores and one thread) and the time of the 200 × 200 placement heat map, against the
// NumPy peer (tests/bench/dock_numpy.py) on the same study in the same run, printed as one
// table.
//
//   bench_dock [--python-peer tests/bench/dock_numpy.py] [--python /usr/bin/python3]
//              [--trials N] [--repeats R] [--only network|isolated|heat-map [--threads T]]
//
// Timing, the same on both sides: one warm-up call, then the median of R timed calls
// (R = 7 for the Monte Carlo, 3R for the heat map, which takes milliseconds). The one- and
// two-thread Monte Carlo runs take the same trials and alternate, so that a slow spell of
// the machine (another process, the clock ramping) falls on both and not on their ratio.
//
// --only runs just that piece once, on T threads (default 1), without the peer: the profiling entry
// (valgrind --tool=callgrind bench_dock --only network --trials 40000).
//
// The chain is point P3 of resources/studies/dock/network.json (two network stations,
// pose, drawing, angle and station errors, uniform within the passport limits); the
// isolated-bases chain (P3 tied through 8 common points by a Helmert fit) is timed too.
#include "dock/analysis.h"
#include "dock/run.h"
#include "dock/study.h"
#include "io/json.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include <unistd.h>

using namespace verstak;
using namespace verstak::dock;

namespace {

/// Run exactly `trials` trials: a vanishing tolerance never stabilises, max_trials stops it.
MonteCarloResult fixedTrials(const MeasurementChain& chain, const Study& study, long long trials, int threads)
{
    MonteCarloSettings settings = study.monteCarlo;
    settings.tolerance = 1e-30;
    settings.maxTrials = trials;
    settings.threads = threads;
    return monteCarlo(chain, settings, 1);
}

/// Median wall time in seconds of `repeats` calls after one warm-up call.
template <typename Call>
double medianSeconds(int repeats, Call&& call)
{
    call();
    std::vector<double> times;
    for (int r = 0; r < repeats; ++r)
    {
        const auto started = std::chrono::steady_clock::now();
        call();
        times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
    }
    std::sort(times.begin(), times.end());
    return times[times.size() / 2];
}

double median(std::vector<double> values)
{
    std::sort(values.begin(), values.end());
    return values[values.size() / 2];
}

std::string fixed(double value, int decimals)
{
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
    return buffer;
}

} // namespace

int main(int argc, char** argv)
{
    std::string peer = std::string(VERSTAK_SOURCE_DIR) + "/tests/bench/dock_numpy.py";
    std::string python = "/usr/bin/python3";
    // 2·10⁶ trials (0.15 s on two threads): with 4·10⁵ the threads' start and the final
    // selections weighed enough that two runs a minute apart gave 1.92× and 1.65×.
    long long trials = 2'000'000;
    int repeats = 7;
    std::string only;
    int onlyThreads = 1;
    for (int i = 1; i + 1 < argc; i += 2)
    {
        const std::string option = argv[i];
        if (option == "--python-peer")
            peer = argv[i + 1];
        else if (option == "--python")
            python = argv[i + 1];
        else if (option == "--trials")
            trials = std::stoll(argv[i + 1]);
        else if (option == "--repeats")
            repeats = std::max(1, std::stoi(argv[i + 1]));
        else if (option == "--threads")
            onlyThreads = std::stoi(argv[i + 1]);
        else if (option == "--only")
            only = argv[i + 1];
        else
        {
            std::cerr << "unknown option " << option << "\n";
            return 2;
        }
    }
    try
    {
        const std::string source = std::string(VERSTAK_SOURCE_DIR) + "/resources/studies/dock/";
        const Study network = parseStudy(loadJsonFile(source + "network.json"), source + "network.json");
        const Study isolated = parseStudy(loadJsonFile(source + "isolated.json"), source + "isolated.json");
        const std::size_t point = network.heatMap->point;
        const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));

        if (!only.empty())
        {
            if (only == "network" || only == "isolated")
            {
                const Study& study = only == "network" ? network : isolated;
                const MonteCarloResult run =
                    fixedTrials(MeasurementChain(study, study.heatMap->point), study, trials, onlyThreads);
                std::cout << only << ": " << run.trials << " trials in " << fixed(run.seconds, 3) << " s\n";
            }
            else if (only == "heat-map")
            {
                HeatMapSettings grid = *network.heatMap;
                grid.nx = grid.ny = 200;
                std::cout << "heat map 200×200: " << fixed(heatMap(network, grid, onlyThreads).seconds * 1e3, 2)
                          << " ms\n";
            }
            else
                throw std::runtime_error("--only: expected network, isolated or heat-map, found '" + only + "'");
            return 0;
        }
        const MeasurementChain chain(network, point);
        // One and all threads alternating on the same trials, after a warm-up of each.
        MonteCarloResult all = fixedTrials(chain, network, trials, 0);
        fixedTrials(chain, network, trials, 1);
        std::vector<double> allTimes, singleTimes;
        for (int r = 0; r < repeats; ++r)
        {
            for (const int threads : {1, 0})
            {
                const auto started = std::chrono::steady_clock::now();
                const MonteCarloResult run = fixedTrials(chain, network, trials, threads);
                (threads == 0 ? allTimes : singleTimes)
                    .push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
                if (threads == 0)
                    all = run;
            }
        }
        const double allSeconds = median(allTimes), singleSeconds = median(singleTimes);
        const MeasurementChain tied(isolated, isolated.heatMap->point);
        long long tiedTrials = 0;
        const double tiedSeconds =
            medianSeconds(repeats, [&] { tiedTrials = fixedTrials(tied, isolated, trials / 8, 0).trials; });

        HeatMapSettings grid = *network.heatMap;
        grid.nx = grid.ny = 200;
        HeatMap map;
        const int heatRepeats = 3 * repeats;
        const double heatSeconds = medianSeconds(heatRepeats, [&] { map = heatMap(network, grid, 0); });

        // ---- the NumPy peer on the same chain ----
        const CharacteristicPoint& p = network.points[point];
        Json params;
        params["pose"] = {network.pose.offset(0), network.pose.offset(1), network.pose.offset(2),
                          network.pose.yaw,       network.pose.pitch,     network.pose.roll};
        params["drawing"] = {p.drawing(0), p.drawing(1), p.drawing(2)};
        std::size_t movingSlot = 0;
        params["stations"] = Json::array();
        for (std::size_t s = 0; s < p.stations.size(); ++s)
        {
            const Vec3& T = network.stations[p.stations[s]].position;
            params["stations"].push_back({T(0), T(1), T(2)});
            if (p.stations[s] == grid.movingStation)
                movingSlot = s;
        }
        const ErrorLimits& e = network.errors;
        params["limits"] = {{"offset", {e.offset(0), e.offset(1), e.offset(2)}},
                            {"attitude", {e.attitude(0), e.attitude(1), e.attitude(2)}},
                            {"drawing", {e.drawing(0), e.drawing(1), e.drawing(2)}},
                            {"angle", e.angle},
                            {"station", {e.station(0), e.station(1), e.station(2)}}};
        params["trials"] = trials;
        params["repeats"] = repeats;
        params["heat_repeats"] = heatRepeats;
        params["grid"] = {{"x_min", network.predockXMin}, {"x_max", network.predockXMax},
                          {"y_min", network.predockYMin}, {"y_max", network.predockYMax},
                          {"nx", grid.nx},                {"ny", grid.ny},
                          {"moving", movingSlot}};
        const auto dir = std::filesystem::temp_directory_path() / ("bench_dock_" + std::to_string(::getpid()));
        std::filesystem::create_directories(dir);
        const std::string paramsPath = (dir / "params.json").string();
        std::ofstream(paramsPath) << params.dump();
        Json peerResult;
        std::string peerError;
        if (FILE* pipe = ::popen((python + " " + peer + " " + paramsPath).c_str(), "r"))
        {
            std::string output;
            char buffer[4096];
            while (std::fgets(buffer, sizeof buffer, pipe))
                output += buffer;
            const int status = ::pclose(pipe);
            try
            {
                if (status != 0)
                    throw std::runtime_error("exit status " + std::to_string(status));
                peerResult = Json::parse(output);
            }
            catch (const std::exception& error)
            {
                peerError = std::string("NumPy peer failed: ") + error.what();
            }
        }
        else
            peerError = "cannot start " + python;
        std::filesystem::remove_all(dir);

        const double rate = static_cast<double>(all.trials) / allSeconds;
        const double singleRate = static_cast<double>(all.trials) / singleSeconds;
        std::cout << "bench_dock — point " << p.name << " of network.json, " << cores << " cores; median of "
                  << repeats << " runs of " << trials << " trials (heat map: of " << heatRepeats
                  << " runs), each after a warm-up, on both sides\n\n";
        std::cout << "| task | verstak (C++) | NumPy | C++ / NumPy |\n|---|---|---|---|\n";
        const bool havePeer = peerError.empty();
        const double peerRate =
            havePeer ? peerResult["trials"].get<double>() / peerResult["mc_seconds"].get<double>() : 0;
        std::cout << "| Monte Carlo, network chain, trials/s (all cores) | " << fixed(rate, 0) << " | "
                  << (havePeer ? fixed(peerRate, 0) : "—") << " | " << (havePeer ? fixed(rate / peerRate, 2) + "×" : "—")
                  << " |\n";
        std::cout << "| Monte Carlo, network chain, trials/s (1 thread) | " << fixed(singleRate, 0) << " | | |\n";
        std::cout << "| Monte Carlo, all cores / 1 thread | " << fixed(rate / singleRate, 2) << "× | | |\n";
        std::cout << "| Monte Carlo, isolated chain (Helmert, 8 common points), trials/s | "
                  << fixed(static_cast<double>(tiedTrials) / tiedSeconds, 0) << " | | |\n";
        const double peerHeat = havePeer ? peerResult["heat_seconds"].get<double>() : 0;
        std::cout << "| heat map 200×200, ms | " << fixed(heatSeconds * 1e3, 2) << " | "
                  << (havePeer ? fixed(peerHeat * 1e3, 2) : "—") << " | "
                  << (havePeer ? fixed(peerHeat / heatSeconds, 2) + "× faster" : "—") << " |\n";
        std::cout << "\nagreement: σ x/y/z C++ " << fixed(all.std(0) * 1e3, 4) << " / " << fixed(all.std(1) * 1e3, 4)
                  << " / " << fixed(all.std(2) * 1e3, 4) << " mm";
        if (havePeer)
        {
            const auto s = peerResult["mc_std_mm"];
            std::cout << ", NumPy " << fixed(s[0].get<double>(), 4) << " / " << fixed(s[1].get<double>(), 4) << " / "
                      << fixed(s[2].get<double>(), 4) << " mm; heat-map best C++ " << fixed(map.bestError * 1e3, 4)
                      << " mm, NumPy " << fixed(peerResult["heat_best_mm"].get<double>(), 4) << " mm\n";
        }
        else
            std::cout << "\n" << peerError << "\n";
        return 0;
    }
    catch (const std::exception& error)
    {
        std::cerr << "bench_dock: " << error.what() << "\n";
        return 1;
    }
}
