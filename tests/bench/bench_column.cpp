// Column: simulated time per wall second of the article's two-column plant (plant on
// CVODE + 1 s controller samples, noise on), both schemes, against real time (target
// ≥ 1000×), next to the same for Skogestad and Morari's column A (41 stages, α = 1.5) under
// the same two schemes, and the open-loop column A alone (no controllers: the model's own
// speed); resident memory after 1 and 24 simulated hours (must stay flat: the live
// simulation keeps no history).
#include "column/openloop.h"
#include "column/simulation.h"
#include "io/json.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>

using namespace verstak;
using namespace verstak::column;

namespace {

double residentMiB()
{
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line))
        if (line.rfind("VmRSS:", 0) == 0)
            return std::stod(line.substr(6)) / 1024.0;
    return 0.0;
}

double seconds(std::chrono::steady_clock::time_point since)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

Study load(const std::string& name)
{
    return parseStudy(loadJsonFile(std::string(VERSTAK_SOURCE_DIR) + "/resources/studies/column/" + name), name);
}

} // namespace

int main()
{
    const Study study = load("article.json");
    std::printf("%-62s %12s %10s %14s %12s\n", "run", "simulated, h", "wall, s", "sim. min / s", "× real time");
    for (const auto& [label, file] : {std::pair<const char*, const char*>{"article plant (2 columns)", "article.json"},
                                      {"column A (Skogestad-Morari)", "benchmark_column_a_control.json"}}) {
        const Study s = load(file);
        for (Scheme scheme : {Scheme::Combined, Scheme::Feedback}) {
            const auto start = std::chrono::steady_clock::now();
            Simulation sim(s, scheme);
            const double setup = seconds(start);
            const auto run = std::chrono::steady_clock::now();
            sim.advance(s.scenario.duration_s);
            const double wall = seconds(run);
            const std::string name = std::string(label) + ", " + schemeLabel(scheme);
            std::printf("%-62s %12.1f %10.2f %14.0f %12.0f   (set-up %.2f s, %ld CVODE steps)\n", name.c_str(),
                        sim.time() / 3600.0, wall, sim.time() / 60.0 / wall, sim.time() / wall, setup,
                        sim.solverWork().first);
        }
    }
    {
        // Open loop: the plant alone on CVODE (the six experiments of the benchmark study).
        Study s = load("benchmark_column_a.json");
        s.identification.enabled = false;
        Progress progress;
        const OpenLoopResult r = runOpenLoop(s, progress);
        std::printf("%-62s %12.1f %10.2f %14.0f %12.0f\n", "column A, open loop (6 experiments)", r.simulated_s / 3600.0,
                    r.wall_s, r.simulated_s / 60.0 / r.wall_s, r.simulated_s / r.wall_s);
    }

    // Memory over a day: the scenario's disturbances repeat past its end (ramps hold, sine
    // and noise continue), violations are the only growing record.
    Simulation day(study, Scheme::Combined);
    day.advance(3600.0);
    const double after1h = residentMiB();
    const auto start = std::chrono::steady_clock::now();
    day.advance(23.0 * 3600.0);
    const double wall = seconds(start);
    const double after24h = residentMiB();
    std::printf("\n%-34s %10.1f MiB\n%-34s %10.1f MiB   (ratio %.3f; %zu violations recorded; %.0f× real time)\n",
                "RSS after 1 simulated hour", after1h, "RSS after 24 simulated hours", after24h, after24h / after1h,
                day.violations().size(), 23.0 * 3600.0 / wall);
    return 0;
}
