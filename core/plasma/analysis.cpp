#include "plasma/analysis.h"

#include "plasma/pipeline.h"
#include "plasma/source.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace verstak::plasma {
namespace {

std::string edgeName(double hz)
{
    std::ostringstream s;
    s << hz;
    return s.str();
}

std::size_t segmentSamples(double segment_s, double fs)
{
    std::size_t n = 8;
    while (double(n) < segment_s * fs * 0.999)
        n *= 2;
    return n;
}

} // namespace

std::vector<std::string> featureNames(const std::vector<Band>& bands)
{
    std::vector<std::string> names;
    for (const Band& b : bands)
        names.push_back("band_" + edgeName(b.low_hz) + "_" + edgeName(b.high_hz) + "_ma2");
    for (const char* n : {"mean_ma", "rms_ma", "peak_hz", "peak_amplitude_ma", "centroid_hz", "flatness", "mains_fraction", "crest",
                          "kurtosis"})
        names.push_back(n);
    return names;
}

std::vector<double> RecordFeatures::values() const
{
    std::vector<double> v = bandPower_ma2;
    for (double x : {mean_ma, rms_ma, peak_hz, peakAmplitude_ma, centroid_hz, flatness, mainsFraction, crest, kurtosis})
        v.push_back(x);
    return v;
}

RecordAnalyzer::RecordAnalyzer(const Analysis& analysis, double sampleRate, std::size_t recordSamples, double mains_hz)
    : analysis_(analysis), fs_(sampleRate), mains_(mains_hz),
      welch_(std::min(segmentSamples(analysis.segment_s, sampleRate), recordSamples), analysis.overlap, windowFromName(analysis.window),
             sampleRate)
{
}

RecordFeatures RecordAnalyzer::analyse(const double* x, std::size_t n, double start_s)
{
    welch_.analyse(x, n, spectrum_);
    const WelchSpectrum::Result& s = spectrum_;
    RecordFeatures f;
    f.start_s = start_s;
    f.end_s = start_s + double(n) / fs_;
    f.mean_ma = s.mean;
    const double df = fs_ / double(welch_.segment());
    const double nyquist = 0.5 * fs_;
    const double lo = analysis_.low_hz, hi = std::min(analysis_.high_hz, nyquist);
    // Power of a bin range [a, b) in Hz: bins whose centre lies inside.
    auto bandPower = [&](double a, double b) {
        double p = 0;
        for (std::size_t k = 0; k < s.psd.size(); ++k)
            if (s.frequency_hz[k] >= a && s.frequency_hz[k] < b)
                p += s.psd[k] * df;
        return p;
    };
    for (const Band& b : analysis_.bands)
        f.bandPower_ma2.push_back(bandPower(b.low_hz, std::min(b.high_hz, nyquist + df)));
    double total = 0, weighted = 0, logSum = 0, mains = 0;
    std::size_t bins = 0;
    for (std::size_t k = 0; k < s.psd.size(); ++k) {
        const double fk = s.frequency_hz[k];
        if (fk < lo || fk >= hi)
            continue;
        const double p = s.psd[k] * df;
        total += p;
        weighted += p * fk;
        logSum += std::log(std::max(s.psd[k], 1e-30));
        ++bins;
        if (s.amplitude[k] > f.peakAmplitude_ma) {
            f.peakAmplitude_ma = s.amplitude[k];
            f.peak_hz = fk;
        }
        // Within the window's main lobe (±2 bins) of a mains harmonic.
        const double h = std::round(fk / mains_);
        if (h >= 1 && std::abs(fk - h * mains_) <= 2.0 * df)
            mains += p;
    }
    f.rms_ma = std::sqrt(total);
    f.centroid_hz = total > 0 ? weighted / total : 0.0;
    const double arithmetic = bins ? total / (double(bins) * df) : 0.0;
    f.flatness = bins && arithmetic > 0 ? std::exp(logSum / double(bins)) / arithmetic : 0.0;
    f.mainsFraction = total > 0 ? mains / total : 0.0;
    double m2 = 0, m4 = 0, peak = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double d = x[i] - s.mean;
        const double d2 = d * d;
        m2 += d2;
        m4 += d2 * d2;
        peak = std::max(peak, std::abs(d));
    }
    m2 /= double(n);
    m4 /= double(n);
    f.crest = m2 > 0 ? peak / std::sqrt(m2) : 0.0;
    f.kurtosis = m2 > 0 ? m4 / (m2 * m2) - 3.0 : 0.0;
    return f;
}

std::vector<double> detectionFeatures(const RecordFeatures& f)
{
    // Shape apart from level: the discharge's spectrum keeps its shape in a state while its
    // level follows the power supply, so the band powers enter relative to the total.
    std::vector<double> v;
    double total = 0;
    for (double p : f.bandPower_ma2)
        total += p;
    for (double p : f.bandPower_ma2)
        v.push_back(std::log10(p / (total + 1e-30) + 1e-9));
    v.push_back(std::log10(total + 1e-12));
    v.push_back(std::log10(std::abs(f.mean_ma) + 1e-6));
    v.push_back(f.centroid_hz / 1000.0);
    v.push_back(f.flatness);
    v.push_back(f.mainsFraction);
    v.push_back(std::log10(std::max(f.kurtosis + 3.0, 1e-3)));
    return v;
}

StateDetector::StateDetector(std::vector<StateReference> references, const Detection& settings)
    : references_(std::move(references)), settings_(settings)
{
}

StateDetector::Decision StateDetector::classify(const RecordFeatures& f)
{
    const std::vector<double> x = detectionFeatures(f);
    Decision d;
    d.distance = std::numeric_limits<double>::infinity();
    for (std::size_t s = 0; s < references_.size(); ++s) {
        const StateReference& r = references_[s];
        double sum = 0;
        for (std::size_t i = 0; i < x.size() && i < r.mean.size(); ++i) {
            const double z = (x[i] - r.mean[i]) / r.spread[i];
            sum += z * z;
        }
        const double dist = std::sqrt(sum / double(x.size()));
        if (dist < d.distance) {
            d.distance = dist;
            d.raw = int(s);
        }
    }
    if (d.distance > settings_.reject_distance)
        d.raw = -1;
    d.from = current_;
    if (d.raw == current_) {
        candidate_ = -1;
        candidateCount_ = 0;
    } else {
        if (d.raw == candidate_)
            ++candidateCount_;
        else {
            candidate_ = d.raw;
            candidateCount_ = 1;
        }
        if (candidateCount_ >= settings_.confirm_records || current_ == -1) {
            d.changed = current_ != d.raw;
            current_ = d.raw;
            candidate_ = -1;
            candidateCount_ = 0;
        }
    }
    d.state = current_;
    return d;
}

std::vector<StateReference> learnReferences(const Study& study, const std::vector<std::pair<double, double>>& powerRanges)
{
    std::vector<StateReference> refs;
    const double nominal = study.hasProcess ? study.process.power_scale : 1.0;
    for (std::size_t s = 0; s < study.states.size(); ++s) {
        Study one = study;
        one.hasProcess = false; // the plant's channels play no part in the current's signature
        one.acquisition.duration_s = std::max(study.detection.reference_s, study.records.length_s * 3.0);
        one.records.period_s = one.records.length_s; // back-to-back reference records
        auto source = std::make_unique<SimulatorSource>(one, int(s), 1000u + unsigned(s));
        Pipeline pipeline(one, std::move(source), {});
        // At the run's power, or swept over the range the state is met at in a closed loop.
        const auto [lo, hi] = s < powerRanges.size() ? powerRanges[s] : std::make_pair(nominal, nominal);
        const double duration = one.acquisition.duration_s;
        while (!pipeline.finished()) {
            pipeline.setPower(lo + (hi - lo) * std::min(1.0, pipeline.time() / duration));
            pipeline.step(std::size_t(std::max(256.0, one.acquisition.sample_rate_hz * 0.05)));
        }
        std::vector<std::vector<double>> rows;
        for (const RecordOutcome& o : pipeline.outcomes())
            rows.push_back(detectionFeatures(o.features));
        StateReference r;
        r.name = study.states[s].name;
        r.alarm = study.states[s].alarm;
        const std::size_t dims = rows.empty() ? 0 : rows.front().size();
        r.mean.assign(dims, 0.0);
        r.spread.assign(dims, 0.0);
        for (const auto& row : rows)
            for (std::size_t i = 0; i < dims; ++i)
                r.mean[i] += row[i] / double(rows.size());
        for (const auto& row : rows)
            for (std::size_t i = 0; i < dims; ++i)
                r.spread[i] += (row[i] - r.mean[i]) * (row[i] - r.mean[i]) / double(std::max<std::size_t>(1, rows.size() - 1));
        // A floor on the spread: a feature that hardly varies within a state must not make
        // every small drift a different state (0.05 decades, or 5 % of the value).
        for (std::size_t i = 0; i < dims; ++i)
            r.spread[i] = std::max({std::sqrt(r.spread[i]), 0.05 * std::abs(r.mean[i]), 0.05});
        refs.push_back(std::move(r));
    }
    return refs;
}

} // namespace verstak::plasma
