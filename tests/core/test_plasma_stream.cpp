// Plasma streaming at 1 MS/s in real time for 60 s with the recording on: no sample
// dropped, every record analysed within 1 s of its end (latency printed), the recording
// equal to what was acquired; a recording that survives SIGKILL of its writer; and the
// two-thread source (PrefetchSource) that hands over exactly what its producer made.
#include "plasma/pipeline.h"
#include "plasma/prefetch.h"
#include "plasma/recording.h"
#include "plasma/source.h"
#include "plasma/study.h"

#include "common/error.h"

#include <gtest/gtest.h>

#include "scratch_folder.h"

#include <algorithm>
#include <csignal>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

using namespace verstak;
using namespace verstak::plasma;

namespace {

Study example()
{
    return parseStudy(loadJsonFile(VERSTAK_SOURCE_DIR "/resources/studies/plasma/hardening_run.json"), "hardening_run.json");
}

std::string tempPath(const std::string& name)
{
    return verstak::test::scratchPath(name).string();
}

} // namespace

TEST(PlasmaStreaming, OneMegasamplePerSecondForSixtySecondsInRealTime)
{
    Study study = example();
    study.acquisition.duration_s = 60.0;
    // 60 s of the schedule: it repeats its last state after 28 s.
    study.schedule.back().duration_s += 40.0;
    const std::string path = tempPath("stream.h5");
    Pipeline pipeline(study, std::make_unique<SimulatorSource>(study), learnReferences(study), path);
    // Paced like the live tab: 10 ms blocks when the wall clock reaches them.
    const std::size_t block = 10000;
    const auto start = std::chrono::steady_clock::now();
    std::size_t blocks = 0;
    while (!pipeline.finished()) {
        const auto due = start + std::chrono::microseconds(std::int64_t(blocks + 1) * 10000);
        std::this_thread::sleep_until(due);
        pipeline.step(block);
        ++blocks;
    }
    pipeline.finish();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ASSERT_EQ(pipeline.samples(), 60'000'000u);
    EXPECT_EQ(pipeline.droppedSamples(), 0u);
    ASSERT_EQ(pipeline.outcomes().size(), 60u);
    double maxLatency = 0, meanLatency = 0, maxAnalysis = 0;
    for (const RecordOutcome& o : pipeline.outcomes()) {
        maxLatency = std::max(maxLatency, o.latency_ms);
        meanLatency += o.latency_ms / 60.0;
        maxAnalysis = std::max(maxAnalysis, o.analysis_ms);
        EXPECT_LT(o.latency_ms, 1000.0) << "record at " << o.features.start_s << " s";
    }
    std::printf("1 MS/s for 60 s in %.1f s wall: %zu records, latency mean %.2f ms, max %.2f ms; analysis max %.2f ms; 0 of %llu samples dropped\n",
                wall, pipeline.outcomes().size(), meanLatency, maxLatency, maxAnalysis,
                static_cast<unsigned long long>(pipeline.samples()));
    Recording file(path);
    ASSERT_EQ(file.samples(), pipeline.samples());
    std::vector<std::int32_t> chunk(1 << 20);
    std::uint64_t hash = 0xcbf29ce484222325ull;
    for (std::uint64_t at = 0; at < file.samples();) {
        const std::size_t n = file.read(at, chunk.size(), chunk.data());
        hash = fnv1a(chunk.data(), n, hash);
        at += n;
    }
    EXPECT_EQ(hash, pipeline.checksum());
    std::filesystem::remove(path);
}

TEST(PlasmaStreaming, RecordingSurvivesSigkillOfTheWriter)
{
    Study study = example();
    study.acquisition.duration_s = 28.0;
    const std::string path = tempPath("killed.h5");
    int fds[2];
    ASSERT_EQ(::pipe(fds), 0);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        ::close(fds[0]);
        Pipeline pipeline(study, std::make_unique<SimulatorSource>(study), {}, path);
        std::uint64_t reported = 0;
        while (!pipeline.finished()) {
            pipeline.step(50000);
            const std::uint64_t written = pipeline.writer()->samplesWritten();
            if (written != reported) {
                reported = written;
                if (::write(fds[1], &written, sizeof written) != sizeof written)
                    ::_exit(3);
            }
        }
        ::_exit(2); // ran to the end: the parent should have killed it before
    }
    ::close(fds[1]);
    // Kill it once several chunks are on disk.
    std::uint64_t flushed = 0;
    while (flushed < 3'000'000) {
        std::uint64_t value;
        if (::read(fds[0], &value, sizeof value) != sizeof value)
            break;
        flushed = value;
    }
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    ::close(fds[0]);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the writer was not killed (status " << status << ")";
    ASSERT_GE(flushed, 3'000'000u);
    // The file opens, holds at least every chunk reported flushed, and those are the samples.
    Recording file(path);
    EXPECT_GE(file.samples(), flushed);
    EXPECT_LT(file.samples(), study.acquisition.sample_rate_hz * study.acquisition.duration_s);
    SimulatorSource again(study);
    std::vector<std::int32_t> fresh(file.samples()), stored(file.samples());
    again.read(fresh.data(), fresh.size());
    ASSERT_EQ(file.read(0, stored.size(), stored.data()), stored.size());
    EXPECT_TRUE(fresh == stored);
    std::printf("killed after %llu samples reported flushed; the file opens with %llu samples (chunk %zu), all equal to the source\n",
                static_cast<unsigned long long>(flushed), static_cast<unsigned long long>(file.samples()), file.header().chunkSamples);
    std::filesystem::remove(path);
}

TEST(PlasmaStreaming, TwoThreadSourceDeliversTheSameSamplesAndStates)
{
    Study study = example();
    study.acquisition.sample_rate_hz = 200000;
    study.acquisition.duration_s = 12;
    const std::vector<StateReference> refs = learnReferences(study);
    auto runWith = [&](bool twoThreads) {
        std::unique_ptr<AcquisitionSource> source = std::make_unique<SimulatorSource>(study);
        if (twoThreads) // small blocks and queue: the hand-over happens thousands of times
            source = std::make_unique<PrefetchSource>(std::move(source), 1500, 3);
        Pipeline p(study, std::move(source), refs);
        for (std::size_t k = 0; !p.finished(); ++k)
            p.step(700 + 613 * (k % 7)); // odd read sizes across block boundaries
        p.finish();
        return std::make_tuple(p.samples(), p.checksum(), p.outcomes());
    };
    const auto [n1, sum1, records1] = runWith(false);
    const auto [n2, sum2, records2] = runWith(true);
    EXPECT_EQ(n1, std::uint64_t(12 * 200000));
    EXPECT_EQ(n2, n1);
    EXPECT_EQ(sum2, sum1);
    ASSERT_EQ(records2.size(), records1.size());
    for (std::size_t i = 0; i < records1.size(); ++i) {
        EXPECT_EQ(records2[i].decision.state, records1[i].decision.state) << "record " << i;
        EXPECT_EQ(records2[i].scripted, records1[i].scripted) << "record " << i;
        EXPECT_DOUBLE_EQ(records2[i].features.rms_ma, records1[i].features.rms_ma) << "record " << i;
    }
}

TEST(PlasmaStreaming, TwoThreadSourceRethrowsTheProducersError)
{
    // A replay whose file fails mid-way stands for any producer error: read() rethrows it.
    struct Failing : AcquisitionSource
    {
        SignalInfo info_;
        std::uint64_t at = 0;
        const SignalInfo& info() const override { return info_; }
        std::size_t read(std::int32_t* out, std::size_t max) override
        {
            if (at >= 5000)
                throw InputError("broken.h5", "/signal: samples 5000… cannot be read");
            const std::size_t n = std::min<std::size_t>({max, 1000, std::size_t(5000 - at)});
            std::fill(out, out + n, 7);
            at += n;
            return n;
        }
        bool finished() const override { return false; }
        std::uint64_t position() const override { return at; }
    };
    PrefetchSource source(std::make_unique<Failing>(), 1024, 2);
    std::vector<std::int32_t> buffer(4096);
    std::uint64_t total = 0;
    try {
        for (int i = 0; i < 100; ++i)
            total += source.read(buffer.data(), buffer.size());
        ADD_FAILURE() << "the producer's error was not rethrown";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("broken.h5"), std::string::npos);
    }
    EXPECT_EQ(total, 5000u);
}
