#include "prs/montecarlo.h"

#include "common/error.h"
#include "common/threads.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <random>

namespace verstak::prs {

namespace {

std::uint64_t splitmix(std::uint64_t x)
{
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

/// Percentile by linear interpolation between order statistics (sorted input).
double percentile(const std::vector<double>& sorted, double q)
{
    const double position = q * static_cast<double>(sorted.size() - 1);
    const auto below = static_cast<std::size_t>(std::floor(position));
    const std::size_t above = std::min(below + 1, sorted.size() - 1);
    return sorted[below] + (position - static_cast<double>(below)) * (sorted[above] - sorted[below]);
}

Distribution distribution(const std::string& quantity, std::vector<double> values, int bins)
{
    Distribution d;
    d.quantity = quantity;
    std::sort(values.begin(), values.end());
    const double n = static_cast<double>(values.size());
    double sum = 0;
    for (const double v : values)
        sum += v;
    d.mean = sum / n;
    double squares = 0;
    for (const double v : values)
        squares += (v - d.mean) * (v - d.mean);
    d.sd = values.size() > 1 ? std::sqrt(squares / (n - 1.0)) : 0.0;
    d.min = values.front();
    d.max = values.back();
    d.p05 = percentile(values, 0.05);
    d.p50 = percentile(values, 0.50);
    d.p95 = percentile(values, 0.95);
    double lo = d.min, hi = d.max;
    if (hi <= lo)
    {
        const double pad = lo != 0.0 ? 0.01 * std::abs(lo) : 1e-9;
        lo -= pad;
        hi += pad;
    }
    d.counts.assign(static_cast<std::size_t>(bins), 0);
    for (int b = 0; b <= bins; ++b)
        d.edges.push_back(lo + (hi - lo) * b / bins);
    for (const double v : values)
    {
        const int bin = std::clamp(static_cast<int>((v - lo) / (hi - lo) * bins), 0, bins - 1);
        ++d.counts[static_cast<std::size_t>(bin)];
    }
    return d;
}

} // namespace

ThreadErrors sampleErrors(const Study& study, const LoadModel& model, std::uint64_t sample)
{
    std::mt19937_64 generator(splitmix(splitmix(study.monteCarlo.seed) ^ sample));
    std::normal_distribution<double> normal(0.0, 1.0);
    const Tolerances& t = study.tolerances;
    auto draw = [&](double tolerance) {
        if (!(tolerance > 0.0))
            return 0.0;
        const double sigma = tolerance / t.sigmasPerTolerance;
        for (;;)
        {
            const double value = sigma * normal(generator);
            if (!t.truncate || std::abs(value) <= tolerance)
                return value;
        }
    };
    const std::size_t count = static_cast<std::size_t>(model.rollers) * static_cast<std::size_t>(model.turns);
    ThreadErrors e = ThreadErrors::none(model.rollers, model.turns);
    for (std::size_t k = 0; k < count; ++k)
    {
        e.pitchScrew[k] = draw(t.pitch.screw);
        e.pitchRoller[k] = draw(t.pitch.roller);
        e.pitchNut[k] = draw(t.pitch.nut);
        e.diameterScrew[k] = draw(t.diameter.screw);
        e.diameterRoller[k] = draw(t.diameter.roller);
        e.diameterNut[k] = draw(t.diameter.nut);
    }
    return e;
}

SampleResult evaluateSample(const Study& study, const LoadModel& model, const ThreadErrors& errors)
{
    const GapOffsets offsets = gapOffsets(model, errors);
    SampleResult r;
    r.backlash = freePlay(model, offsets).backlash();
    Equilibrium full;
    const Stiffness s = stiffnessAt(model, offsets, study.load.axial, study.load.smallLoadFraction, &full);
    r.stiffness = s.stiffness;
    r.smallLoadDisplacement = s.smallLoadDisplacement;
    r.lostMotion = s.lostMotion;
    const int m = model.turns;
    double mostLoaded = 0;
    for (int i = 0; i < model.rollers; ++i)
    {
        double rollerLoad = 0;
        for (int j = 0; j < m; ++j)
            for (std::size_t f = 0; f < 2; ++f)
            {
                const std::size_t k = static_cast<std::size_t>(i * m + j);
                const double screwLoad = full.screwLoad[f][k], nutLoad = full.nutLoad[f][k];
                rollerLoad += f == 0 ? screwLoad : -screwLoad;
                r.peakLoad = std::max({r.peakLoad, screwLoad, nutLoad});
                r.peakPressure = std::max({r.peakPressure, contactStress(model.screw[f], screwLoad).p0,
                                           contactStress(model.nut[f], nutLoad).p0});
            }
        mostLoaded = std::max(mostLoaded, rollerLoad);
    }
    r.rollerShare = mostLoaded / (study.load.axial / model.rollers);
    return r;
}

std::vector<SampleResult> runSamples(const Study& study, const LoadModel& model, std::uint64_t first,
                                     std::uint64_t end, int threads, Progress& progress, double from, double to)
{
    const std::size_t count = static_cast<std::size_t>(end - first);
    std::vector<SampleResult> results(count);
    std::atomic<std::size_t> next{0}, done{0};
    std::atomic<bool> stop{false}, cancelled{false};
    std::exception_ptr failure;
    std::mutex failureMutex;
    auto work = [&](int thread) {
        while (!stop.load())
        {
            const std::size_t k = next.fetch_add(1);
            if (k >= count)
                break;
            try
            {
                results[k] = evaluateSample(study, model, sampleErrors(study, model, first + k));
            }
            catch (const std::exception& e)
            {
                std::lock_guard lock(failureMutex);
                if (!failure)
                    failure = std::make_exception_ptr(
                        NumericError("Monte Carlo sample " + std::to_string(first + k) + ": " + e.what()));
                stop.store(true);
            }
            const std::size_t finished = done.fetch_add(1) + 1;
            if (progress.cancelled())
                stop.store(true);
            else if (thread == 0)
            {
                try
                {
                    progress.report(from + (to - from) * static_cast<double>(finished) / static_cast<double>(count),
                                    "prs: Monte Carlo over the tolerances");
                }
                catch (const Cancelled&)
                {
                    cancelled.store(true);
                    stop.store(true);
                }
            }
        }
    };
    const int workers = std::min<int>(resolveThreadCount(threads), static_cast<int>(std::max<std::size_t>(1, count)));
    runOnThreads(workers, work, [&] { stop.store(true); });
    progress.checkCancelled();
    if (cancelled.load())
        throw Cancelled();
    if (failure)
        std::rethrow_exception(failure);
    return results;
}

Json samplesJson(const std::vector<SampleResult>& samples)
{
    Json list = Json::array();
    for (const auto& s : samples)
        list.push_back({s.stiffness, s.backlash, s.smallLoadDisplacement, s.lostMotion, s.peakLoad, s.peakPressure,
                        s.rollerShare});
    return list;
}

std::vector<SampleResult> samplesFromJson(const Json& json)
{
    std::vector<SampleResult> samples;
    for (const auto& item : json)
        samples.push_back({item.at(0).get<double>(), item.at(1).get<double>(), item.at(2).get<double>(),
                           item.at(3).get<double>(), item.at(4).get<double>(), item.at(5).get<double>(),
                           item.at(6).get<double>()});
    return samples;
}

std::vector<Distribution> summarise(const std::vector<SampleResult>& samples, int bins)
{
    if (samples.empty())
        return {};
    auto column = [&](double SampleResult::*member) {
        std::vector<double> values;
        for (const auto& s : samples)
            values.push_back(s.*member);
        return values;
    };
    return {distribution("stiffness_N_per_mm", column(&SampleResult::stiffness), bins),
            distribution("backlash_mm", column(&SampleResult::backlash), bins),
            distribution("lost_motion_mm", column(&SampleResult::lostMotion), bins),
            distribution("peak_thread_load_N", column(&SampleResult::peakLoad), bins),
            distribution("peak_pressure_MPa", column(&SampleResult::peakPressure), bins),
            distribution("roller_load_share", column(&SampleResult::rollerShare), bins)};
}

} // namespace verstak::prs
