// Worker threads for the parallel parts of a run (Monte Carlo, order and layout
// searches, heat maps), with the two ways thread creation goes wrong handled: a
// requested count beyond kMaxThreads is refused by the study/option range checks, and a
// thread the system cannot create fails the run with a message instead of aborting
// (a std::thread left joinable while an exception unwinds calls std::terminate).
#pragma once

#include <functional>

namespace verstak {

/// Most threads a study or --threads may ask for.
inline constexpr int kMaxThreads = 256;

/// `requested` if positive, else the number of hardware threads; at most kMaxThreads.
int resolveThreadCount(int requested);

/// Run work(t) for t = 1..count−1 on new threads and work(0) on the caller's thread,
/// then join them all. If a thread cannot be created, stop() is called (it should make
/// the running workers return soon), the started ones are joined and a std::runtime_error
/// says so. work must not throw (collect failures inside it); if work(0) throws
/// anyway, stop() is called and the others are joined before it propagates.
void runOnThreads(int count, const std::function<void(int)>& work, const std::function<void()>& stop = {});

} // namespace verstak
