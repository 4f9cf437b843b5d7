#include "plasma/PlasmaLiveRun.h"

#include "Historian.h"

#include <QMutexLocker>

#include <algorithm>
#include <cmath>

using namespace verstak::plasma;

namespace {
constexpr double kBlockSeconds = 0.01;      // one advance() = 10 ms of samples
constexpr std::size_t kMaxQueuedRows = 4000; // the GUI stopped taking: keep memory bounded
constexpr std::size_t kRawShown = 2000;
constexpr int kSpectrogramBins = 256;
} // namespace

PlasmaLiveRun::PlasmaLiveRun(Study study, SourceKind kind, const QString& replayPath, std::shared_ptr<PushSource> capture,
                             const QString& recordingPath, verstak::Historian* historian, double timeOffset_s)
    : verstak::LiveWorker(kBlockSeconds), study_(std::move(study)), kind_(kind), replayPath_(replayPath), capture_(std::move(capture)),
      recordingPath_(recordingPath), historian_(historian), timeOffset_(timeOffset_s), buffer_(kMaxQueuedRows)
{
}

PlasmaLiveRun::~PlasmaLiveRun() = default;

QStringList PlasmaLiveRun::archiveTags(const Study& study)
{
    QStringList tags = {QStringLiteral("PL-I"), QStringLiteral("PL-RMS"), QStringLiteral("PL-STATE"), QStringLiteral("PL-CENTROID"),
                        QStringLiteral("PL-LATENCY")};
    for (std::size_t b = 0; b < study.analysis.bands.size(); ++b)
        tags << QStringLiteral("PL-BAND%1").arg(b + 1);
    return tags;
}

std::vector<std::string> PlasmaLiveRun::stateNames() const
{
    QMutexLocker lock(&infoMutex_);
    return stateNames_;
}

std::vector<bool> PlasmaLiveRun::alarmStates() const
{
    QMutexLocker lock(&infoMutex_);
    return alarms_;
}

std::vector<double> PlasmaLiveRun::spectrogramBins() const
{
    QMutexLocker lock(&infoMutex_);
    return bins_;
}

void PlasmaLiveRun::setArchiveIds(const QVector<int>& ids) { archiveIds_ = ids; }

void PlasmaLiveRun::open()
{
    std::unique_ptr<AcquisitionSource> source;
    switch (kind_) {
    case SourceKind::Simulator: source = std::make_unique<SimulatorSource>(study_); break;
    case SourceKind::Replay: source = std::make_unique<ReplaySource>(replayPath_.toStdString()); break;
    case SourceKind::Capture: {
        // The device's queue is shared with the capture object on the GUI thread.
        struct Shared : AcquisitionSource
        {
            std::shared_ptr<PushSource> queue;
            const SignalInfo& info() const override { return queue->info(); }
            std::size_t read(std::int32_t* out, std::size_t max) override { return queue->read(out, max); }
            bool finished() const override { return queue->finished(); }
            std::uint64_t position() const override { return queue->position(); }
        };
        auto shared = std::make_unique<Shared>();
        shared->queue = capture_;
        source = std::move(shared);
        break;
    }
    }
    Study study = study_;
    study.acquisition.sample_rate_hz = source->info().sample_rate_hz;
    std::vector<StateReference> refs;
    if (!study.states.empty())
        refs = learnReferences(study);
    {
        QMutexLocker lock(&infoMutex_);
        for (const StateReference& r : refs) {
            stateNames_.push_back(r.name);
            alarms_.push_back(r.alarm);
        }
    }
    pipeline_ = std::make_unique<Pipeline>(study, std::move(source), std::move(refs), recordingPath_.toStdString());
    blockSamples_ = std::size_t(std::max(64.0, std::round(pipeline_->info().sample_rate_hz * kBlockSeconds)));
    // Spectrogram rows on a fixed log-spaced grid over the analysis band.
    {
        QMutexLocker lock(&infoMutex_);
        const double lo = std::max(1.0, study.analysis.low_hz);
        const double hi = std::min(study.analysis.high_hz, 0.5 * pipeline_->analysisRate());
        for (int i = 0; i < kSpectrogramBins; ++i)
            bins_.push_back(lo * std::pow(hi / lo, double(i) / (kSpectrogramBins - 1)));
    }
    publish({});
}

double PlasmaLiveRun::time() const { return pipeline_->time(); }

void PlasmaLiveRun::pausedChanged(bool paused)
{
    buffer_.modify([paused](PlasmaFrame& frame) {
        frame.paused = paused;
        frame.achievedSpeed = 0.0;
    });
}

void PlasmaLiveRun::close()
{
    if (pipeline_)
        pipeline_->finish();
}

bool PlasmaLiveRun::advance()
{
    const std::size_t n = pipeline_->step(blockSamples_);
    if (n == 0) {
        if (pipeline_->finished()) {
            pipeline_->finish();
            publish({});
            setPaused(true);
        }
        return false;
    }
    if (auto* writer = pipeline_->writer(); writer && !writer->error().empty())
        throw std::runtime_error(writer->error());
    std::vector<PlasmaRecordRow> rows;
    const auto& outcomes = pipeline_->outcomes();
    const auto& events = pipeline_->events();
    for (; published_ < outcomes.size(); ++published_) {
        PlasmaRecordRow row;
        row.outcome = outcomes[published_];
        maxLatency_ = std::max(maxLatency_, row.outcome.latency_ms);
        if (published_ + 1 == outcomes.size()) {
            // The spectrum of this record, resampled onto the spectrogram's grid.
            const WelchSpectrum::Result& s = pipeline_->lastSpectrum();
            const double df = s.frequency_hz.size() > 1 ? s.frequency_hz[1] : 1.0;
            for (double f : bins_) {
                const std::size_t k = std::min(s.amplitude.size() - 1, std::size_t(std::llround(f / df)));
                row.spectrum_db.push_back(float(20.0 * std::log10(std::max(s.amplitude[k], 1e-9))));
            }
        }
        while (eventsSeen_ < events.size() && events[eventsSeen_].time_s <= row.outcome.features.start_s + 1e-9) {
            row.event = true;
            row.from = events[eventsSeen_].from;
            row.alarm = events[eventsSeen_].alarm;
            ++eventsSeen_;
        }
        if (historian_ && !archiveIds_.isEmpty()) {
            const RecordFeatures& f = row.outcome.features;
            QVector<double> values = {f.mean_ma, f.rms_ma, double(row.outcome.decision.state), f.centroid_hz, row.outcome.latency_ms};
            for (double p : f.bandPower_ma2)
                values.append(p);
            if (values.size() == archiveIds_.size())
                historian_->appendSamples(timeOffset_ + f.end_s, archiveIds_, values);
            if (row.event) {
                verstak::HistorianViolation v;
                v.tag = QStringLiteral("PL-STATE");
                v.side = QStringLiteral("state");
                v.start_s = timeOffset_ + f.start_s;
                v.end_s = std::nan("");
                v.peak = row.outcome.decision.state;
                v.limit = row.from;
                historian_->recordViolation(v);
            }
        }
        rows.push_back(std::move(row));
    }
    publish(std::move(rows));
    return true;
}

void PlasmaLiveRun::publish(std::vector<PlasmaRecordRow> rows)
{
    PlasmaFrame frame;
    frame.time_s = pipeline_->time();
    frame.samples = pipeline_->samples();
    frame.dropped = pipeline_->droppedSamples() + (capture_ ? capture_->dropped() : 0);
    frame.recorded = pipeline_->writer() ? pipeline_->writer()->samplesWritten() : 0;
    frame.checksum = pipeline_->checksum();
    const std::vector<double>& raw = pipeline_->recentRaw();
    const std::size_t shown = std::min(raw.size(), kRawShown);
    frame.raw_ma.assign(raw.end() - std::ptrdiff_t(shown), raw.end());
    frame.rawRate = pipeline_->info().sample_rate_hz;
    double sum = 0;
    for (double v : frame.raw_ma)
        sum += v;
    frame.current_ma = shown ? sum / double(shown) : 0.0;
    const auto& outcomes = pipeline_->outcomes();
    if (!outcomes.empty()) {
        const WelchSpectrum::Result& s = pipeline_->lastSpectrum();
        for (std::size_t k = 0; k < s.frequency_hz.size(); ++k)
            if (s.frequency_hz[k] >= study_.analysis.low_hz && s.frequency_hz[k] <= study_.analysis.high_hz) {
                frame.frequency_hz.push_back(s.frequency_hz[k]);
                frame.amplitude_ma.push_back(std::max(s.amplitude[k], 1e-9));
            }
        frame.state = outcomes.back().decision.state;
        frame.bandPower_ma2 = outcomes.back().features.bandPower_ma2;
        frame.latency_ms = outcomes.back().latency_ms;
        frame.analysis_ms = outcomes.back().analysis_ms;
    }
    if (const ProcessModel* plant = pipeline_->process()) {
        if (!plant->temperature().temperature_c.empty())
            frame.temperature_c = plant->temperature().temperature_c.back();
        if (!plant->diameters().max_mm.empty())
            frame.cloud_mm = plant->diameters().max_mm.back();
    }
    frame.maxLatency_ms = maxLatency_;
    frame.records = int(outcomes.size());
    frame.achievedSpeed = achievedSpeed();
    frame.paused = isPaused();
    frame.finished = pipeline_->finished();
    buffer_.publish(std::move(frame), std::move(rows));
}
