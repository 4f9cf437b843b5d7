// bench_sdre: closed-loop simulation speed of the three SDRE-domain controllers — full
// SDRE (one CARE per right-hand-side evaluation), the article's suboptimal S0 + s(t)
// (no CARE on-line, the motivation of the method) and constant-gain LQR — on the
// article's scalar plant and on the 3-state rigid-body plant.
//
//   bench_sdre [--min-time S]
//
// Each case integrates the study's closed loop over its horizon with the study's
// integrator settings, repeated until at least S seconds (default 0.5) have elapsed, and
// reports internal integrator steps and right-hand-side evaluations per second. Lines
// starting with '#' are headers; every other line is one row per (plant, controller).
#include "common/progress.h"
#include "io/json.h"
#include "numerics/ode.h"
#include "sdre/model.h"
#include "sdre/study.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

using namespace verstak;
using namespace verstak::sdre;

namespace {

struct Measurement
{
    long runs = 0;
    long steps = 0;
    long rhsEvaluations = 0;
    double seconds = 0.0;
    double finalCost = 0.0;
};

Measurement measure(const Study& study, ControllerKind kind, double minimumSeconds)
{
    const ClosedLoop loop(study, kind);
    OdeOptions options;
    options.method = study.integrator.method;
    options.relativeTolerance = study.integrator.relativeTolerance;
    options.absoluteTolerance = study.integrator.absoluteTolerance;
    const std::vector<double> times = linspace(0.0, study.horizon, static_cast<std::size_t>(study.samples - 1));
    const std::vector<double> later(times.begin() + 1, times.end());
    const OdeRhs rhs = [&loop](double t, const Eigen::VectorXd& y, Eigen::VectorXd& dydt) { loop.rhs(t, y, dydt); };

    Measurement m;
    const auto started = std::chrono::steady_clock::now();
    do
    {
        const OdeSolution solution = integrate(rhs, 0.0, loop.initialState(), later, options);
        m.steps += solution.steps;
        m.rhsEvaluations += solution.rhsEvaluations;
        m.finalCost = loop.costOf(solution.y.back());
        ++m.runs;
        m.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    } while (m.seconds < minimumSeconds);
    return m;
}

} // namespace

int main(int argc, char** argv)
{
    double minimumSeconds = 0.5;
    for (int i = 1; i < argc; ++i)
    {
        const std::string arg = argv[i];
        if (arg == "--min-time" && i + 1 < argc)
            minimumSeconds = std::atof(argv[++i]);
        else
        {
            std::fprintf(stderr, "usage: bench_sdre [--min-time S]\n");
            return 64;
        }
    }

    const std::string directory = std::string(VERSTAK_SOURCE_DIR) + "/resources/studies/sdre/";
    std::printf("# SDRE closed-loop simulation, CVODE with each study's tolerances, >= %.2g s per case\n",
                minimumSeconds);
    std::printf("# %-14s %-11s %6s %9s %12s %14s %14s %12s\n", "plant", "controller", "runs", "steps/run",
                "ms/run", "steps/s", "rhs evals/s", "J_final");
    try
    {
        for (const char* file : {"article.json", "attitude3.json"})
        {
            const Study study = parseStudy(loadJsonFile(directory + file), file);
            for (ControllerKind kind : allControllers())
            {
                const Measurement m = measure(study, kind, minimumSeconds);
                const double runs = static_cast<double>(m.runs);
                std::printf("  %-14s %-11s %6ld %9.0f %12.3f %14.0f %14.0f %12.6f\n",
                            std::string(file).substr(0, std::string(file).find('.')).c_str(),
                            controllerId(kind).c_str(), m.runs, static_cast<double>(m.steps) / runs,
                            1e3 * m.seconds / runs, static_cast<double>(m.steps) / m.seconds,
                            static_cast<double>(m.rhsEvaluations) / m.seconds, m.finalCost);
            }
        }
    }
    catch (const std::exception& error)
    {
        std::fprintf(stderr, "bench_sdre: %s\n", error.what());
        return 1;
    }
    return 0;
}
