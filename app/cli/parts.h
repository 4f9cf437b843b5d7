// Commands that split into parts (Command::runPart / mergeParts), run over the
// processes of an MPI job — or in one process with a checkpoint.
//
// Dynamic distribution: rank 0 deals out part indices on demand — each process asks for
// the next part when it has finished one, rank 0 answers between its own parts and at
// every progress report of them — so fast and slow processes (or parts) even out. Rank
// 0 merges the parts in part order, which gives exactly the result of one process
// whatever process ran which part. A command with Command::prepare has it run once on
// rank 0 first; its JSON reaches every part.
//
// Checkpoint (--checkpoint FILE): rank 0 appends every finished part to FILE as one JSON
// line (flushed and synced), after a header naming the command, the study, the options
// and the part count. A run started again with the same file and the same input skips
// the parts already there (a torn last line, from a kill mid-write, is ignored); a file
// of another run is refused. Ctrl+C or SIGTERM stops the parts under way; what is in the
// file survives.
#pragma once

#include "cli/mpi.h"

#include "common/domain.h"

#include <string>

namespace cli {

/// Every process calls it, also one that failed already (`code` ≠ Ok, with `message`):
/// all meet in the same exchanges. The return value is the exit code, the same on every
/// process; on rank 0 `output` holds the merged result when it is Ok, `message` the error
/// otherwise.
int runSplit(mpi::Session& session, const verstak::Command& command, verstak::CommandInput& input,
             verstak::Progress& progress, const std::string& checkpointPath, int code, verstak::RunOutput& output,
             std::string& message);

/// The exit code and the one-line message for the exception being handled; the message
/// names the input file if the error does not already (values in quotes clipped).
int exitCodeOfCurrentException(std::string& message, const std::string& input);

} // namespace cli
