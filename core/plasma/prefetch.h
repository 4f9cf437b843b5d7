// Two threads for one acquisition: PrefetchSource runs another source (the simulator, a
// replay) on a producer thread of its own and hands its samples to the pipeline's thread in
// blocks through a bounded queue, so generating and analysing use a core each (the 10 MS/s
// of the benchmark). The inner source must not be steered while it runs (the supervisory
// loop, which sets the simulator's power as it goes, runs unthreaded); an error on the
// producer thread is rethrown by read().
#pragma once

#include "plasma/source.h"

#include <condition_variable>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace verstak::plasma {

class PrefetchSource : public AcquisitionSource
{
public:
    explicit PrefetchSource(std::unique_ptr<AcquisitionSource> inner, std::size_t blockSamples = 1 << 16, std::size_t queuedBlocks = 8);
    ~PrefetchSource() override; ///< stops and joins the producer
    PrefetchSource(const PrefetchSource&) = delete;
    PrefetchSource& operator=(const PrefetchSource&) = delete;

    const SignalInfo& info() const override { return info_; }
    /// Blocks until the producer has samples (or has finished).
    std::size_t read(std::int32_t* out, std::size_t max) override;
    bool finished() const override;
    std::uint64_t position() const override { return position_; }
    /// The inner source's schedule (fixed while it runs).
    std::string scriptedState(std::uint64_t index) const override { return inner_->scriptedState(index); }

private:
    void produce();

    std::unique_ptr<AcquisitionSource> inner_;
    SignalInfo info_;
    std::size_t blockSamples_, queuedBlocks_;
    std::uint64_t position_ = 0;
    std::vector<std::int32_t> current_; ///< the block being read
    std::size_t currentAt_ = 0;

    mutable std::mutex mutex_;
    std::condition_variable changed_;
    std::deque<std::vector<std::int32_t>> full_;
    std::vector<std::vector<std::int32_t>> spare_; ///< blocks handed back for reuse
    bool producerDone_ = false, stop_ = false;
    std::exception_ptr error_;
    std::thread producer_;
};

} // namespace verstak::plasma
