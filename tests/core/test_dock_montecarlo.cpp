// Dock Monte Carlo internals: the batched chain against the per-trial geometry route, the
// documented random stream split reproduced outside the engine, order statistics and
// moments against a sort, and identical results for any number of threads.
#include "dock/analysis.h"
#include "dock/geometry.h"
#include "dock/study.h"
#include "io/json.h"
#include "numerics/random.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

using namespace verstak;
using namespace verstak::dock;

namespace {

std::string studyPath(const std::string& name)
{
    return std::string(VERSTAK_SOURCE_DIR) + "/resources/studies/dock/" + name;
}

Study loadStudy(const std::string& name)
{
    return parseStudy(loadJsonFile(studyPath(name)), studyPath(name));
}

/// The chain as the article states it, with the geometry functions one call at a time:
/// pose and drawing errors → actual point; per station the angles read at the actual
/// station plus δA, δφ; rays from the believed stations; least-squares intersection.
Vec3 geometryRoute(const Study& study, std::size_t index, const std::vector<double>& e)
{
    const CharacteristicPoint& point = study.points[index];
    Pose pose = study.pose;
    pose.offset += Vec3(e[0], e[1], e[2]);
    pose.yaw += e[3];
    pose.pitch += e[4];
    pose.roll += e[5];
    const Vec3 actual = toDock(pose, point.drawing + Vec3(e[6], e[7], e[8]));
    std::vector<Ray> rays;
    std::size_t i = 9;
    for (const std::size_t k : point.stations)
    {
        const Vec3& believed = study.stations[k].position;
        SightAngles read = sightAngles(believed + Vec3(e[i + 2], e[i + 3], e[i + 4]), actual);
        read.azimuth += e[i];
        read.elevation += e[i + 1];
        rays.push_back({believed, sightDirection(read)});
        i += 5;
    }
    return intersect(rays)->point - toDock(study.pose, point.drawing);
}

std::vector<double> randomErrors(const MeasurementChain& chain, std::mt19937_64& engine, double stretch)
{
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    std::vector<double> errors;
    for (const ErrorSource& s : chain.sources())
        errors.push_back(stretch * s.limit * uniform(engine));
    return errors;
}

} // namespace

TEST(DockChain, BatchedChainAgreesWithTheGeometryRoute)
{
    const Study study = loadStudy("network.json");
    std::mt19937_64 engine(3);
    for (std::size_t p = 0; p < study.points.size(); ++p)
    {
        const MeasurementChain chain(study, p);
        for (const double stretch : {1.0, 100.0, 30000.0}) // within the limits; pose angles past the series (≥ 0.2 rad)
            for (int trial = 0; trial < 20; ++trial)
            {
                const std::vector<double> e = randomErrors(chain, engine, stretch);
                const Vec3 fast = chain.evaluate(e.data());
                const Vec3 reference = geometryRoute(study, p, e);
                EXPECT_LT((fast - reference).norm(), 1e-11 * std::max(1.0, reference.norm()))
                    << study.points[p].name << " stretch " << stretch;
            }
    }
}

TEST(DockChain, EveryTrialOfABatchIsWhatItIsAlone)
{
    for (const char* name : {"network.json", "isolated.json"})
    {
        const Study study = loadStudy(name);
        const MeasurementChain chain(study, 2);
        const std::size_t n = chain.sources().size(), count = MeasurementChain::kBatch - 3;
        std::mt19937_64 engine(11);
        std::vector<double> soa(n * MeasurementChain::kBatch);
        std::vector<std::vector<double>> trials;
        for (std::size_t t = 0; t < count; ++t)
        {
            // Every seventh trial has angle errors past the Taylor range, lane by lane.
            trials.push_back(randomErrors(chain, engine, t % 7 == 3 ? 30000.0 : 1.0));
            for (std::size_t i = 0; i < n; ++i)
                soa[i * MeasurementChain::kBatch + t] = trials[t][i];
        }
        std::vector<double> dx(count), dy(count), dz(count);
        chain.evaluateBatch(soa.data(), MeasurementChain::kBatch, count, dx.data(), dy.data(), dz.data());
        for (std::size_t t = 0; t < count; ++t)
        {
            const Vec3 alone = chain.evaluate(trials[t].data());
            EXPECT_EQ(alone.x(), dx[t]) << name << " trial " << t;
            EXPECT_EQ(alone.y(), dy[t]) << name << " trial " << t;
            EXPECT_EQ(alone.z(), dz[t]) << name << " trial " << t;
        }
    }
}

TEST(DockMonteCarlo, FollowsTheDocumentedStreamsWithExactOrderStatistics)
{
    // Two batches of 10⁴ trials rebuilt here from the documented stream split: source i of
    // trial t is 32-bit half i mod 2 of word ⌊i/2⌋ mod 4 of Philox4x64-10 at key (seed,
    // stream), counter (t, ⌊i/8⌋, 0, 0); uniform within ±limit or normal with σ = limit/3.
    Study study = loadStudy("network.json");
    study.errors.poseDistribution = Distribution::Normal; // both conversions
    const MeasurementChain chain(study, 4);
    MonteCarloSettings settings = study.monteCarlo;
    settings.seed = 987654321;
    settings.tolerance = 1.0; // stable at once: exactly two batches
    const std::uint64_t stream = 5;
    const MonteCarloResult mc = monteCarlo(chain, settings, stream);
    ASSERT_EQ(mc.trials, 20000);
    ASSERT_TRUE(mc.converged);

    const Philox4x64 generator({settings.seed, stream});
    const auto& sources = chain.sources();
    std::vector<double> axes[3];
    std::vector<double> errors(sources.size());
    for (std::uint64_t t = 0; t < 20000; ++t)
    {
        for (std::size_t i = 0; i < sources.size(); ++i)
        {
            const std::uint64_t word = generator({t, i / 8, 0, 0})[(i / 2) % 4];
            const auto bits = static_cast<std::uint32_t>(i % 2 ? word >> 32 : word);
            errors[i] = sources[i].distribution == Distribution::Normal
                            ? sources[i].limit / 3.0 * normalQuantile(openUniform(bits))
                            : sources[i].limit * symmetricUniform(bits);
        }
        const Vec3 e = chain.evaluate(errors.data());
        for (int a = 0; a < 3; ++a)
            axes[a].push_back(e(a));
    }
    for (int a = 0; a < 3; ++a)
    {
        double mean = 0.0;
        for (const double v : axes[a])
            mean += v;
        mean /= 20000.0;
        double squares = 0.0;
        for (const double v : axes[a])
            squares += (v - mean) * (v - mean);
        EXPECT_NEAR(mc.mean(a), mean, 1e-12 * mc.std(a));
        EXPECT_NEAR(mc.std(a), std::sqrt(squares / 19999.0), 1e-12 * mc.std(a));
        // JCGM 101 §7.7.2, p = 0.95, M = 20000: q = 19000, r = 500 → [y_(500), y_(19500)].
        std::sort(axes[a].begin(), axes[a].end());
        EXPECT_EQ(mc.low(a), axes[a][499]);
        EXPECT_EQ(mc.high(a), axes[a][19499]);
    }
}

TEST(DockMonteCarlo, IdenticalForAnyNumberOfThreads)
{
    const Study study = loadStudy("network.json");
    const MeasurementChain chain(study, 2);
    MonteCarloSettings settings = study.monteCarlo; // the adaptive stopping rule as shipped
    settings.threads = 1;
    const MonteCarloResult one = monteCarlo(chain, settings, 2);
    ASSERT_TRUE(one.converged);
    for (const int threads : {2, 3, 5})
    {
        settings.threads = threads;
        const MonteCarloResult many = monteCarlo(chain, settings, 2);
        EXPECT_EQ(many.trials, one.trials) << threads;
        EXPECT_EQ(many.batches, one.batches) << threads;
        for (int a = 0; a < 3; ++a)
        {
            EXPECT_EQ(many.mean(a), one.mean(a)) << threads;
            EXPECT_EQ(many.std(a), one.std(a)) << threads;
            EXPECT_EQ(many.low(a), one.low(a)) << threads;
            EXPECT_EQ(many.high(a), one.high(a)) << threads;
            EXPECT_EQ(many.tolerance(a), one.tolerance(a)) << threads;
        }
    }
}
