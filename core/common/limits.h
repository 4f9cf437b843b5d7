// Work limits: every run estimates its work from the study before it starts (memory,
// integration steps, simulations) and refuses an estimate beyond a limit, naming the
// field that drives it, instead of running for hours or until memory runs out. The user
// lifts the limit deliberately: CommandInput::allowLarge (CLI --allow-large, GUI Run ›
// Allow large runs).
//
//   checkWork(double(ports) * ports * 8, kMemoryLimitBytes, "clusters[0].ports", "bytes of memory", in.allowLarge);
#pragma once

#include <string>

namespace verstak {

/// Memory one run may plan to use without --allow-large.
inline constexpr double kMemoryLimitBytes = 2.0 * 1024 * 1024 * 1024;
/// Elementary steps (integration steps, simulated events, trials) without --allow-large:
/// about a minute on one core for the cheap ones.
inline constexpr double kStepLimit = 1e9;

/// Throws InputError(field, "... needs about <estimate> <what>, more than the limit
/// <limit> ...") if estimate > limit and !allowLarge. An estimate that is not finite is
/// refused even with allowLarge (it means a value the range checks should have caught).
/// `what` is the unit of the estimate: "bytes of memory" is printed as MiB/GiB.
void checkWork(double estimate, double limit, const std::string& field, const std::string& what, bool allowLarge);

/// The sentence every refusal ends with: how to lift the limit.
std::string howToAllowLarge();

} // namespace verstak
