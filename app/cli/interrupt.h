// Ctrl+C and SIGTERM for verstak-cli: the first signal cancels the running job through
// its Progress (it unwinds with Cancelled at its next report), and the output being
// written stops before its next file. A phase that does not check in time (a long
// figure or report, a slow step) is ended by a watchdog 0.5 s later: it removes the
// partial output directory and exits with 130, so every phase stops within a second and
// nothing half-written is left under --out.
#pragma once

#include "common/progress.h"

#include <string>

namespace cli::interrupt {

inline constexpr int kExitCode = 130;

/// Install the SIGINT/SIGTERM handlers and start the watchdog thread.
void install();
/// The job that the next signal cancels (nullptr: none).
void watch(verstak::Progress* progress);
/// A signal has arrived.
bool requested();
/// The directory the watchdog removes before it exits ("" = none).
void setPartialOutput(const std::string& path);
/// The program is returning on its own: the watchdog must not act any more (it may
/// already be removing the partial output, then this waits and the process exits 130).
void finish();

} // namespace cli::interrupt
