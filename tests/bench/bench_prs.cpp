// bench_prs: the PRS solvers on the published standard PRS, each against its peer in the
// same run: contact-point solves per second (Eigen's Levenberg–Marquardt) against SciPy's
// least_squares(method="lm") on the same equations (tests/bench/prs_scipy.py); equilibrium
// solves per second with rigid and with elastic bodies; Monte Carlo samples per second on
// one and two threads (the mpirun -n 2 row comes from scripts/bench-prs-mpi).
//
//   bench_prs [--python-peer tests/bench/prs_scipy.py] [--python /usr/bin/python3] [--seconds S]
#include "io/json.h"
#include "prs/analysis.h"
#include "prs/montecarlo.h"
#include "prs/study.h"

#include <chrono>
#include <cstdio>
#include <functional>
#include <iostream>
#include <memory>
#include <string>

using namespace verstak;
using namespace verstak::prs;

namespace {

using Clock = std::chrono::steady_clock;

/// Calls of `work` per second over at least `seconds`.
double rate(const std::function<void()>& work, double seconds)
{
    long long count = 0;
    const auto start = Clock::now();
    double elapsed = 0;
    do
    {
        work();
        ++count;
        elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    } while (elapsed < seconds);
    return count / elapsed;
}

std::string pythonPeer(const std::string& python, const std::string& script, double seconds)
{
    const std::string command = python + " " + script + " " + std::to_string(seconds);
    std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
    if (!pipe)
        return {};
    char buffer[256] = {};
    std::string out;
    while (fgets(buffer, sizeof buffer, pipe.get()))
        out += buffer;
    return out;
}

} // namespace

int main(int argc, char** argv)
{
    std::string peer = std::string(VERSTAK_SOURCE_DIR) + "/tests/bench/prs_scipy.py";
    std::string python = "/usr/bin/python3";
    double seconds = 2.0;
    for (int i = 1; i + 1 < argc; i += 2)
    {
        const std::string option = argv[i];
        if (option == "--python-peer")
            peer = argv[i + 1];
        else if (option == "--python")
            python = argv[i + 1];
        else if (option == "--seconds")
            seconds = std::stod(argv[i + 1]);
        else
        {
            std::cerr << "unknown option " << option << "\n";
            return 2;
        }
    }
    const std::string dir = std::string(VERSTAK_SOURCE_DIR) + "/resources/studies/prs/";
    const Study rigid = parseStudy(loadJsonFile(dir + "standard_published.json"), "standard_published.json");
    const Study elastic = parseStudy(loadJsonFile(dir + "standard_elastic.json"), "standard_elastic.json");

    const FlankPair pair = makeFlankPair(rigid, Body::Screw, 1);
    const double contacts = rate([&] { solveContact(pair); }, seconds);
    const ContactPoint c = solveContact(pair);
    std::printf("contact-point solve (screw–roller, right flank), solves/s: Verstak %.0f", contacts);
    const std::string scipy = pythonPeer(python, peer, seconds);
    double peerRate = 0, px = 0, py = 0, pz = 0;
    if (std::sscanf(scipy.c_str(), "%lf %lf %lf %lf", &peerRate, &px, &py, &pz) == 4)
        std::printf(", SciPy least_squares(lm) %.0f, ratio %.1f; same point to %.1e mm\n", peerRate,
                    contacts / peerRate, (c.part.point - Vec3(px, py, pz)).norm());
    else
        std::printf(" (SciPy peer not run: %s)\n", scipy.c_str());

    for (const Study* study : {&rigid, &elastic})
    {
        const LoadModel model = makeLoadModel(*study, solveContacts(*study));
        const GapOffsets offsets = gapOffsets(model, ThreadErrors::none(model.rollers, model.turns));
        const GapOffsets disturbed = gapOffsets(model, sampleErrors(*study, model, 0));
        const double nominal = rate([&] { solveEquilibrium(model, offsets, study->load.axial); }, seconds);
        const double withErrors = rate([&] { solveEquilibrium(model, disturbed, study->load.axial); }, seconds);
        std::printf("equilibrium at %.0f N, %s bodies (%d rollers × %d turns), solves/s: nominal %.0f, with errors %.0f\n",
                    study->load.axial, model.elastic ? "elastic" : "rigid", model.rollers, model.turns, nominal,
                    withErrors);
    }

    const LoadModel model = makeLoadModel(rigid, solveContacts(rigid));
    double perThread[2] = {};
    for (const int threads : {1, 2})
    {
        Progress progress;
        const int samples = 400;
        const auto start = Clock::now();
        runSamples(rigid, model, 0, samples, threads, progress, 0, 1);
        perThread[threads - 1] = samples / std::chrono::duration<double>(Clock::now() - start).count();
    }
    std::printf("Monte Carlo (rigid, 2 equilibria per sample), samples/s: 1 thread %.0f, 2 threads %.0f, ratio %.2f\n",
                perThread[0], perThread[1], perThread[1] / perThread[0]);
    return 0;
}
