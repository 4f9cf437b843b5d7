// Lossless HDF5 recordings of the Plasma channel (libhdf5 1.10, SWMR).
//
// Layout (format "verstak-plasma-recording", version 1):
//   /signal    int16 (ADC ≤ 16 bits) or int32 counts, 1-D, chunked, unlimited
//              attrs sample_rate_hz, adc_bits, volts_per_count, shunt_ohm, ma_per_count,
//                    unit = "count", source
//   /records   float64 [n × (3 + features)]: start_s, end_s, state index, then the
//              features named by the root attribute feature_names (JSON array)
//   /events    float64 [n × 3]: time_s, from state index (−1 = none), to state index
//   root attrs format, version, created_utc, study (the study JSON), state_names (JSON array),
//              chunk_samples
// Current in mA = counts × ma_per_count.
//
// Crash safety: the file is written in SWMR mode (latest format, every object created
// before H5Fstart_swmr_write). A writer thread writes whole chunks and flushes each
// dataset after it, so a crash or kill -9 leaves a file that opens (SWMR read, or after
// `h5clear -s`) with every chunk written before the one in flight. The writer queue is
// bounded; samples that do not fit are dropped and counted (never silently).
#pragma once

#include "plasma/source.h"

#include <array>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace verstak::plasma {

struct RecordingHeader
{
    SignalInfo signal;
    std::string studyJson;                 ///< the study the run came from ("" = none)
    std::vector<std::string> stateNames;
    std::vector<std::string> featureNames;
    std::size_t chunkSamples = 0;          ///< 0 = about 0.1 s of samples (4096…1 Mi)
};

class RecordingWriter
{
public:
    /// Create `path` (replacing it) and start the writer thread; throws with the reason.
    RecordingWriter(const std::string& path, RecordingHeader header, std::size_t maxQueuedSamples = 0);
    ~RecordingWriter(); ///< close()

    /// Queue samples (copied). False if the queue was full and they were dropped.
    bool append(const std::int32_t* samples, std::size_t n);
    /// Queue one row of /records: start_s, end_s, state, features (featureNames order).
    void appendRecord(double start_s, double end_s, int state, const std::vector<double>& features);
    void appendEvent(double time_s, int from, int to);
    /// Write what is queued (the last partial chunk too), close the file, join the thread.
    void close();

    std::uint64_t samplesWritten() const { return written_.load(); } ///< flushed to the file
    std::uint64_t samplesDropped() const { return dropped_.load(); }
    std::size_t chunkSamples() const { return chunk_; }
    /// The first write error ("" if none); writing stops after it.
    std::string error() const;
    const std::string& path() const { return path_; }

private:
    struct Impl;
    void run();

    std::string path_;
    RecordingHeader header_;
    std::size_t chunk_;
    std::size_t maxQueued_;
    Impl* impl_;
    std::thread thread_;
    mutable std::mutex mutex_;
    std::condition_variable wake_;
    std::condition_variable drained_;
    std::deque<std::vector<std::int32_t>> samples_; ///< guarded
    std::size_t queuedSamples_ = 0;                 ///< guarded
    std::vector<std::vector<double>> records_;      ///< guarded
    std::vector<std::array<double, 3>> events_;     ///< guarded
    bool closing_ = false;                          ///< guarded
    std::string error_;                             ///< guarded
    std::atomic<std::uint64_t> written_{0};
    std::atomic<std::uint64_t> dropped_{0};
    bool closed_ = false;
};

/// A recording opened for reading (also one still being written, or left by a crash).
class Recording
{
public:
    /// Throws InputError naming the file (and the object/attribute) if it is not a valid
    /// recording: not HDF5, truncated, wrong format, wrong dtype, missing attributes.
    explicit Recording(const std::string& path);
    ~Recording();
    Recording(const Recording&) = delete;
    Recording& operator=(const Recording&) = delete;

    const RecordingHeader& header() const { return header_; }
    const std::string& path() const { return path_; }
    std::uint64_t samples() const { return samples_; }
    double duration_s() const { return double(samples_) / header_.signal.sample_rate_hz; }
    /// Read `n` counts from `offset` (clipped to the end); returns how many.
    std::size_t read(std::uint64_t offset, std::size_t n, std::int32_t* out) const;
    /// /records rows and /events rows as stored.
    std::vector<std::vector<double>> records() const;
    std::vector<std::array<double, 3>> events() const;

private:
    std::string path_;
    RecordingHeader header_;
    std::uint64_t samples_ = 0;
    long long file_ = -1;
    long long signal_ = -1;
    int dtypeBytes_ = 2;
};

/// Replays a recording as an acquisition source (the pipeline paces it, or not).
class ReplaySource : public AcquisitionSource
{
public:
    explicit ReplaySource(const std::string& path);
    const SignalInfo& info() const override { return info_; }
    std::size_t read(std::int32_t* out, std::size_t max) override;
    bool finished() const override { return position_ >= recording_.samples(); }
    std::uint64_t position() const override { return position_; }
    const Recording& recording() const { return recording_; }

private:
    Recording recording_;
    SignalInfo info_;
    std::uint64_t position_ = 0;
};

} // namespace verstak::plasma
