// The domain registry: one entry per workbench domain, shared by the CLI, the GUI and
// the tests, so that "verstak-cli <domain> <command>" and the tab run the same code.
#pragma once

#include "common/output.h"
#include "common/progress.h"

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace verstak {

/// Input of one command: the file the user named, its parsed JSON (for studies), and
/// command-specific options ("--power 21.19" → options["power"] = "21.19").
struct CommandInput
{
    std::string path;
    Json study;                                  ///< null unless the file is a JSON study
    std::map<std::string, std::string> options;
    /// Split commands: what Command::prepare returned (null without a prepare step).
    Json prepared = nullptr;
    /// Run even if the work estimate exceeds its limit (CLI --allow-large); see common/limits.h.
    bool allowLarge = false;
};

struct Command
{
    std::string name;                            ///< "run", "analyze", "search-layout"
    std::string usage;                           ///< argument synopsis for --help
    std::string summary;
    bool inputIsStudy = true;                    ///< parse the input as a JSON study (and apply --set)
    std::vector<std::string> options;            ///< extra "--name value" options it accepts
    std::function<RunOutput(const CommandInput&, Progress&)> run;
    /// Optional, for work that splits into independent parts (e.g. one per MPI process):
    /// runPart does part `part` of `parts` and returns it as JSON; mergeParts turns the
    /// JSON of all parts, in part order, into exactly the output run() gives.
    std::function<Json(const CommandInput&, int part, int parts, Progress&)> runPart;
    std::function<RunOutput(const CommandInput&, const std::vector<Json>& parts)> mergeParts;
    /// Optional, with runPart: how many parts the work splits into, the same for any
    /// number of processes (the CLI deals them out on demand and merges them in part
    /// order). Without it there is one part per process.
    std::function<int(const CommandInput&)> partCount;
    /// Optional, with partCount: work done once before the parts (e.g. an incumbent every
    /// part starts from); its JSON reaches runPart and mergeParts as CommandInput::prepared.
    std::function<Json(const CommandInput&, Progress&)> prepare;
};

struct Domain
{
    std::string id;                              ///< "sdre"
    std::string title;                           ///< "SDRE — optimal and suboptimal control"
    std::vector<Command> commands;
    /// Check a study of this domain without running it (throws InputError naming the
    /// field). The GUI validates every edit with it.
    std::function<void(const Json& study, const std::string& source)> validate;
};

/// All domains compiled into this program, in tab order.
const std::vector<Domain>& domains();
const Domain* findDomain(const std::string& id);
const Command* findCommand(const Domain& domain, const std::string& name);

} // namespace verstak
