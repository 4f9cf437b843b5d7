// The gate every run's output passes before it is shown or written with success.
#pragma once

#include "common/output.h"

namespace verstak {

/// Throws std::runtime_error("the run produced an invalid value: <findInvalidOutput()>")
/// if the output holds a NaN, an infinity or text that is not UTF-8 (the CLI exits 70,
/// the GUI shows the run as failed).
void requireValidOutput(const RunOutput& output);

} // namespace verstak
