// Plasma core: spectra of synthetic sines (peaks, window-corrected amplitudes, Parseval,
// Welch against a direct DFT), the decimator's pass and stop band, the simulator's
// determinism, state detection of every scripted change, the HDF5 recording sample for
// sample, and bad recordings/studies rejected with the file and field named.
#include "plasma/analysis.h"
#include "plasma/dsp.h"
#include "plasma/pipeline.h"
#include "plasma/recording.h"
#include "plasma/run.h"
#include "plasma/source.h"
#include "plasma/study.h"

#include "common/error.h"
#include "common/progress.h"

#include <gtest/gtest.h>

#include "scratch_folder.h"
#include <hdf5.h>

#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>

using namespace verstak;
using namespace verstak::plasma;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string tempPath(const std::string& name)
{
    return verstak::test::scratchPath(name).string();
}

Json exampleJson()
{
    return loadJsonFile(VERSTAK_SOURCE_DIR "/resources/studies/plasma/hardening_run.json");
}

std::vector<double> sines(std::size_t n, double fs, const std::vector<std::pair<double, double>>& comps, double dc = 0.0)
{
    std::vector<double> x(n, dc);
    for (std::size_t i = 0; i < n; ++i)
        for (const auto& [f, a] : comps)
            x[i] += a * std::sin(2 * kPi * f * double(i) / fs + 0.3);
    return x;
}

} // namespace

TEST(PlasmaSpectrum, PeaksAtTheRightFrequenciesWithWindowCorrectedAmplitudes)
{
    const double fs = 25000;
    const std::size_t n = 8192;
    // Off-bin frequencies: the flat-top window keeps the amplitude within 0.1 %.
    const std::vector<std::pair<double, double>> comps = {{312.7, 1.5}, {2049.3, 0.25}, {7000.1, 0.8}};
    const std::vector<double> x = sines(4 * n, fs, comps, 0.7);
    WelchSpectrum welch(n, 0.5, WindowKind::FlatTop, fs);
    WelchSpectrum::Result r;
    welch.analyse(x.data(), x.size(), r);
    EXPECT_NEAR(r.mean, 0.7, 1e-3);
    for (const auto& [f, a] : comps) {
        std::size_t best = 0;
        for (std::size_t k = 1; k < r.amplitude.size(); ++k)
            if (std::abs(r.frequency_hz[k] - f) < 20 && r.amplitude[k] > r.amplitude[best])
                best = k;
        EXPECT_NEAR(r.frequency_hz[best], f, fs / double(n)) << f;
        EXPECT_NEAR(r.amplitude[best], a, 2e-3 * a) << f;
    }
    // Hann on bin centres: exact amplitude.
    const double f0 = 40 * fs / double(n);
    const std::vector<double> y = sines(n, fs, {{f0, 2.0}});
    WelchSpectrum hann(n, 0.0, WindowKind::Hann, fs);
    hann.analyse(y.data(), y.size(), r);
    EXPECT_NEAR(r.amplitude[40], 2.0, 1e-9);
}

TEST(PlasmaSpectrum, ParsevalHoldsForTheWelchPsd)
{
    const double fs = 10000;
    const std::size_t n = 4096;
    // White noise: the PSD integrates to the variance (any window, averaged over segments).
    std::mt19937 rng(3);
    std::normal_distribution<double> g(0.0, 0.5);
    std::vector<double> x(64 * n);
    for (double& v : x)
        v = g(rng);
    double var = 0;
    for (double v : x)
        var += v * v;
    var /= double(x.size());
    for (WindowKind w : {WindowKind::Rectangular, WindowKind::Hann, WindowKind::Blackman}) {
        WelchSpectrum welch(n, 0.5, w, fs);
        WelchSpectrum::Result r;
        welch.analyse(x.data(), x.size(), r);
        double power = 0;
        for (double p : r.psd)
            power += p * fs / double(n);
        EXPECT_NEAR(power, var, 0.02 * var);
    }
    // Rectangular window, one segment: Parseval exactly.
    std::vector<double> y(x.begin(), x.begin() + std::ptrdiff_t(n));
    double mean = 0, sq = 0;
    for (double v : y)
        mean += v / double(n);
    for (double v : y)
        sq += (v - mean) * (v - mean) / double(n);
    WelchSpectrum rect(n, 0.0, WindowKind::Rectangular, fs);
    WelchSpectrum::Result r;
    rect.analyse(y.data(), y.size(), r);
    double power = 0;
    for (double p : r.psd)
        power += p * fs / double(n);
    EXPECT_NEAR(power, sq, 1e-12 * sq);
}

TEST(PlasmaSpectrum, WelchEqualsADirectComputation)
{
    const double fs = 2000;
    const std::size_t n = 256;
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<double> x(1000);
    for (double& v : x)
        v = u(rng) + 0.4 * std::sin(0.3 * double(&v - x.data()));
    WelchSpectrum welch(n, 0.5, WindowKind::Hann, fs);
    WelchSpectrum::Result r;
    welch.analyse(x.data(), x.size(), r);
    // The textbook route: explicit DFT of each Hann-windowed, mean-removed segment.
    double mean = 0;
    for (double v : x)
        mean += v / double(x.size());
    const std::vector<double> w = makeWindow(WindowKind::Hann, n);
    double s2 = 0;
    for (double v : w)
        s2 += v * v;
    const std::size_t hop = n / 2, segments = (x.size() - n) / hop + 1;
    ASSERT_EQ(r.segments, int(segments));
    for (std::size_t k : {0u, 1u, 17u, 64u, 127u, 128u}) {
        double p = 0;
        for (std::size_t s = 0; s < segments; ++s) {
            std::complex<double> X = 0;
            for (std::size_t i = 0; i < n; ++i)
                X += (x[s * hop + i] - mean) * w[i] * std::polar(1.0, -2 * kPi * double(k * i) / double(n));
            p += std::norm(X);
        }
        p *= (k == 0 || k == n / 2 ? 1.0 : 2.0) / (fs * s2 * double(segments));
        EXPECT_NEAR(r.psd[k], p, 1e-10 * std::max(p, 1e-12)) << k;
    }
}

TEST(PlasmaDecimator, KeepsThePassBandAndRejectsAliases)
{
    const double fs = 1e6;
    Decimator d(fs, 25000, 10000);
    EXPECT_EQ(d.decimation(), 40);
    EXPECT_DOUBLE_EQ(d.outputRate(), 25000);
    // 3 kHz passes with unit gain; 259.5 kHz, which would fold onto 9.5 kHz at 25 kS/s, is gone.
    const std::size_t n = 400000;
    std::vector<double> in = sines(n, fs, {{3000, 1.0}, {259500, 1.0}});
    std::vector<double> out;
    // Fed in odd-sized pieces: the result must not depend on the block boundaries.
    for (std::size_t i = 0; i < n;) {
        const std::size_t m = std::min<std::size_t>(n - i, 7777);
        d.process(in.data() + i, m, out);
        i += m;
    }
    ASSERT_EQ(out.size(), n / 40);
    WelchSpectrum welch(4096, 0.5, WindowKind::FlatTop, 25000);
    WelchSpectrum::Result r;
    welch.analyse(out.data() + 1000, out.size() - 1000, r);
    double at3k = 0, at9k5 = 0;
    for (std::size_t k = 0; k < r.amplitude.size(); ++k) {
        if (std::abs(r.frequency_hz[k] - 3000) < 10)
            at3k = std::max(at3k, r.amplitude[k]);
        if (std::abs(r.frequency_hz[k] - 9500) < 10)
            at9k5 = std::max(at9k5, r.amplitude[k]);
    }
    EXPECT_NEAR(at3k, 1.0, 2e-3);
    EXPECT_LT(at9k5, 1e-4); // ≥ 80 dB down
}

TEST(PlasmaSimulator, DeterministicWhateverTheReadSizes)
{
    Study study = parseStudy(exampleJson(), "hardening_run.json");
    study.acquisition.duration_s = 0.2;
    SimulatorSource a(study), b(study);
    std::vector<std::int32_t> x(a.totalSamples()), y(b.totalSamples());
    ASSERT_EQ(a.read(x.data(), x.size()), x.size());
    for (std::size_t i = 0; i < y.size();)
        i += b.read(y.data() + i, std::min<std::size_t>(y.size() - i, 333));
    EXPECT_EQ(x, y);
    EXPECT_TRUE(a.finished());
}

TEST(PlasmaDetection, FindsEveryScriptedStateChangeWithinOneRecord)
{
    const Study study = parseStudy(exampleJson(), "hardening_run.json");
    Progress progress;
    const RunResult r = runStudy(study, "", RunOptions{}, progress);
    ASSERT_GE(r.scriptedChanges.size(), 4u);
    for (const auto& [time, state] : r.scriptedChanges) {
        // The first record that starts after the change (and its transition) must carry the
        // new state: the change is found within one record.
        const double limit = time + study.acquisition.transition_s + study.records.period_s;
        bool found = false;
        for (const StateEvent& e : r.events)
            if (e.time_s >= time - study.records.period_s && e.time_s <= limit && e.to >= 0 && // -1: unknown
                r.stateNames[std::size_t(e.to)] == state)
                found = true;
        EXPECT_TRUE(found) << state << " at " << time << " s";
    }
    // Every record that lies wholly inside one scripted state (after the transition into it)
    // is classified as that state; only records across a transition may be something else.
    std::vector<double> changes = {0.0};
    for (const auto& c : r.scriptedChanges)
        changes.push_back(c.first);
    int inside = 0;
    for (const RecordOutcome& o : r.records) {
        bool straddles = false;
        for (double c : changes)
            straddles = straddles || (o.features.start_s < c + study.acquisition.transition_s && o.features.end_s > c && c > 0);
        if (straddles)
            continue;
        ++inside;
        const std::string detected = o.decision.state >= 0 ? r.stateNames[std::size_t(o.decision.state)] : "unknown";
        EXPECT_EQ(detected, o.scripted) << "record at " << o.features.start_s << " s";
    }
    EXPECT_GE(inside, 20);
    for (const RecordOutcome& o : r.records)
        EXPECT_LT(o.analysis_ms, 1000.0);
}

TEST(PlasmaRecording, EqualsWhatWasAcquiredSampleForSample)
{
    Study study = parseStudy(exampleJson(), "hardening_run.json");
    study.acquisition.duration_s = 3.0;
    const std::string path = tempPath("roundtrip.h5");
    Pipeline pipeline(study, std::make_unique<SimulatorSource>(study), {}, path);
    while (!pipeline.finished())
        pipeline.step(12345);
    pipeline.finish();
    EXPECT_EQ(pipeline.droppedSamples(), 0u);
    Recording file(path);
    ASSERT_EQ(file.samples(), pipeline.samples());
    std::vector<std::int32_t> stored(file.samples());
    ASSERT_EQ(file.read(0, stored.size(), stored.data()), stored.size());
    EXPECT_EQ(fnv1a(stored.data(), stored.size()), pipeline.checksum());
    // ...and an independent regeneration of the stream.
    SimulatorSource again(study);
    std::vector<std::int32_t> fresh(again.totalSamples());
    again.read(fresh.data(), fresh.size());
    EXPECT_EQ(stored, fresh);
    EXPECT_DOUBLE_EQ(file.header().signal.sample_rate_hz, study.acquisition.sample_rate_hz);
    EXPECT_EQ(file.records().size(), pipeline.outcomes().size());
    // The stored study reopens: offline analysis finds the same records.
    Progress progress;
    const RunResult offline = analyzeRecording(path, progress);
    EXPECT_EQ(offline.records.size(), pipeline.outcomes().size());
    EXPECT_EQ(offline.checksum, pipeline.checksum());
}

TEST(PlasmaRecording, BadFilesAreRefusedNamingTheFile)
{
    auto expectError = [](const std::string& path, const std::string& part) {
        try {
            Recording r(path);
            ADD_FAILURE() << "accepted " << path;
        } catch (const InputError& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find(path), std::string::npos) << what;
            EXPECT_NE(what.find(part), std::string::npos) << what;
        }
    };
    expectError(tempPath("missing.h5"), "no such file");
    expectError(std::filesystem::temp_directory_path().string(), "not a regular file");
    {
        std::ofstream(tempPath("text.h5")) << "this is not HDF5 at all, just text";
    }
    expectError(tempPath("text.h5"), "not an HDF5 file");
    // A good recording cut in half.
    Study study = parseStudy(exampleJson(), "hardening_run.json");
    study.acquisition.duration_s = 1.0;
    const std::string good = tempPath("good.h5");
    {
        Pipeline p(study, std::make_unique<SimulatorSource>(study), {}, good);
        while (!p.finished())
            p.step(100000);
        p.finish();
    }
    const auto size = std::filesystem::file_size(good);
    std::filesystem::copy_file(good, tempPath("cut.h5"), std::filesystem::copy_options::overwrite_existing);
    std::filesystem::resize_file(tempPath("cut.h5"), size / 3);
    try {
        Recording cut(tempPath("cut.h5"));
        std::vector<std::int32_t> all(cut.samples());
        cut.read(0, all.size(), all.data());
        ADD_FAILURE() << "a truncated recording was read whole";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("cut.h5"), std::string::npos) << e.what();
    }
    // An HDF5 file with /signal of the wrong dtype.
    const std::string wrong = tempPath("float.h5");
    {
        const hid_t f = H5Fcreate(wrong.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
        const hid_t sp = H5Screate(H5S_SCALAR);
        const hid_t ty = H5Tcopy(H5T_C_S1);
        H5Tset_size(ty, 24);
        const hid_t a = H5Acreate2(f, "format", ty, sp, H5P_DEFAULT, H5P_DEFAULT);
        H5Awrite(a, ty, "verstak-plasma-recording");
        H5Aclose(a);
        double one = 1;
        const hid_t v = H5Acreate2(f, "version", H5T_IEEE_F64LE, sp, H5P_DEFAULT, H5P_DEFAULT);
        H5Awrite(v, H5T_NATIVE_DOUBLE, &one);
        H5Aclose(v);
        for (const char* name : {"study", "state_names", "feature_names"}) {
            const hid_t s = H5Acreate2(f, name, ty, sp, H5P_DEFAULT, H5P_DEFAULT);
            char text[24] = "[]";
            H5Awrite(s, ty, text);
            H5Aclose(s);
        }
        hsize_t dims[1] = {16};
        const hid_t ds = H5Screate_simple(1, dims, nullptr);
        const hid_t d = H5Dcreate2(f, "signal", H5T_IEEE_F64LE, ds, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
        H5Dclose(d);
        H5Sclose(ds);
        H5Tclose(ty);
        H5Sclose(sp);
        H5Fclose(f);
    }
    expectError(wrong, "/signal: expected int16 or int32");
}

TEST(PlasmaStudy, BadStudiesNameTheField)
{
    auto expectError = [](const std::function<void(Json&)>& edit, const std::string& part) {
        Json j = exampleJson();
        edit(j);
        try {
            parseStudy(j, "bad.json");
            ADD_FAILURE() << "accepted: " << part;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
        }
    };
    expectError([](Json& j) { j["acquisition"]["sample_rate_hz"] = 1e12; }, "acquisition.sample_rate_hz");
    expectError([](Json& j) { j["records"]["period_s"] = 0.5; }, "records.period_s");
    expectError([](Json& j) { j["schedule"][0]["state"] = "nonexistent"; }, "schedule[0].state");
    expectError([](Json& j) { j["analysis"]["window"] = "kaiser"; }, "analysis.window");
    expectError([](Json& j) { j["acquisition"]["sample_rte_hz"] = 1; }, "sample_rte_hz");
    expectError([](Json& j) { j["states"][1]["harmonics"][0]["amplitude_ma"] = "big"; }, "states[1].harmonics[0].amplitude_ma");
}
