#include "cli/interrupt.h"

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <mutex>
#include <system_error>
#include <thread>

#include <semaphore.h>
#include <unistd.h>

namespace cli::interrupt {

namespace {

std::atomic<verstak::Progress*> g_progress{nullptr};
std::atomic<bool> g_requested{false};
sem_t g_signalled;
std::mutex g_mutex; // guards g_partial and g_finished
std::string g_partial;
bool g_finished = false;

constexpr auto kGrace = std::chrono::milliseconds(500);

extern "C" void onSignal(int)
{
    // Async-signal-safe only: atomic stores and sem_post.
    g_requested.store(true);
    if (verstak::Progress* progress = g_progress.load())
        progress->cancel();
    sem_post(&g_signalled);
}

void watchdog()
{
    while (sem_wait(&g_signalled) != 0 && errno == EINTR)
    {
    }
    const auto deadline = std::chrono::steady_clock::now() + kGrace;
    while (std::chrono::steady_clock::now() < deadline)
    {
        {
            std::lock_guard lock(g_mutex);
            if (g_finished)
                return;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    std::lock_guard lock(g_mutex);
    if (g_finished)
        return;
    if (!g_partial.empty())
    {
        std::error_code ignored;
        std::filesystem::remove_all(g_partial, ignored);
    }
    static const char message[] = "\nverstak-cli: cancelled\n";
    [[maybe_unused]] const auto written = ::write(STDERR_FILENO, message, sizeof message - 1);
    ::_exit(kExitCode);
}

} // namespace

void install()
{
    sem_init(&g_signalled, 0, 0);
    try
    {
        std::thread(watchdog).detach();
    }
    catch (const std::system_error&)
    {
        // No thread to spare (ulimit): signals still cancel cooperatively.
    }
    struct sigaction action{};
    action.sa_handler = onSignal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
}

void watch(verstak::Progress* progress)
{
    g_progress.store(progress);
    if (progress && g_requested.load())
        progress->cancel();
}

bool requested()
{
    return g_requested.load();
}

void setPartialOutput(const std::string& path)
{
    std::lock_guard lock(g_mutex);
    g_partial = path;
}

void finish()
{
    g_progress.store(nullptr); // the job's Progress is about to go
    std::lock_guard lock(g_mutex);
    g_finished = true;
}

} // namespace cli::interrupt
