// A dynamic thread pool over independent jobs, for the cluster searches: results go
// into per-job slots, so they do not depend on the thread count or the timing.
#pragma once

#include "common/progress.h"
#include "common/threads.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <string>
#include <vector>

namespace verstak::cluster {

/// Run job(i) for i in [0, count) on `threads` threads (the caller's thread is one of
/// them). Progress goes to `progress` mapped into [from, to]; cancellation stops the
/// workers, then Cancelled is thrown here. The first exception of a job is rethrown.
template <typename Job>
void parallelFor(std::size_t count, int threads, Progress& progress, double from, double to, const std::string& message,
                 Job job, std::size_t chunk = 16)
{
    std::atomic<std::size_t> next{0};
    std::atomic<std::size_t> finished{0};
    std::atomic<bool> stop{false};
    std::atomic<bool> cancelled{false}; // a progress callback said Cancelled
    std::exception_ptr failure;
    std::mutex failureMutex;
    auto worker = [&](bool reports) {
        while (!stop.load())
        {
            const std::size_t begin = next.fetch_add(chunk);
            if (begin >= count)
                break;
            const std::size_t endIndex = std::min(count, begin + chunk);
            try
            {
                for (std::size_t i = begin; i < endIndex; ++i)
                    job(i);
            }
            catch (...)
            {
                std::lock_guard lock(failureMutex);
                if (!failure)
                    failure = std::current_exception();
                stop.store(true);
            }
            const std::size_t done = finished.fetch_add(endIndex - begin) + (endIndex - begin);
            if (progress.cancelled())
                stop.store(true);
            else if (reports)
            {
                try
                {
                    progress.report(from + (to - from) * static_cast<double>(done) / static_cast<double>(count),
                                    message);
                }
                catch (const Cancelled&)
                {
                    cancelled.store(true);
                    stop.store(true);
                }
            }
        }
    };
    const auto needed = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(threads), (count + chunk - 1) / chunk));
    runOnThreads(std::max(1, needed), [&](int t) { worker(t == 0); }, [&] { stop.store(true); });
    progress.checkCancelled();
    if (cancelled.load())
        throw Cancelled();
    if (failure)
        std::rethrow_exception(failure);
}

/// A Progress for a job on a worker thread: it reports nothing (only the calling thread
/// may report) but throws Cancelled once `outer` is cancelled.
inline Progress cancellationOf(const Progress& outer)
{
    return Progress([&outer](double, const std::string&) { outer.checkCancelled(); });
}

} // namespace verstak::cluster
