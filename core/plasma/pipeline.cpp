#include "plasma/pipeline.h"

#include <algorithm>
#include <cmath>

namespace verstak::plasma {

std::uint64_t fnv1a(const std::int32_t* samples, std::size_t n, std::uint64_t hash)
{
    for (std::size_t i = 0; i < n; ++i) {
        hash ^= std::uint32_t(samples[i]);
        hash *= 0x100000001b3ull;
    }
    return hash;
}

Pipeline::Pipeline(const Study& study, std::unique_ptr<AcquisitionSource> source, std::vector<StateReference> references,
                   const std::string& recordingPath)
    : study_(study), source_(std::move(source)), info_(source_->info()),
      decimator_(info_.sample_rate_hz, std::min(info_.sample_rate_hz, 2.5 * study.analysis.high_hz), study.analysis.high_hz)
{
    const double fa = decimator_.outputRate();
    recordLength_ = std::size_t(std::llround(study.records.length_s * fa));
    analyzer_ = std::make_unique<RecordAnalyzer>(study.analysis, fa, recordLength_, study.acquisition.mains_hz);
    for (const StateReference& r : references)
        stateNames_.push_back(r.name);
    if (!references.empty())
        detector_ = std::make_unique<StateDetector>(std::move(references), study.detection);
    simulator_ = dynamic_cast<SimulatorSource*>(source_.get());
    if (simulator_ && study.hasProcess) {
        process_ = std::make_unique<ProcessModel>(study, study.acquisition.seed);
        weights_.assign(study.states.size(), 0.0);
    }
    if (simulator_)
        setPower(study.hasProcess ? study.process.power_scale : simulator_->powerScale());
    if (!recordingPath.empty()) {
        RecordingHeader header;
        header.signal = info_;
        header.studyJson = toJson(study).dump();
        header.stateNames = stateNames_;
        header.featureNames = featureNames(study.analysis.bands);
        writer_ = std::make_unique<RecordingWriter>(recordingPath, header);
    }
}

Pipeline::~Pipeline() = default;

void Pipeline::finish()
{
    if (writer_)
        writer_->close();
}

void Pipeline::setPower(double scale)
{
    power_ = scale;
    if (simulator_)
        simulator_->setPowerScale(scale);
}

std::uint64_t Pipeline::droppedSamples() const { return writer_ ? writer_->samplesDropped() : 0; }

std::size_t Pipeline::step(std::size_t maxSamples)
{
    block_.resize(maxSamples);
    const std::size_t n = source_->read(block_.data(), maxSamples);
    if (n == 0)
        return 0;
    const auto delivered = std::chrono::steady_clock::now();
    samples_ += n;
    checksum_ = fnv1a(block_.data(), n, checksum_);
    if (writer_)
        writer_->append(block_.data(), n);
    const double scale = info_.maPerCount();
    // The newest raw samples for the live signal view.
    const std::size_t keep = std::min(n, rawKeep_);
    if (recentRaw_.size() + keep > rawKeep_)
        recentRaw_.erase(recentRaw_.begin(), recentRaw_.begin() + std::ptrdiff_t(recentRaw_.size() + keep - rawKeep_));
    for (std::size_t i = n - keep; i < n; ++i)
        recentRaw_.push_back(double(block_[i]) * scale);
    if (process_) {
        simulator_->stateWeights(time() - 0.5 * double(n) / info_.sample_rate_hz, weights_);
        process_->advanceTo(time(), weights_, power_);
    }
    decimator_.process(block_.data(), n, scale, decimated_);
    analyseReadyRecords(delivered, time());
    return n;
}

void Pipeline::analyseReadyRecords(std::chrono::steady_clock::time_point delivered, double blockEnd_s)
{
    const double fa = decimator_.outputRate();
    for (;;) {
        const std::uint64_t start = std::uint64_t(std::llround(double(nextRecord_) * study_.records.period_s * fa));
        if (start + recordLength_ > decimatedBase_ + decimated_.size())
            break;
        const auto t0 = std::chrono::steady_clock::now();
        RecordOutcome o;
        const double* x = decimated_.data() + (start - decimatedBase_);
        const double start_s = double(start) / fa;
        o.features = analyzer_->analyse(x, recordLength_, start_s);
        if (detector_) {
            o.decision = detector_->classify(o.features);
            if (o.decision.changed) {
                StateEvent e{start_s, o.decision.from, o.decision.state,
                             o.decision.state >= 0 && detector_->references()[std::size_t(o.decision.state)].alarm};
                events_.push_back(e);
                if (writer_)
                    writer_->appendEvent(e.time_s, e.from, e.to);
            }
        }
        o.scripted = source_->scriptedState(std::uint64_t((start_s + 0.5 * study_.records.length_s) * info_.sample_rate_hz));
        lastRecord_.assign(x, x + recordLength_);
        const auto t1 = std::chrono::steady_clock::now();
        o.analysis_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
        // The record's last sample was in the block delivered at `delivered`, this long
        // before the block's end.
        const double before = std::max(0.0, blockEnd_s - o.features.end_s);
        o.latency_ms = std::chrono::duration<double, std::milli>(t1 - delivered).count() + 1e3 * before;
        if (writer_)
            writer_->appendRecord(o.features.start_s, o.features.end_s, o.decision.state, o.features.values());
        outcomes_.push_back(std::move(o));
        ++nextRecord_;
    }
    // Drop what no later record needs.
    const std::uint64_t next = std::uint64_t(std::llround(double(nextRecord_) * study_.records.period_s * fa));
    if (next > decimatedBase_) {
        const std::size_t drop = std::size_t(std::min<std::uint64_t>(next - decimatedBase_, decimated_.size()));
        decimated_.erase(decimated_.begin(), decimated_.begin() + std::ptrdiff_t(drop));
        decimatedBase_ += drop;
    }
}

} // namespace verstak::plasma
