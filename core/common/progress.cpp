#include "common/progress.h"

#include <algorithm>

namespace verstak {

void Progress::report(double fraction, const std::string& message)
{
    checkCancelled();
    fraction = std::clamp(fraction, 0.0, 1.0);
    fraction_.store(fraction);
    {
        std::lock_guard lock(mutex_);
        if (!message.empty())
            message_ = message;
    }
    if (callback_)
        callback_(fraction, message);
}

void Progress::checkCancelled() const
{
    if (cancelled_.load())
        throw Cancelled();
}

std::string Progress::message() const
{
    std::lock_guard lock(mutex_);
    return message_;
}

} // namespace verstak
