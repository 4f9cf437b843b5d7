// Column: simulated seconds per wall second of the article's two-column plant (plant on
// CVODE + 1 s controller samples, noise on), both schemes, against real time (target
// ≥ 1000×), and resident memory after 1 and 24 simulated hours (must stay flat: the live
// simulation keeps no history).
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

} // namespace

int main()
{
    const Study study =
        parseStudy(loadJsonFile(std::string(VERSTAK_SOURCE_DIR) + "/resources/studies/column/article.json"), "article");
    std::printf("%-34s %14s %14s %12s\n", "run (article plant, 2 columns)", "simulated, h", "wall, s", "× real time");
    for (Scheme scheme : {Scheme::Combined, Scheme::Feedback}) {
        const auto start = std::chrono::steady_clock::now();
        Simulation sim(study, scheme);
        const double setup = seconds(start);
        const auto run = std::chrono::steady_clock::now();
        sim.advance(study.scenario.duration_s);
        const double wall = seconds(run);
        std::printf("%-34s %14.1f %14.2f %12.0f   (set-up %.2f s, %ld CVODE steps)\n", schemeLabel(scheme).c_str(),
                    sim.time() / 3600.0, wall, sim.time() / wall, setup, sim.solverWork().first);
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
