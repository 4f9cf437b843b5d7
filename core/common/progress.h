// Progress and cancellation shared by every long core job.
// The GUI polls fraction()/message() from a timer; the CLI installs a callback that
// prints to stderr. A job calls report() at convenient points; report() throws
// Cancelled once cancel() was requested, so cancellation unwinds the job cleanly.
#pragma once

#include <atomic>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <string>

namespace verstak {

struct Cancelled : std::runtime_error
{
    Cancelled() : std::runtime_error("cancelled by the user") {}
};

class Progress
{
public:
    using Callback = std::function<void(double fraction, const std::string& message)>;

    Progress() = default;
    explicit Progress(Callback callback) : callback_(std::move(callback)) {}

    /// Record progress in [0, 1]; throws Cancelled if cancel() was requested.
    void report(double fraction, const std::string& message = {});
    /// Throws Cancelled if cancel() was requested (for tight loops without a new fraction).
    void checkCancelled() const;

    void cancel() { cancelled_.store(true); }
    bool cancelled() const { return cancelled_.load(); }
    double fraction() const { return fraction_.load(); }
    std::string message() const;

private:
    std::atomic<bool> cancelled_{false};
    std::atomic<double> fraction_{0.0};
    mutable std::mutex mutex_;
    std::string message_;
    Callback callback_;
};

} // namespace verstak
