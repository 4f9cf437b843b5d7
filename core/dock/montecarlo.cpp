// JCGM 101 Monte Carlo of a measurement chain, adaptive procedure of §7.9.
//
// Random numbers: Philox4x64-10 (numerics/random.h), key (seed, stream), counter
// (trial, ⌊source/8⌋, 0, 0), 32 bits per source — a trial's errors are a function of its
// index alone.
// Work: batches of M trials; each thread takes the next batch, draws its errors and
// evaluates the chain on MeasurementChain::kBatch trials at a time, then summarises the
// batch (mean, standard deviation, coverage interval). The §7.9.4 stopping rule is applied
// to batches 0, 1, 2, … in order as they complete, so it stops at the same batch h for
// any number of threads; batches beyond h that other threads had started are dropped.
// Summaries: batch moments merged (Chan et al.) and the coverage interval's order
// statistics selected over the final sample (a branch-free threshold scan and nth_element
// on the few values that pass it), the six (axis, end) selections spread over the threads.
#include "dock/analysis.h"

#include "common/error.h"
#include "common/threads.h"
#include "numerics/random.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <new>
#include <optional>
#include <thread>

#ifdef __linux__
#include <sys/mman.h>
#endif

namespace verstak::dock {
namespace {

/// How a source's 64-bit word becomes its error.
struct Draw
{
    enum Kind
    {
        Zero,
        Uniform,
        Normal
    } kind = Zero;
    double scale = 0.0; ///< the limit (uniform within ±limit) or σ = limit/3 (normal)
};

struct Moments
{
    double count = 0.0;
    Vec3 mean = Vec3::Zero();
    Vec3 squares = Vec3::Zero(); ///< Σ (y − mean)²

    /// Chan, Golub and LeVeque's pairwise update: exact moments of the union.
    void merge(const Moments& other)
    {
        const double total = count + other.count;
        const Vec3 delta = other.mean - mean;
        squares += other.squares + delta.cwiseProduct(delta) * (count * other.count / total);
        mean += delta * (other.count / total);
        count = total;
    }
    Vec3 std() const { return (squares / std::max(1.0, count - 1.0)).cwiseSqrt(); }
};

struct BatchSummary
{
    Moments moments;
    Vec3 low, high;
};

/// JCGM 101 §7.7.2 for M values: q = pM (rounded), r = (M − q)/2, interval [y_(r), y_(r+q)]
/// (1-based); returned as 0-based ranks.
std::pair<std::size_t, std::size_t> coverageRanks(std::size_t values, double coverage)
{
    const long long M = static_cast<long long>(values);
    const long long q = static_cast<long long>(std::floor(coverage * static_cast<double>(M) + 0.5));
    const long long r = std::max<long long>(1, (M - q + 1) / 2);
    return {static_cast<std::size_t>(r - 1), static_cast<std::size_t>(std::min(M - 1, r + q - 1))};
}

/// The keep-th value (1-based) in `Before` order of the values in `parts` (each of `size`
/// values): one pass that keeps, chunk by chunk, the values not after a threshold — first
/// `bound`, then the keep-th of those kept so far, updated when the buffer is cut back to
/// `keep` by nth_element — written without a branch per value so that the scan runs at
/// memory speed. `bound` must have at least `keep` values at or before it (±∞ always does):
/// a close one saves the cuts, which were most of the time of a selection.
/// Order statistics are values, so the answer does not depend on the order of the parts.
template <typename Before>
double orderStatistic(const std::vector<const double*>& parts, std::size_t size, std::size_t keep, double bound)
{
    constexpr std::size_t kChunk = 256;
    const Before before;
    double threshold = bound;
    std::vector<double> buffer(2 * keep + kChunk);
    std::size_t kept = 0;
    auto cut = [&] {
        std::nth_element(buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(keep - 1),
                         buffer.begin() + static_cast<std::ptrdiff_t>(kept), before);
        kept = keep;
        threshold = buffer[keep - 1];
    };
    for (const double* part : parts)
        for (std::size_t offset = 0; offset < size; offset += kChunk)
        {
            const std::size_t end = std::min(size, offset + kChunk);
            double* out = buffer.data();
            for (std::size_t i = offset; i < end; ++i)
            {
                const double v = part[i];
                out[kept] = v;
                kept += before(threshold, v) ? 0 : 1;
            }
            if (kept >= 2 * keep)
                cut();
        }
    cut();
    return threshold;
}

/// The order statistics y_(low) and y_(high) (0-based ranks) of one batch's `size` values.
std::pair<double, double> orderStatistics(const double* values, std::size_t size, std::size_t low, std::size_t high)
{
    constexpr double kInfinity = std::numeric_limits<double>::infinity();
    return {orderStatistic<std::less<double>>({values}, size, low + 1, kInfinity),
            orderStatistic<std::greater<double>>({values}, size, size - high, -kInfinity)};
}

double spreadOfMeans(const std::vector<double>& values)
{
    const double h = static_cast<double>(values.size());
    double mean = 0.0;
    for (const double v : values)
        mean += v;
    mean /= h;
    double squares = 0.0;
    for (const double v : values)
        squares += (v - mean) * (v - mean);
    return std::sqrt(squares / (h * (h - 1.0))); // JCGM 101 (13): s of the average of h values
}

/// §7.9.4 c–h over the first `count` batch summaries: the standard deviations of the batch
/// values of y, u(y), y_low and y_high; stable once twice each is within the numerical
/// tolerance δ (§7.9.2).
bool stable(const std::vector<std::optional<BatchSummary>>& batches, std::size_t count,
            const MonteCarloSettings& settings, Vec3& tolerance)
{
    bool result = true;
    for (int a = 0; a < 3; ++a)
    {
        std::vector<double> means, stds, lows, highs;
        for (std::size_t h = 0; h < count; ++h)
        {
            const BatchSummary& b = *batches[h];
            means.push_back(b.moments.mean(a));
            stds.push_back(b.moments.std()(a));
            lows.push_back(b.low(a));
            highs.push_back(b.high(a));
        }
        tolerance(a) = 0.0;
        if (settings.tolerance)
            tolerance(a) = *settings.tolerance;
        else
        {
            double u = 0.0;
            for (const double s : stds)
                u += s;
            u /= static_cast<double>(count);
            if (u > 0.0)
                tolerance(a) = 0.5 * std::pow(10.0, std::floor(std::log10(u)) - (settings.significantDigits - 1));
        }
        for (const auto* values : {&means, &stds, &lows, &highs})
            result = result && 2.0 * spreadOfMeans(*values) <= tolerance(a);
    }
    return result;
}

class BatchRunner
{
public:
    BatchRunner(const MeasurementChain& chain, const MonteCarloSettings& settings, std::uint64_t stream,
                std::size_t batchSize, const Progress* progress)
        : chain_(chain), generator_({settings.seed, stream}), batchSize_(batchSize), coverage_(settings.coverage),
          progress_(progress)
    {
        for (const ErrorSource& s : chain.sources())
            draws_.push_back(s.limit == 0.0 ? Draw{}
                             : s.distribution == Distribution::Normal ? Draw{Draw::Normal, s.limit / 3.0}
                                                                      : Draw{Draw::Uniform, s.limit});
    }

    /// Trials [h·M, (h+1)·M) as three arrays (x, then y, then z) in `values` (3M doubles),
    /// and their summary.
    BatchSummary run(std::size_t h, double* values) const
    {
        constexpr std::size_t kBatch = MeasurementChain::kBatch;
        const std::size_t sources = draws_.size();
        double* x = values;
        double* y = x + batchSize_;
        double* z = y + batchSize_;
        std::vector<double> errors(std::max<std::size_t>(1, sources) * kBatch);
        std::vector<std::uint32_t> bits(8 * ((sources + 7) / 8) * kBatch);
        const std::uint64_t first = static_cast<std::uint64_t>(h) * batchSize_;
        for (std::size_t offset = 0; offset < batchSize_; offset += kBatch)
        {
            if (progress_ && offset % (32 * kBatch) == 0)
                progress_->checkCancelled();
            const std::size_t count = std::min(kBatch, batchSize_ - offset);
            // Source i: 32-bit half i mod 2 of word ⌊i/2⌋ mod 4 of the block at counter (t, ⌊i/8⌋, 0, 0).
            for (std::size_t group = 0; 8 * group < sources; ++group)
                for (std::size_t t = 0; t < count; ++t)
                {
                    const Philox4x64::Block words = generator_({first + offset + t, group, 0, 0});
                    std::uint32_t* column = bits.data() + 8 * group * kBatch + t;
                    for (std::size_t w = 0; w < 4; ++w)
                    {
                        column[(2 * w) * kBatch] = static_cast<std::uint32_t>(words[w]);
                        column[(2 * w + 1) * kBatch] = static_cast<std::uint32_t>(words[w] >> 32);
                    }
                }
            for (std::size_t i = 0; i < sources; ++i)
            {
                const Draw& d = draws_[i];
                const std::uint32_t* b = bits.data() + i * kBatch;
                double* e = errors.data() + i * kBatch;
                if (d.kind == Draw::Uniform)
                    for (std::size_t t = 0; t < count; ++t)
                        e[t] = d.scale * symmetricUniform(b[t]);
                else if (d.kind == Draw::Normal)
                    for (std::size_t t = 0; t < count; ++t)
                        e[t] = d.scale * normalQuantile(openUniform(b[t]));
                else
                    std::fill(e, e + count, 0.0);
            }
            chain_.evaluateBatch(errors.data(), kBatch, count, x + offset, y + offset, z + offset);
        }
        BatchSummary summary;
        summary.moments = moments(x, y, z, batchSize_);
        const auto [lowRank, highRank] = coverageRanks(batchSize_, coverage_);
        for (int a = 0; a < 3; ++a)
        {
            const auto [low, high] = orderStatistics(x + a * batchSize_, batchSize_, lowRank, highRank);
            summary.low(a) = low;
            summary.high(a) = high;
        }
        return summary;
    }

    static Moments moments(const double* x, const double* y, const double* z, std::size_t size)
    {
        Moments m;
        m.count = static_cast<double>(size);
        const double* axes[3] = {x, y, z};
        for (int a = 0; a < 3; ++a)
        {
            double sum = 0.0;
            for (std::size_t t = 0; t < size; ++t)
                sum += axes[a][t];
            const double mean = sum / m.count;
            double squares = 0.0;
            for (std::size_t t = 0; t < size; ++t)
            {
                const double d = axes[a][t] - mean;
                squares += d * d;
            }
            if (!std::isfinite(sum) || !std::isfinite(squares))
                throw NumericError("Monte Carlo produced a non-finite point");
            m.mean(a) = mean;
            m.squares(a) = squares;
        }
        return m;
    }

private:
    const MeasurementChain& chain_;
    Philox4x64 generator_;
    std::size_t batchSize_;
    double coverage_;
    const Progress* progress_;
    std::vector<Draw> draws_;
};

/// Where the batches' values live until the final selection: slabs of whole batches,
/// 2 MiB-aligned and (on Linux) marked for transparent huge pages. Fresh 4 KiB pages cost
/// a fault each on first write — 12 000 for 2·10⁶ trials, an eighth of a one-thread run,
/// and more with two threads faulting into one address space; huge pages make that ~50.
class SampleStore
{
public:
    SampleStore(std::size_t batches, std::size_t batchValues)
        : batchValues_(batchValues),
          perSlab_(std::max<std::size_t>(1, kAlignment / (batchValues * sizeof(double)))),
          slabBytes_((perSlab_ * batchValues * sizeof(double) + kAlignment - 1) / kAlignment * kAlignment),
          slabs_((batches + perSlab_ - 1) / perSlab_)
    {
    }
    /// Batch h's values (batchValues doubles, not initialised); thread-safe.
    double* batch(std::size_t h)
    {
        std::unique_ptr<double[], Free>& slab = slabs_[h / perSlab_];
        {
            std::lock_guard lock(mutex_);
            if (!slab)
            {
                slab.reset(static_cast<double*>(std::aligned_alloc(kAlignment, slabBytes_)));
                if (!slab)
                    throw std::bad_alloc();
#ifdef __linux__
                ::madvise(slab.get(), slabBytes_, MADV_HUGEPAGE); // a hint: without it, 4 KiB pages
#endif
            }
        }
        return slab.get() + (h % perSlab_) * batchValues_;
    }

private:
    struct Free
    {
        void operator()(double* p) const { std::free(p); }
    };
    static constexpr std::size_t kAlignment = std::size_t{2} << 20;
    std::size_t batchValues_, perSlab_, slabBytes_;
    std::vector<std::unique_ptr<double[], Free>> slabs_;
    std::mutex mutex_;
};

} // namespace

MonteCarloResult monteCarlo(const MeasurementChain& chain, const MonteCarloSettings& settings, std::uint64_t stream,
                            Progress* progress)
{
    const auto started = std::chrono::steady_clock::now();
    const int threads = resolveThreadCount(settings.threads);
    // §7.9.4: batch size M = max(J, 10⁴) with J the smallest integer ≥ 100/(1 − p).
    const long long J = static_cast<long long>(std::ceil(100.0 / (1.0 - settings.coverage) - 1e-9));
    const std::size_t batchSize = static_cast<std::size_t>(std::max(J, 10'000LL));
    const std::size_t maxBatches =
        static_cast<std::size_t>(std::max(2LL, settings.maxTrials / static_cast<long long>(batchSize)));
    const BatchRunner runner(chain, settings, stream, batchSize, progress);

    // Each batch's values are written once by the thread that runs it (not zero-filled
    // first, which was a tenth of a one-thread run).
    SampleStore store(maxBatches, 3 * batchSize);
    std::vector<const double*> values(maxBatches);
    std::vector<std::optional<BatchSummary>> summaries(maxBatches);
    std::atomic<std::size_t> next{0};
    std::atomic<std::size_t> last{maxBatches - 1}; // the batch the stopping rule stopped at
    std::size_t checked = 0;                        // batches 0 … checked − 1 done and examined
    bool converged = false;
    Vec3 tolerance = Vec3::Zero();
    std::mutex mutex;
    std::exception_ptr failure;

    auto worker = [&] {
        try
        {
            for (std::size_t h = next++; h <= last; h = next++)
            {
                double* batch = store.batch(h);
                const BatchSummary summary = runner.run(h, batch);
                std::lock_guard lock(mutex);
                values[h] = batch;
                summaries[h] = summary;
                while (checked <= last && checked < maxBatches && summaries[checked])
                {
                    ++checked;
                    if (checked >= 2 && !converged && stable(summaries, checked, settings, tolerance))
                    {
                        converged = true;
                        last = checked - 1;
                    }
                }
            }
        }
        catch (...)
        {
            std::lock_guard lock(mutex);
            if (!failure)
                failure = std::current_exception();
            last = 0;
            next = maxBatches;
        }
    };
    runOnThreads(std::min<int>(threads, static_cast<int>(maxBatches)), [&](int) { worker(); }, [&] {
        last = 0; // a thread could not be created: the running workers finish their batch
        next = maxBatches;
    });
    if (failure)
        std::rethrow_exception(failure);
    if (progress)
        progress->checkCancelled();

    const std::size_t used = last + 1;
    if (!converged)
        stable(summaries, used, settings, tolerance); // the tolerance of the last check
    MonteCarloResult result;
    Moments all;
    for (std::size_t h = 0; h < used; ++h)
        all.merge(summaries[h]->moments);
    result.mean = all.mean;
    result.std = all.std();
    // The coverage interval over the whole sample: six selections (three axes, two ends),
    // shared out over the threads as the batches were — run one after the other they were
    // a sixth of a one-thread run, which capped two threads at 1.7×. Each batch has its
    // r_b-th value at or below its y_low, so when the batches' r_b add up to the sample's r
    // the largest batch y_low bounds the sample's (and likewise for y_high).
    const auto [lowRank, highRank] = coverageRanks(used * batchSize, settings.coverage);
    const auto [batchLowRank, batchHighRank] = coverageRanks(batchSize, settings.coverage);
    const std::size_t lowKeep = lowRank + 1, highKeep = used * batchSize - highRank;
    constexpr double kInfinity = std::numeric_limits<double>::infinity();
    Vec3 lowBound = Vec3::Constant(kInfinity), highBound = Vec3::Constant(-kInfinity);
    if (used * (batchLowRank + 1) >= lowKeep)
    {
        lowBound = summaries[0]->low;
        for (std::size_t h = 1; h < used; ++h)
            lowBound = lowBound.cwiseMax(summaries[h]->low);
    }
    if (used * (batchSize - batchHighRank) >= highKeep)
    {
        highBound = summaries[0]->high;
        for (std::size_t h = 1; h < used; ++h)
            highBound = highBound.cwiseMin(summaries[h]->high);
    }
    std::array<std::vector<const double*>, 3> parts;
    for (int a = 0; a < 3; ++a)
        for (std::size_t h = 0; h < used; ++h)
            parts[static_cast<std::size_t>(a)].push_back(values[h] + a * batchSize);
    std::array<double, 6> ends{};
    std::atomic<int> nextEnd{0};
    runOnThreads(std::min(threads, 6), [&](int) {
        try
        {
            for (int task = nextEnd++; task < 6; task = nextEnd++)
            {
                const int a = task / 2;
                const auto& axis = parts[static_cast<std::size_t>(a)];
                ends[static_cast<std::size_t>(task)] =
                    task % 2 == 0 ? orderStatistic<std::less<double>>(axis, batchSize, lowKeep, lowBound(a))
                                  : orderStatistic<std::greater<double>>(axis, batchSize, highKeep, highBound(a));
            }
        }
        catch (...)
        {
            std::lock_guard lock(mutex);
            if (!failure)
                failure = std::current_exception();
            nextEnd = 6;
        }
    }, [&] { nextEnd = 6; });
    if (failure)
        std::rethrow_exception(failure);
    for (int a = 0; a < 3; ++a)
    {
        result.low(a) = ends[static_cast<std::size_t>(2 * a)];
        result.high(a) = ends[static_cast<std::size_t>(2 * a + 1)];
    }
    result.trials = static_cast<long long>(used * batchSize);
    result.batches = static_cast<int>(used);
    result.converged = converged;
    result.tolerance = tolerance;
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return result;
}

} // namespace verstak::dock
