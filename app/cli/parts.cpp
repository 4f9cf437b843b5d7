#include "cli/parts.h"

#include "cli/cli.h"

#include "common/error.h"
#include "common/text.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace cli {

namespace {

constexpr int kRequestTag = 7311; ///< worker → 0: a finished part (or part −1: the first request)
constexpr int kAssignTag = 7312;  ///< 0 → worker: the next part, −1 = no more

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start)
{
    return std::chrono::duration<double>(Clock::now() - start).count();
}

/// The outcome of one part on some process, as it travels to rank 0.
struct Outcome
{
    int part = -1;
    int code = Ok;
    std::string message;
    verstak::Json result;
    double seconds = 0.0;
};

verstak::Json outcomeJson(const Outcome& o)
{
    return {{"part", o.part}, {"code", o.code}, {"message", o.message}, {"result", o.result}, {"seconds", o.seconds}};
}

Outcome outcomeFrom(const std::string& text)
{
    const verstak::Json j = verstak::Json::parse(text);
    return {j.at("part").get<int>(), j.at("code").get<int>(), j.at("message").get<std::string>(), j.at("result"),
            j.at("seconds").get<double>()};
}

/// The checkpoint file of a split run (rank 0 only).
class Checkpoint
{
public:
    Checkpoint(const std::string& path, verstak::Json header) : path_(path), header_(std::move(header)) {}

    /// Read the parts already done; refuses a file of another run. Returns the prepared
    /// JSON stored with them (null if none).
    verstak::Json load(std::vector<std::optional<verstak::Json>>& results)
    {
        struct stat info{};
        if (path_.empty() || stat(path_.c_str(), &info) != 0 || info.st_size == 0)
            return nullptr;
        if (!S_ISREG(info.st_mode))
            throw verstak::InputError(path_, "the checkpoint is not a regular file");
        std::ifstream in(path_, std::ios::binary);
        std::string line;
        if (!std::getline(in, line))
            return nullptr;
        verstak::Json header;
        try
        {
            header = verstak::Json::parse(line);
        }
        catch (const std::exception&)
        {
            throw verstak::InputError(path_, "line 1: not a Verstak checkpoint");
        }
        verstak::Json prepared = header.contains("prepared") ? header["prepared"] : verstak::Json();
        verstak::Json comparable = header;
        comparable.erase("prepared");
        if (comparable != header_)
            throw verstak::InputError(path_, "the checkpoint belongs to another run (its command, study, options or "
                                             "part count differ); remove it or name another file");
        hasHeader_ = true;
        for (int number = 2; std::getline(in, line); ++number)
        {
            verstak::Json entry;
            try
            {
                entry = verstak::Json::parse(line);
            }
            catch (const std::exception&)
            {
                if (in.peek() == std::char_traits<char>::eof())
                    break; // torn by a kill mid-write: that part runs again
                throw verstak::InputError(path_, "line " + std::to_string(number) + ": not a JSON part record");
            }
            const int part = entry.value("part", -1);
            if (part < 0 || part >= static_cast<int>(results.size()) || !entry.contains("result"))
                throw verstak::InputError(path_, "line " + std::to_string(number) + ": no part " + std::to_string(part));
            results[static_cast<std::size_t>(part)] = entry["result"];
        }
        return prepared;
    }

    void start(const verstak::Json& prepared)
    {
        if (path_.empty() || hasHeader_)
            return;
        verstak::Json header = header_;
        if (!prepared.is_null())
            header["prepared"] = prepared;
        append(header.dump(-1, ' ', false, verstak::Json::error_handler_t::replace));
        hasHeader_ = true;
    }

    void add(int part, const verstak::Json& result)
    {
        if (!path_.empty())
            append(verstak::Json{{"part", part}, {"result", result}}.dump(-1, ' ', false, verstak::Json::error_handler_t::replace));
    }

private:
    void append(const std::string& line)
    {
        std::FILE* file = std::fopen(path_.c_str(), "ab");
        if (!file)
            throw verstak::InputError(path_, "cannot write the checkpoint");
        const std::string text = line + "\n";
        const bool written = std::fwrite(text.data(), 1, text.size(), file) == text.size() && std::fflush(file) == 0 &&
                             fsync(fileno(file)) == 0;
        std::fclose(file);
        if (!written)
            throw verstak::InputError(path_, "cannot write the checkpoint");
    }

    std::string path_;
    verstak::Json header_;
    bool hasHeader_ = false;
};

} // namespace

namespace {

/// `message` naming the input file, unless it already does (errors raised in a run
/// often name only the field).
std::string namingInput(const std::string& message, const std::string& input)
{
    const std::string name = verstak::toValidUtf8(input);
    const std::string clipped = verstak::clipQuotedValues(message);
    if (clipped.find(name) != std::string::npos)
        return clipped;
    return name + ": " + clipped;
}

} // namespace

int exitCodeOfCurrentException(std::string& message, const std::string& input)
{
    try
    {
        throw;
    }
    catch (const verstak::InputError& e)
    {
        message = "error: " + namingInput(e.what(), input);
        return BadInput;
    }
    catch (const verstak::Cancelled&)
    {
        message = "cancelled";
        return Cancelled;
    }
    catch (const std::exception& e)
    {
        message = "error: " + namingInput(e.what(), input);
        return RunFailed;
    }
}

int runSplit(mpi::Session& session, const verstak::Command& command, verstak::CommandInput& input,
             verstak::Progress& progress, const std::string& checkpointPath, int code, verstak::RunOutput& output,
             std::string& message)
{
    const bool root = session.rank() == 0;
    const auto started = Clock::now();
    auto attempt = [&](const auto& step) {
        if (code != Ok)
            return false;
        try
        {
            step();
            return true;
        }
        catch (...)
        {
            code = exitCodeOfCurrentException(message, input.path);
        }
        return false;
    };

    // Part count, checkpoint and the prepared JSON: decided on rank 0, sent to all.
    int parts = session.size();
    attempt([&] {
        if (command.partCount)
            parts = command.partCount(input);
    });
    std::vector<std::optional<verstak::Json>> results(static_cast<std::size_t>(std::max(parts, 0)));
    verstak::Json options = verstak::Json::object();
    for (const auto& [name, value] : input.options)
        if (name != "threads") // how a process uses its cores does not change the result
            options[name] = value;
    Checkpoint checkpoint(checkpointPath, {{"verstak_checkpoint", 1},
                                           {"command", command.name},
                                           {"input", input.study.is_null() ? verstak::Json(input.path) : input.study},
                                           {"options", options},
                                           {"parts", parts}});
    if (root)
    {
        attempt([&] {
            input.prepared = checkpoint.load(results);
            if (input.prepared.is_null() && command.prepare)
                input.prepared = command.prepare(input, progress);
            checkpoint.start(input.prepared);
        });
        if (code != Ok)
            session.sendCancel();
    }
    const verstak::Json shared = {{"code", code}, {"message", message}, {"prepared", root ? input.prepared : nullptr}};
    const verstak::Json received = verstak::Json::parse(session.broadcast(shared.dump(-1, ' ', false, verstak::Json::error_handler_t::replace)));
    // Dealing starts when rank 0 is ready; a process that failed before says so in its
    // first request, which stops the dealing.
    const bool dealing = received["code"].get<int>() == Ok;
    if (!root && code == Ok)
    {
        code = received["code"].get<int>();
        message = received["message"].get<std::string>();
        input.prepared = received["prepared"];
    }

    int done = 0, mine = 0;
    double busy = 0.0;
    for (const auto& r : results)
        done += r.has_value();
    int failedPart = parts; // the first failure in part order decides the message
    auto record = [&](const Outcome& o) {
        if (o.code == Ok)
        {
            results[static_cast<std::size_t>(o.part)] = o.result;
            ++done;
            checkpoint.add(o.part, o.result);
        }
        else if (o.code == Cancelled)
        {
            if (code == Ok)
                code = Cancelled, message = o.message;
        }
        else if (code == Ok || code == Cancelled || o.part < failedPart)
        {
            code = o.code;
            message = o.message;
            failedPart = o.part;
        }
    };
    int next = 0;
    auto takeNext = [&] {
        while (next < parts && results[static_cast<std::size_t>(next)])
            ++next;
        return code == Ok && next < parts ? next++ : -1;
    };
    int stopped = 1; // processes told that no part is left (rank 0 counts itself)
    auto serve = [&](bool wait) {
        for (int from; stopped < session.size() && (from = session.probe(kRequestTag, wait)) >= 0;)
        {
            Outcome o = outcomeFrom(session.receiveText(from, kRequestTag));
            if (o.part < 0 && o.code != Ok)
                o.part = parts; // failed before any part
            if (o.part >= 0)
                record(o);
            const int part = takeNext();
            session.send(from, kAssignTag, part);
            stopped += part < 0;
            if (code != Ok)
                session.sendCancel();
            if (wait)
                break;
        }
    };
    auto runPart = [&](int part) {
        Outcome o;
        o.part = part;
        const auto start = Clock::now();
        verstak::Progress partProgress([&](double fraction, const std::string& text) {
            if (root)
            {
                serve(false);
                if (code != Ok && code != Cancelled)
                    throw verstak::Cancelled(); // another part failed: stop this one
            }
            progress.report((done + fraction) / std::max(1, parts), text);
        });
        try
        {
            o.result = command.runPart(input, part, parts, partProgress);
        }
        catch (...)
        {
            o.code = exitCodeOfCurrentException(o.message, input.path);
        }
        o.seconds = secondsSince(start);
        busy += o.seconds;
        ++mine;
        if (o.code != Ok)
            session.sendCancel();
        return o;
    };

    if (dealing && root)
    {
        for (int part; (part = takeNext()) >= 0;)
        {
            const Outcome o = runPart(part);
            try
            {
                record(o);
            }
            catch (...)
            {
                code = exitCodeOfCurrentException(message, input.path); // the checkpoint cannot be written
            }
        }
    }
    else if (dealing)
    {
        Outcome first;
        first.code = code;
        first.message = message;
        session.send(0, kRequestTag, outcomeJson(first).dump(-1, ' ', false, verstak::Json::error_handler_t::replace));
        for (int part; (part = session.receiveInt(0, kAssignTag)) >= 0;)
            session.send(0, kRequestTag, outcomeJson(runPart(part)).dump(-1, ' ', false, verstak::Json::error_handler_t::replace));
    }
    if (dealing && root)
        while (stopped < session.size())
        {
            try
            {
                serve(true);
            }
            catch (...)
            {
                code = exitCodeOfCurrentException(message, input.path);
            }
        }

    // Every process meets here (also after a failure); rank 0 learns what each did.
    const verstak::Json stats = {{"rank", session.rank()}, {"parts", mine}, {"busy_s", busy}, {"wall_s", secondsSince(started)}};
    const std::vector<std::string> gathered = session.gather(stats.dump(-1, ' ', false, verstak::Json::error_handler_t::replace));
    if (root && code == Ok && done == parts)
    {
        attempt([&] {
            std::vector<verstak::Json> merged;
            for (auto& r : results)
                merged.push_back(std::move(*r));
            output = command.mergeParts(input, merged);
            // Which process did what: in the report and a CSV, not in result.json (it
            // depends on the timing, the result does not).
            verstak::Table table{"processes", "Parts per process (dealt out on demand)",
                                 {"rank", "parts", "busy, s", "wall, s"}, {}, true};
            for (const auto& text : gathered)
            {
                const verstak::Json s = verstak::Json::parse(text);
                table.rows.push_back({std::to_string(s["rank"].get<int>()), std::to_string(s["parts"].get<int>()),
                                      verstak::formatNumber(s["busy_s"].get<double>(), 4),
                                      verstak::formatNumber(s["wall_s"].get<double>(), 4)});
            }
            output.tables.push_back(std::move(table));
        });
    }
    else if (root && code == Ok)
    {
        code = RunFailed;
        message = "error: " + std::to_string(parts - done) + " of " + std::to_string(parts) + " parts did not finish";
    }
    return session.broadcast(code);
}

} // namespace cli
