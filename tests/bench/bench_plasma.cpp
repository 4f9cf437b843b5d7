// bench_plasma: the Plasma channel's throughput and timing, each against a peer in the same run.
//
//   bench_plasma [--seconds S] [--record DIR]
//
// 1. Sustained rate: the simulated source at 1…20 MS/s driven as fast as possible through
//    the whole chain (generation, decimation, records, Welch, features, state detection),
//    on one thread, and on two (the simulator on a producer thread of its own through
//    PrefetchSource), the latter also with the HDF5 recording on its writer thread: samples
//    per wall second. A rate is sustained when the chain runs at least that fast (real time
//    would be slower). The one-thread chain is the peer of the two-thread one.
// 2. Latency per record at those rates (delivery of the record's last block → analysed).
// 3. CPU share at 1 MS/s paced in real time (process CPU time / wall time), with recording.
// 4. Analysis time per record against bare FFTW: the same number of r2c transforms of the
//    same size on a reused plan, nothing else.
#include "plasma/analysis.h"
#include "plasma/pipeline.h"
#include "plasma/prefetch.h"
#include "plasma/source.h"
#include "plasma/study.h"

#include <fftw3.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

using namespace verstak;
using namespace verstak::plasma;
using Clock = std::chrono::steady_clock;

namespace {

double cpuSeconds()
{
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

struct Outcome
{
    double rate = 0, latencyMean = 0, latencyMax = 0, analysisMean = 0;
    std::uint64_t dropped = 0;
};

Outcome flatOut(Study study, double rate, double seconds, bool twoThreads, const std::string& recording,
                const std::vector<StateReference>& refs)
{
    study.acquisition.sample_rate_hz = rate;
    study.acquisition.duration_s = seconds;
    std::unique_ptr<AcquisitionSource> source = std::make_unique<SimulatorSource>(study);
    if (twoThreads)
        source = std::make_unique<PrefetchSource>(std::move(source));
    Pipeline p(study, std::move(source), refs, recording);
    const std::size_t block = std::size_t(rate * 0.01);
    const auto t0 = Clock::now();
    while (!p.finished())
        p.step(block);
    p.finish();
    const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
    Outcome o;
    o.rate = double(p.samples()) / wall;
    for (const RecordOutcome& r : p.outcomes()) {
        o.latencyMean += r.latency_ms / double(p.outcomes().size());
        o.latencyMax = std::max(o.latencyMax, r.latency_ms);
        o.analysisMean += r.analysis_ms / double(p.outcomes().size());
    }
    o.dropped = p.droppedSamples();
    if (!recording.empty())
        std::filesystem::remove(recording);
    return o;
}

} // namespace

int main(int argc, char** argv)
{
    double seconds = 6.0;
    std::string dir = std::filesystem::temp_directory_path().string();
    for (int i = 1; i + 1 < argc; ++i) {
        if (!std::strcmp(argv[i], "--seconds"))
            seconds = std::atof(argv[++i]);
        else if (!std::strcmp(argv[i], "--record"))
            dir = argv[++i];
    }
    Study study = parseStudy(loadJsonFile(VERSTAK_SOURCE_DIR "/resources/studies/plasma/hardening_run.json"), "hardening_run.json");
    const std::vector<StateReference> refs = learnReferences(study);
    const std::string recording = (std::filesystem::path(dir) / "bench_plasma.h5").string();
    std::printf("hardware threads: %u; source: the hardening-run simulator, %g s of signal per rate\n",
                std::thread::hardware_concurrency(), seconds);
    std::printf("%-10s %14s %14s %18s %14s %14s %10s\n", "rate MS/s", "1 thread MS/s", "2 threads MS/s", "2 threads+HDF5 MS/s",
                "latency mean", "latency max", "dropped");
    double sustained1 = 0, sustained2 = 0, sustainedRecorded = 0;
    for (double rate : {1e6, 2e6, 5e6, 10e6, 20e6}) {
        const Outcome one = flatOut(study, rate, seconds, false, {}, refs);
        const Outcome two = flatOut(study, rate, seconds, true, {}, refs);
        const Outcome rec = flatOut(study, rate, seconds, true, recording, refs);
        std::printf("%-10.0f %14.2f %14.2f %18.2f %11.2f ms %11.2f ms %10llu\n", rate / 1e6, one.rate / 1e6, two.rate / 1e6, rec.rate / 1e6,
                    rec.latencyMean, rec.latencyMax, static_cast<unsigned long long>(rec.dropped));
        if (one.rate >= rate)
            sustained1 = rate;
        if (two.rate >= rate)
            sustained2 = rate;
        if (rec.rate >= rate && rec.dropped == 0)
            sustainedRecorded = rate;
    }
    std::printf("highest sustained rate: %.0f MS/s on one thread, %.0f MS/s on two, %.0f MS/s on two with the recording (0 dropped)\n",
                sustained1 / 1e6, sustained2 / 1e6, sustainedRecorded / 1e6);

    // CPU share at 1 MS/s in real time (10 ms blocks when due), recording on.
    {
        Study s = study;
        s.acquisition.duration_s = 10.0;
        Pipeline p(s, std::make_unique<SimulatorSource>(s), refs, recording);
        const double cpu0 = cpuSeconds();
        const auto t0 = Clock::now();
        for (std::size_t k = 0; !p.finished(); ++k) {
            std::this_thread::sleep_until(t0 + std::chrono::microseconds(std::int64_t(k + 1) * 10000));
            p.step(10000);
        }
        p.finish();
        const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
        std::printf("CPU share at 1 MS/s in real time with recording: %.1f %% of one core (%.2f s CPU over %.2f s)\n",
                    100.0 * (cpuSeconds() - cpu0) / wall, cpuSeconds() - cpu0, wall);
        std::filesystem::remove(recording);
    }

    // Analysis per record vs bare FFTW on the same sizes.
    {
        const double fa = 25000;
        const std::size_t n = std::size_t(study.records.length_s * fa);
        RecordAnalyzer analyzer(study.analysis, fa, n, 50.0);
        std::vector<double> x(n);
        for (std::size_t i = 0; i < n; ++i)
            x[i] = 0.3 + 0.01 * std::sin(0.05 * double(i)) + 1e-3 * double((i * 7919) % 101);
        const int repeats = 400;
        auto t0 = Clock::now();
        for (int r = 0; r < repeats; ++r)
            analyzer.analyse(x.data(), n, 0.0);
        const double ours = std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / repeats;
        const std::size_t seg = analyzer.welch().segment();
        const int segments = analyzer.spectrum().segments;
        double* in = fftw_alloc_real(seg);
        fftw_complex* out = fftw_alloc_complex(seg / 2 + 1);
        fftw_plan plan = fftw_plan_dft_r2c_1d(int(seg), in, out, FFTW_MEASURE);
        std::copy_n(x.data(), seg, in);
        t0 = Clock::now();
        for (int r = 0; r < repeats; ++r)
            for (int s = 0; s < segments; ++s)
                fftw_execute(plan);
        const double bare = std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / repeats;
        fftw_destroy_plan(plan);
        fftw_free(in);
        fftw_free(out);
        std::printf("analysis of a %zu-sample record (%d Welch segments of %zu): %.1f µs; bare FFTW, same %d transforms: %.1f µs; ratio %.2f\n",
                    n, segments, seg, ours, segments, bare, ours / bare);
    }
    return 0;
}
