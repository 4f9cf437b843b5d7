// verstak-cli: run the core's domain commands without a main window.
//
//   verstak-cli <domain> <command> INPUT [--set key=value ...] [--out DIR] [--json]
//
// Writes DIR/result.json, a CSV per table, each figure as PNG and PDF (and SVG with
// --svg), 3D scenes as PNG when a display is available, and DIR/report.pdf. Progress
// goes to stderr; errors are one line on stderr with a non-zero exit status.
#pragma once

namespace cli {

enum ExitCode
{
    Ok = 0,
    BadUsage = 64,   ///< EX_USAGE: unknown domain/command/option
    BadInput = 65,   ///< EX_DATAERR: the study or input file is wrong
    RunFailed = 70,  ///< EX_SOFTWARE: a numerical method failed
    CannotWrite = 73,///< EX_CANTCREAT
    Cancelled = 130, ///< interrupted (Ctrl+C)
};

int main(int argc, char** argv);

} // namespace cli
