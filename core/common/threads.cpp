#include "common/threads.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

namespace verstak {

int resolveThreadCount(int requested)
{
    int threads = requested > 0 ? requested : static_cast<int>(std::thread::hardware_concurrency());
    return std::clamp(threads, 1, kMaxThreads);
}

void runOnThreads(int count, const std::function<void(int)>& work, const std::function<void()>& stop)
{
    count = std::max(1, count);
    std::vector<std::thread> pool;
    pool.reserve(static_cast<std::size_t>(count - 1));
    auto joinAll = [&] {
        for (auto& thread : pool)
            thread.join();
    };
    for (int t = 1; t < count; ++t)
    {
        try
        {
            pool.emplace_back(work, t);
        }
        catch (const std::system_error& e)
        {
            if (stop)
                stop();
            joinAll();
            throw std::runtime_error("cannot start worker thread " + std::to_string(t + 1) + " of " +
                                     std::to_string(count) + " (" + e.what() + "); run with fewer threads");
        }
    }
    try
    {
        work(0);
    }
    catch (...)
    {
        if (stop)
            stop();
        joinAll();
        throw;
    }
    joinAll();
}

} // namespace verstak
