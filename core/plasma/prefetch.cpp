#include "plasma/prefetch.h"

#include <algorithm>
#include <chrono>
#include <cstring>

namespace verstak::plasma {

PrefetchSource::PrefetchSource(std::unique_ptr<AcquisitionSource> inner, std::size_t blockSamples, std::size_t queuedBlocks)
    : inner_(std::move(inner)), info_(inner_->info()), blockSamples_(std::max<std::size_t>(blockSamples, 1024)),
      queuedBlocks_(std::max<std::size_t>(queuedBlocks, 2))
{
    producer_ = std::thread([this] { produce(); });
}

PrefetchSource::~PrefetchSource()
{
    {
        const std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
    }
    changed_.notify_all();
    producer_.join();
}

void PrefetchSource::produce()
{
    for (;;) {
        std::vector<std::int32_t> block;
        {
            std::unique_lock<std::mutex> lock(mutex_);
            changed_.wait(lock, [this] { return stop_ || full_.size() < queuedBlocks_; });
            if (stop_)
                return;
            if (!spare_.empty()) {
                block = std::move(spare_.back());
                spare_.pop_back();
            }
        }
        block.resize(blockSamples_);
        std::size_t n = 0;
        std::exception_ptr error;
        bool done = false;
        try {
            while (n < block.size() && !inner_->finished()) {
                const std::size_t got = inner_->read(block.data() + n, block.size() - n);
                if (got == 0)
                    break; // a device with nothing yet: hand over what there is
                n += got;
            }
            done = inner_->finished();
        } catch (...) {
            // What was read before the error is handed over first, then the error.
            error = std::current_exception();
            done = true;
        }
        block.resize(n);
        {
            const std::lock_guard<std::mutex> lock(mutex_);
            if (n > 0)
                full_.push_back(std::move(block));
            error_ = error;
            producerDone_ = done;
        }
        changed_.notify_all();
        if (done)
            return;
        if (n == 0) // a device with nothing yet: ask again shortly, not in a busy loop
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
}

std::size_t PrefetchSource::read(std::int32_t* out, std::size_t max)
{
    std::size_t delivered = 0;
    while (delivered < max) {
        if (currentAt_ == current_.size()) {
            std::unique_lock<std::mutex> lock(mutex_);
            if (!current_.empty())
                spare_.push_back(std::move(current_));
            current_.clear();
            currentAt_ = 0;
            if (delivered > 0 && full_.empty())
                break; // do not wait with samples in hand
            changed_.wait(lock, [this] { return !full_.empty() || producerDone_; });
            if (full_.empty()) {
                if (error_)
                    std::rethrow_exception(error_);
                break;
            }
            current_ = std::move(full_.front());
            full_.pop_front();
            lock.unlock();
            changed_.notify_all();
        }
        const std::size_t n = std::min(max - delivered, current_.size() - currentAt_);
        std::memcpy(out + delivered, current_.data() + currentAt_, n * sizeof(std::int32_t));
        currentAt_ += n;
        delivered += n;
    }
    position_ += delivered;
    return delivered;
}

bool PrefetchSource::finished() const
{
    if (currentAt_ < current_.size())
        return false;
    const std::lock_guard<std::mutex> lock(mutex_);
    return producerDone_ && full_.empty();
}

} // namespace verstak::plasma
