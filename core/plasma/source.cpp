#include "plasma/source.h"

#include <algorithm>
#include <cmath>
#include <complex>

namespace verstak::plasma {
namespace {
constexpr double kTwoPi = 6.283185307179586;
constexpr std::size_t kBlock = 1024;
constexpr int kPinkRows = 24;

inline std::uint64_t nextRandom(std::uint64_t& s)
{
    // wyrand: one 64-bit multiply per draw, good statistics, fast enough for 10 MS/s.
    s += 0xa0761d6478bd642full;
    const __uint128_t m = __uint128_t(s) * __uint128_t(s ^ 0xe7037ed1a0b428dbull);
    return std::uint64_t(m >> 64) ^ std::uint64_t(m);
}

/// Approximately standard normal from one draw: the sum of four 16-bit uniforms (Irwin–Hall,
/// variance 1/3 before scaling); tails end at ±3.46 σ, which noise modelling does not miss.
inline double gaussian(std::uint64_t& s)
{
    const std::uint64_t r = nextRandom(s);
    const double sum = double(r & 0xffff) + double((r >> 16) & 0xffff) + double((r >> 32) & 0xffff) + double(r >> 48);
    return (sum / 65536.0 - 2.0) * 1.7320508075688772;
}
} // namespace

/// A sinusoid at one frequency with its amplitude in each state (0 where absent).
struct SimulatorSource::Component
{
    double frequency;
    std::vector<double> amplitude; // per state; mains: one entry used for all
    bool mains = false;
    std::complex<double> phasor{1.0, 0.0};
    std::complex<double> rotation;
};

struct SimulatorSource::Burst
{
    std::complex<double> phasor; // amplitude · e^{iφ}
    std::complex<double> rotation; // decay · e^{iω}
};

SimulatorSource::SimulatorSource(const Study& study, int onlyState, unsigned seedOffset)
    : study_(study), onlyState_(onlyState), eventRng_(study.acquisition.seed * 7919ull + seedOffset + 17)
{
    const Acquisition& a = study.acquisition;
    info_.sample_rate_hz = a.sample_rate_hz;
    info_.adc_bits = a.adc_bits;
    info_.volts_per_count = a.full_scale_v / std::ldexp(1.0, a.adc_bits - 1);
    info_.shunt_ohm = a.shunt_ohm;
    info_.source = "simulator";
    maxCount_ = std::ldexp(1.0, a.adc_bits - 1) - 1.0;
    rng_ = (std::uint64_t(a.seed) << 20) ^ (std::uint64_t(seedOffset) * 0x9E3779B97F4A7C15ull) ^ 0x5151;
    double t = 0.0;
    for (const ScheduleStep& step : study.schedule) {
        stepStart_.push_back(t);
        int index = 0;
        for (std::size_t i = 0; i < study.states.size(); ++i)
            if (study.states[i].name == step.state)
                index = int(i);
        stepState_.push_back(index);
        t += step.duration_s;
    }
    const double duration = onlyState >= 0 ? a.duration_s : std::min(a.duration_s > 0 ? a.duration_s : t, t);
    total_ = std::uint64_t(std::llround(duration * a.sample_rate_hz));
    // One component per distinct frequency over all states.
    const std::size_t nStates = study.states.size();
    for (std::size_t s = 0; s < nStates; ++s)
        for (const Harmonic& h : study.states[s].harmonics) {
            auto it = std::find_if(components_.begin(), components_.end(),
                                   [&](const Component& c) { return !c.mains && c.frequency == h.frequency_hz; });
            if (it == components_.end()) {
                components_.push_back({h.frequency_hz, std::vector<double>(nStates, 0.0), false, {1.0, 0.0}, {1.0, 0.0}});
                it = components_.end() - 1;
            }
            it->amplitude[s] += h.amplitude_ma;
        }
    for (std::size_t k = 0; k < a.mains_ma.size(); ++k)
        if (a.mains_ma[k] > 0)
            components_.push_back({a.mains_hz * double(k + 1), {a.mains_ma[k]}, true, {1.0, 0.0}, {1.0, 0.0}});
    std::uniform_real_distribution<double> phase(0.0, kTwoPi);
    for (Component& c : components_) {
        c.phasor = std::polar(1.0, phase(eventRng_));
        c.rotation = std::polar(1.0, kTwoPi * c.frequency / a.sample_rate_hz);
    }
    pinkRows_.assign(kPinkRows, 0.0);
    block_.resize(kBlock);
    blockUsed_ = kBlock;
    weights_.assign(nStates, 0.0);
}

SimulatorSource::~SimulatorSource() = default;

void SimulatorSource::stateWeights(double t, std::vector<double>& w) const
{
    std::fill(w.begin(), w.end(), 0.0);
    if (onlyState_ >= 0) {
        w[std::size_t(onlyState_)] = 1.0;
        return;
    }
    const std::size_t step = std::size_t(std::upper_bound(stepStart_.begin(), stepStart_.end(), t) - stepStart_.begin()) - 1;
    const int now = stepState_[step];
    const double into = t - stepStart_[step];
    const double transition = study_.acquisition.transition_s;
    if (step == 0 || transition <= 0 || into >= transition) {
        w[std::size_t(now)] = 1.0;
        return;
    }
    const double f = into / transition;
    w[std::size_t(now)] += f;
    w[std::size_t(stepState_[step - 1])] += 1.0 - f;
}

int SimulatorSource::stateAt(double t) const
{
    if (onlyState_ >= 0)
        return onlyState_;
    const std::size_t step = std::size_t(std::upper_bound(stepStart_.begin(), stepStart_.end(), t) - stepStart_.begin()) - 1;
    return stepState_[step];
}

std::string SimulatorSource::scriptedState(std::uint64_t index) const
{
    return study_.states[std::size_t(stateAt(double(index) / info_.sample_rate_hz))].name;
}

void SimulatorSource::enterState(int state)
{
    if (onlyState_ >= 0 || state < 0 || std::size_t(state) >= study_.states.size())
        return;
    const double t = double(blockIndex_ * kBlock) / info_.sample_rate_hz;
    if (stepState_.back() == state)
        return;
    if (t <= stepStart_.back())
        stepState_.back() = state;
    else {
        stepStart_.push_back(t);
        stepState_.push_back(state);
    }
}

std::vector<std::pair<double, std::string>> SimulatorSource::scriptedChanges() const
{
    std::vector<std::pair<double, std::string>> changes;
    const double end = double(total_) / info_.sample_rate_hz;
    for (std::size_t i = 1; i < stepStart_.size(); ++i)
        if (stepState_[i] != stepState_[i - 1] && stepStart_[i] < end)
            changes.emplace_back(stepStart_[i], study_.states[std::size_t(stepState_[i])].name);
    return changes;
}

void SimulatorSource::generateBlock()
{
    const double fs = info_.sample_rate_hz;
    const double t0 = double(blockIndex_ * kBlock) / fs;
    stateWeights(t0 + 0.5 * kBlock / fs, weights_);
    double dc = 0, white = 0, pink = 0, burstRate = 0, burstAmp = 0, burstFreq = 0, burstDecay = 0, wsum = 0;
    for (std::size_t s = 0; s < weights_.size(); ++s) {
        const double w = weights_[s];
        if (w == 0)
            continue;
        const StateSignature& st = study_.states[s];
        dc += w * st.dc_ma;
        white += w * st.white_ma;
        pink += w * st.pink_ma;
        burstRate += w * st.burst_rate_hz;
        burstAmp += w * st.burst_ma;
        burstFreq += w * st.burst_frequency_hz;
        burstDecay += w * st.burst_decay_s;
        wsum += w;
    }
    const double p = powerScale_;
    dc *= p;
    white *= p;
    pink *= p;
    burstAmp *= p;
    // New bursts in this block (Poisson), started at their sample.
    std::vector<std::pair<std::size_t, Burst>> starting;
    if (burstRate > 0 && burstAmp > 0) {
        std::poisson_distribution<int> count(burstRate * kBlock / fs);
        std::uniform_int_distribution<std::size_t> where(0, kBlock - 1);
        std::uniform_real_distribution<double> phase(0.0, kTwoPi);
        std::uniform_real_distribution<double> size(0.5, 1.5);
        for (int n = count(eventRng_); n > 0; --n)
            starting.push_back({where(eventRng_),
                                {std::polar(burstAmp * size(eventRng_), phase(eventRng_)),
                                 std::polar(std::exp(-1.0 / (burstDecay * fs)), kTwoPi * burstFreq / fs)}});
        std::sort(starting.begin(), starting.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    }
    // Component amplitudes for this block.
    std::vector<double> amp(components_.size());
    for (std::size_t c = 0; c < components_.size(); ++c) {
        const Component& k = components_[c];
        if (k.mains)
            amp[c] = k.amplitude[0];
        else {
            double a = 0;
            for (std::size_t s = 0; s < weights_.size(); ++s)
                a += weights_[s] * k.amplitude[s];
            amp[c] = a * p;
        }
    }
    // Pink noise (Voss–McCartney): row r changes every 2^r samples; the sum has a 1/f
    // spectrum from fs/2^kPinkRows up. Rows are N(0, 1/rows) so the sum has unit variance.
    const double rowSigma = 1.0 / std::sqrt(double(kPinkRows));
    const double countsPerMa = 1.0 / info_.maPerCount();
    std::size_t nextStart = 0;
    static thread_local std::vector<double> signal;
    signal.assign(kBlock, dc);
    for (std::size_t c = 0; c < components_.size(); ++c) {
        if (amp[c] == 0) {
            // keep the phase running so a component fades in continuously
            components_[c].phasor *= std::pow(components_[c].rotation, double(kBlock));
            continue;
        }
        std::complex<double> z = components_[c].phasor;
        const std::complex<double> r = components_[c].rotation;
        const double a = amp[c];
        for (std::size_t i = 0; i < kBlock; ++i) {
            signal[i] += a * z.imag();
            z *= r;
        }
        components_[c].phasor = z / std::abs(z); // no drift of the magnitude
    }
    for (std::size_t i = 0; i < kBlock; ++i) {
        while (nextStart < starting.size() && starting[nextStart].first == i)
            bursts_.push_back(starting[nextStart++].second);
        double v = signal[i];
        if (white > 0)
            v += white * gaussian(rng_);
        if (pink > 0) {
            ++pinkCounter_;
            const int row = std::min(kPinkRows - 1, __builtin_ctzll(pinkCounter_));
            const double fresh = rowSigma * gaussian(rng_);
            pinkSum_ += fresh - pinkRows_[std::size_t(row)];
            pinkRows_[std::size_t(row)] = fresh;
            v += pink * pinkSum_;
        }
        for (Burst& b : bursts_) {
            v += b.phasor.imag();
            b.phasor *= b.rotation;
        }
        const double counts = std::nearbyint(v * countsPerMa);
        block_[i] = std::int32_t(std::clamp(counts, -maxCount_ - 1.0, maxCount_));
    }
    // Bursts that rang out leave.
    bursts_.erase(std::remove_if(bursts_.begin(), bursts_.end(), [&](const Burst& b) { return std::norm(b.phasor) < 1e-8 * burstAmp * burstAmp + 1e-30; }),
                  bursts_.end());
    ++blockIndex_;
    blockUsed_ = 0;
}

std::size_t SimulatorSource::read(std::int32_t* out, std::size_t max)
{
    std::size_t n = 0;
    while (n < max && position_ < total_) {
        if (blockUsed_ == kBlock)
            generateBlock();
        const std::size_t take = std::min({max - n, kBlock - blockUsed_, std::size_t(total_ - position_)});
        std::copy_n(block_.data() + blockUsed_, take, out + n);
        blockUsed_ += take;
        position_ += take;
        n += take;
    }
    return n;
}

// ---- PushSource -----------------------------------------------------------------------

PushSource::PushSource(SignalInfo info, std::size_t capacity) : info_(std::move(info)), capacity_(capacity) {}

bool PushSource::push(const std::int32_t* samples, std::size_t n)
{
    std::lock_guard<std::mutex> lock(mutex_);
    const std::size_t room = capacity_ > queue_.size() ? capacity_ - queue_.size() : 0;
    const std::size_t take = std::min(room, n);
    queue_.insert(queue_.end(), samples, samples + take);
    dropped_ += n - take;
    return take == n;
}

std::size_t PushSource::read(std::int32_t* out, std::size_t max)
{
    std::lock_guard<std::mutex> lock(mutex_);
    const std::size_t n = std::min(max, queue_.size());
    std::copy_n(queue_.begin(), n, out);
    queue_.erase(queue_.begin(), queue_.begin() + std::ptrdiff_t(n));
    position_ += n;
    return n;
}

bool PushSource::finished() const
{
    std::lock_guard<std::mutex> lock(mutex_);
    return finished_ && queue_.empty();
}

void PushSource::finish(const std::string& error)
{
    std::lock_guard<std::mutex> lock(mutex_);
    finished_ = true;
    error_ = error;
}

std::uint64_t PushSource::dropped() const
{
    std::lock_guard<std::mutex> lock(mutex_);
    return dropped_;
}

std::string PushSource::error() const
{
    std::lock_guard<std::mutex> lock(mutex_);
    return error_;
}

} // namespace verstak::plasma
