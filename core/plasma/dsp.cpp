#include "plasma/dsp.h"

#include "common/error.h"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <numeric>
#include <stdexcept>

namespace verstak::plasma {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kStopbandDb = 90.0;

/// FFTW's planner is not thread-safe; plans are made (and destroyed) under this lock.
std::mutex& plannerMutex()
{
    static std::mutex m;
    return m;
}

double besselI0(double x)
{
    // Power series; converges fast for the β ≤ 12 used here.
    double sum = 1.0, term = 1.0;
    const double q = x * x / 4.0;
    for (int k = 1; k < 60; ++k) {
        term *= q / (double(k) * double(k));
        sum += term;
        if (term < 1e-17 * sum)
            break;
    }
    return sum;
}

} // namespace

std::vector<double> lowPassKaiser(int taps, double cutoff, double beta)
{
    std::vector<double> h(static_cast<std::size_t>(taps));
    const double mid = 0.5 * (taps - 1);
    const double i0b = besselI0(beta);
    for (int i = 0; i < taps; ++i) {
        const double t = i - mid;
        const double sinc = t == 0 ? 2.0 * cutoff : std::sin(2.0 * kPi * cutoff * t) / (kPi * t);
        const double r = taps > 1 ? (2.0 * i / (taps - 1) - 1.0) : 0.0;
        h[std::size_t(i)] = sinc * besselI0(beta * std::sqrt(std::max(0.0, 1.0 - r * r))) / i0b;
    }
    const double sum = std::accumulate(h.begin(), h.end(), 0.0);
    for (double& v : h)
        v /= sum;
    return h;
}

// ---- decimator -----------------------------------------------------------------------

struct Decimator::Stage
{
    int factor;
    std::vector<double> taps; // time-reversed, so output = dot(taps, window)
    std::vector<double> buffer;
    std::size_t next;         // index in buffer of the newest sample of the next output

    Stage(int m, std::vector<double> h) : factor(m), taps(std::move(h))
    {
        std::reverse(taps.begin(), taps.end());
        reset();
    }
    void reset()
    {
        buffer.assign(taps.size() - 1, 0.0);
        next = taps.size() - 1;
    }
    void process(const double* in, std::size_t n, std::vector<double>& out)
    {
        buffer.insert(buffer.end(), in, in + n);
        const std::size_t len = taps.size();
        const double* h = taps.data();
        while (next < buffer.size()) {
            const double* x = buffer.data() + next + 1 - len;
            double acc = 0.0;
            for (std::size_t k = 0; k < len; ++k)
                acc += h[k] * x[k];
            out.push_back(acc);
            next += std::size_t(factor);
        }
        // Keep what the next outputs still need.
        const std::size_t keepFrom = next + 1 - len;
        const std::size_t drop = std::min(keepFrom, buffer.size());
        buffer.erase(buffer.begin(), buffer.begin() + std::ptrdiff_t(drop));
        next -= drop;
    }
};

Decimator::Decimator(double inputRate, double minOutputRate, double passband_hz) : inputRate_(inputRate)
{
    if (!(inputRate > 0) || !(minOutputRate > 0))
        throw std::invalid_argument("Decimator: rates must be positive");
    int wanted = std::max(1, int(std::floor(inputRate / minOutputRate)));
    // The largest factor ≤ wanted that splits into stages of 2…10.
    auto splits = [](int d, std::vector<int>* factors) {
        std::vector<int> f;
        while (d > 1) {
            int pick = 0;
            for (int m = 10; m >= 2; --m)
                if (d % m == 0) {
                    pick = m;
                    break;
                }
            if (!pick)
                return false;
            f.push_back(pick);
            d /= pick;
        }
        if (factors)
            *factors = f;
        return true;
    };
    while (wanted > 1 && !splits(wanted, nullptr))
        --wanted;
    splits(wanted, &factors_);
    std::sort(factors_.begin(), factors_.end(), std::greater<int>()); // widest transition first
    total_ = wanted;
    double rate = inputRate;
    const double beta = 0.1102 * (kStopbandDb - 8.7);
    for (int m : factors_) {
        const double outRate = rate / m;
        const double pass = std::min(passband_hz, 0.4 * outRate);
        const double stop = outRate - pass; // aliases into [0, pass] come from here up
        const double transition = 2.0 * kPi * (stop - pass) / rate;
        int taps = int(std::ceil((kStopbandDb - 8.0) / (2.285 * transition))) + 1;
        taps = std::max(taps, 2 * m + 1);
        stages_.push_back(std::make_unique<Stage>(m, lowPassKaiser(taps, 0.5 * (pass + stop) / rate, beta)));
        rate = outRate;
    }
}

Decimator::~Decimator() = default;
Decimator::Decimator(Decimator&&) noexcept = default;
Decimator& Decimator::operator=(Decimator&&) noexcept = default;

int Decimator::tapCount() const
{
    int n = 0;
    for (const auto& s : stages_)
        n += int(s->taps.size());
    return n;
}

void Decimator::reset()
{
    for (auto& s : stages_)
        s->reset();
}

void Decimator::process(const double* in, std::size_t n, std::vector<double>& out)
{
    if (stages_.empty()) {
        out.insert(out.end(), in, in + n);
        return;
    }
    const double* src = in;
    std::size_t count = n;
    for (std::size_t i = 0; i < stages_.size(); ++i) {
        std::vector<double>& dst = i + 1 == stages_.size() ? out : scratch_[i % 2];
        if (&dst != &out)
            dst.clear();
        stages_[i]->process(src, count, dst);
        if (&dst != &out) {
            src = dst.data();
            count = dst.size();
        }
    }
}

void Decimator::process(const std::int32_t* in, std::size_t n, double scale, std::vector<double>& out)
{
    converted_.resize(n);
    for (std::size_t i = 0; i < n; ++i)
        converted_[i] = double(in[i]) * scale;
    process(converted_.data(), n, out);
}

// ---- windows ---------------------------------------------------------------------------

WindowKind windowFromName(const std::string& name)
{
    if (name == "rectangular")
        return WindowKind::Rectangular;
    if (name == "hamming")
        return WindowKind::Hamming;
    if (name == "blackman")
        return WindowKind::Blackman;
    if (name == "flattop")
        return WindowKind::FlatTop;
    return WindowKind::Hann;
}

std::vector<double> makeWindow(WindowKind kind, std::size_t n)
{
    std::vector<double> w(n, 1.0);
    // Periodic (DFT-even) windows: the right choice for spectral analysis.
    for (std::size_t i = 0; i < n; ++i) {
        const double x = 2.0 * kPi * double(i) / double(n);
        switch (kind) {
        case WindowKind::Rectangular: break;
        case WindowKind::Hann: w[i] = 0.5 - 0.5 * std::cos(x); break;
        case WindowKind::Hamming: w[i] = 0.54 - 0.46 * std::cos(x); break;
        case WindowKind::Blackman: w[i] = 0.42 - 0.5 * std::cos(x) + 0.08 * std::cos(2 * x); break;
        case WindowKind::FlatTop: // HFT/SRS flat top (as in MATLAB's flattopwin)
            w[i] = 0.21557895 - 0.41663158 * std::cos(x) + 0.277263158 * std::cos(2 * x) - 0.083578947 * std::cos(3 * x) +
                   0.006947368 * std::cos(4 * x);
            break;
        }
    }
    return w;
}

// ---- Welch -----------------------------------------------------------------------------

WelchSpectrum::WelchSpectrum(std::size_t segment, double overlap, WindowKind window, double sampleRate)
    : n_(segment), fs_(sampleRate)
{
    if (segment < 8)
        throw std::invalid_argument("WelchSpectrum: segment below 8 samples");
    hop_ = std::max<std::size_t>(1, std::size_t(std::llround(double(segment) * (1.0 - overlap))));
    window_ = makeWindow(window, segment);
    for (double w : window_) {
        sumW_ += w;
        sumW2_ += w * w;
    }
    enbw_ = double(n_) * sumW2_ / (sumW_ * sumW_);
    std::lock_guard<std::mutex> lock(plannerMutex());
    in_ = fftw_alloc_real(n_);
    out_ = reinterpret_cast<std::complex<double>*>(fftw_alloc_complex(n_ / 2 + 1));
    plan_ = fftw_plan_dft_r2c_1d(int(n_), in_, reinterpret_cast<fftw_complex*>(out_), FFTW_MEASURE);
    if (!plan_)
        throw std::runtime_error("FFTW could not plan a transform of " + std::to_string(n_) + " points");
}

WelchSpectrum::~WelchSpectrum()
{
    std::lock_guard<std::mutex> lock(plannerMutex());
    fftw_destroy_plan(static_cast<fftw_plan>(plan_));
    fftw_free(in_);
    fftw_free(out_);
}

void WelchSpectrum::analyse(const double* x, std::size_t n, Result& r)
{
    if (n < n_)
        throw std::invalid_argument("WelchSpectrum: record shorter than one segment");
    const std::size_t bins = n_ / 2 + 1;
    r.frequency_hz.resize(bins);
    r.psd.assign(bins, 0.0);
    r.amplitude.assign(bins, 0.0);
    for (std::size_t k = 0; k < bins; ++k)
        r.frequency_hz[k] = double(k) * fs_ / double(n_);
    double mean = 0.0;
    for (std::size_t i = 0; i < n; ++i)
        mean += x[i];
    mean /= double(n);
    r.mean = mean;
    const std::size_t segments = (n - n_) / hop_ + 1;
    for (std::size_t s = 0; s < segments; ++s) {
        const double* seg = x + s * hop_;
        for (std::size_t i = 0; i < n_; ++i)
            in_[i] = (seg[i] - mean) * window_[i];
        fftw_execute(static_cast<fftw_plan>(plan_));
        for (std::size_t k = 0; k < bins; ++k) {
            const double m2 = std::norm(out_[k]);
            r.psd[k] += m2;
            r.amplitude[k] += std::sqrt(m2);
        }
    }
    const double psdScale = 1.0 / (fs_ * sumW2_ * double(segments));
    const double ampScale = 1.0 / (sumW_ * double(segments));
    for (std::size_t k = 0; k < bins; ++k) {
        const bool edge = k == 0 || (n_ % 2 == 0 && k == bins - 1);
        r.psd[k] *= (edge ? 1.0 : 2.0) * psdScale;
        r.amplitude[k] *= (edge ? 1.0 : 2.0) * ampScale;
    }
    r.segments = int(segments);
}

} // namespace verstak::plasma
