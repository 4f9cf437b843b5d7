#include "cli/cli.h"

#include "cli/interrupt.h"
#include "cli/mpi.h"
#include "cli/parts.h"
#include "cli/output_dir.h"

#include "FigureExport.h"
#include "ReportWriter.h"
#include "SceneRenderer.h"
#include "common/domain.h"
#include "common/output_check.h"
#include "common/text.h"
#include "shell/StudyFile.h"

#include <QApplication>
#include <QDir>
#include <QFileInfo>
#include <QImage>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

namespace cli {

namespace {

verstak::Progress* g_progress = nullptr;

struct Arguments
{
    std::string domain;
    std::string command;
    std::string input;
    std::vector<std::string> overrides;
    std::map<std::string, std::string> options;
    std::string outDir;
    bool printJson = false;
    bool quiet = false;
    bool svg = false;
    bool figures = true;
    bool allowLarge = false;
};

void printHelp()
{
    std::cout << "verstak-cli " VERSTAK_VERSION " — run Verstak studies without the GUI\n\n"
                 "usage: verstak-cli <domain> <command> INPUT [options]\n"
                 "       verstak-cli --help | --version\n\n"
                 "common options:\n"
                 "  --set key=value   override a study field (dotted path, [i] for arrays; value as JSON)\n"
                 "  --out DIR         output directory (default: ./<input name>-<domain>)\n"
                 "  --json            print result.json on stdout\n"
                 "  --svg             also write figures as SVG\n"
                 "  --no-figures      write result.json and CSV only\n"
                 "  --allow-large     run even if the study's work estimate exceeds its limit\n"
                 "  --quiet           no progress on stderr\n\n"
                 "outputs: DIR/result.json, DIR/<table>.csv, DIR/<figure>.png|.pdf, DIR/<scene>.png (needs a display),\n"
                 "         DIR/report.pdf\n\n"
                 "domains and commands:\n";
    for (const auto& d : verstak::domains())
    {
        std::cout << "  " << d.id << "  —  " << d.title << "\n";
        for (const auto& c : d.commands)
        {
            std::cout << "      " << d.id << " " << c.name << " " << c.usage;
            for (const auto& o : c.options) // those the synopsis does not show already
                if (c.usage.find("--" + o + " ") == std::string::npos && !c.usage.ends_with("--" + o))
                    std::cout << " [--" << o << " VALUE]";
            std::cout << "\n          " << c.summary << "\n";
        }
    }
    std::cout << "\nexit status: 0 ok, 64 usage, 65 bad input, 70 run failed, 73 cannot write, 130 cancelled\n";
}

[[noreturn]] void usageError(const std::string& message)
{
    std::cerr << "verstak-cli: " << message << " (see verstak-cli --help)\n";
    std::exit(BadUsage);
}

Arguments parse(int argc, char** argv)
{
    Arguments a;
    std::vector<std::string> positional;
    for (int i = 1; i < argc; ++i)
    {
        const std::string arg = argv[i];
        auto value = [&](const std::string& name) -> std::string {
            if (i + 1 >= argc)
                usageError(name + " needs a value");
            return argv[++i];
        };
        if (arg == "--help" || arg == "-h")
        {
            printHelp();
            std::exit(Ok);
        }
        else if (arg == "--version")
        {
            std::cout << "verstak-cli " VERSTAK_VERSION "\n";
            std::exit(Ok);
        }
        else if (arg == "--set")
            a.overrides.push_back(value(arg));
        else if (arg.rfind("--set=", 0) == 0)
            a.overrides.push_back(arg.substr(6));
        else if (arg == "--out")
            a.outDir = value(arg);
        else if (arg == "--json")
            a.printJson = true;
        else if (arg == "--quiet")
            a.quiet = true;
        else if (arg == "--svg")
            a.svg = true;
        else if (arg == "--no-figures")
            a.figures = false;
        else if (arg == "--allow-large")
            a.allowLarge = true;
        else if (arg.rfind("--", 0) == 0 && arg.size() > 2)
        {
            const auto eq = arg.find('=');
            if (eq != std::string::npos)
                a.options[arg.substr(2, eq - 2)] = arg.substr(eq + 1);
            else
                a.options[arg.substr(2)] = value(arg);
        }
        else
            positional.push_back(arg);
    }
    if (positional.empty())
    {
        printHelp();
        std::exit(BadUsage);
    }
    if (positional.size() != 3)
        usageError("expected <domain> <command> INPUT, got " + std::to_string(positional.size()) + " arguments");
    a.domain = positional[0];
    a.command = positional[1];
    a.input = positional[2];
    return a;
}

/// Progress on stderr: a rewritten line on a terminal, a line per 10 % otherwise.
verstak::Progress::Callback stderrProgress(bool quiet)
{
    if (quiet)
        return {};
    const bool tty = isatty(fileno(stderr));
    auto lastDecile = std::make_shared<int>(-1);
    auto lastMessage = std::make_shared<std::string>();
    return [tty, lastDecile, lastMessage](double fraction, const std::string& message) {
        const int percent = static_cast<int>(fraction * 100.0 + 0.5);
        if (!message.empty())
            *lastMessage = message;
        if (tty)
        {
            std::fprintf(stderr, "\r[%3d%%] %-60.60s", percent, lastMessage->c_str());
            if (percent >= 100)
                std::fputc('\n', stderr);
        }
        else if (percent / 10 != *lastDecile)
        {
            *lastDecile = percent / 10;
            std::fprintf(stderr, "[%3d%%] %s\n", percent, lastMessage->c_str());
        }
        std::fflush(stderr);
    };
}

/// Write every output file into `dir`; `checkCancelled` throws Cancelled between files.
bool writeOutputs(const verstak::RunOutput& output, const Arguments& a, const QString& dir, QStringList& written,
                  QString& error, const std::function<void()>& checkCancelled)
{
    const QString resultPath = QDir(dir).filePath(QStringLiteral("result.json"));
    // findInvalidOutput() has checked the text; `replace` only keeps a bug from aborting.
    const std::string json = output.result.dump(1, ' ', false, verstak::Json::error_handler_t::replace) + "\n";
    if (!studyfile::writeBytes(QByteArray::fromStdString(json), resultPath, &error))
        return false;
    written << QStringLiteral("result.json");

    for (const auto& table : output.tables)
    {
        checkCancelled();
        const QString name = QString::fromStdString(table.id) + QStringLiteral(".csv");
        if (!verstak::writeTableCsv(table, QDir(dir).filePath(name), &error))
            return false;
        written << name;
    }
    if (!a.figures)
        return true;

    QStringList formats = {QStringLiteral("png"), QStringLiteral("pdf")};
    if (a.svg)
        formats << QStringLiteral("svg");
    for (const auto& figure : output.figures)
    {
        checkCancelled();
        const QStringList files = verstak::exportFigureFiles(figure, dir, formats, QSize(1000, 650), &error);
        if (files.isEmpty())
            return false;
        written << files;
    }
    QList<QImage> sceneImages;
    for (const auto& scene : output.scenes)
    {
        checkCancelled();
        QString sceneError;
        const QImage image = renderSceneToImage(scene, QSize(1000, 800), &sceneError);
        if (image.isNull())
        {
            std::cerr << "verstak-cli: note: 3D view '" << scene.id << "' not rendered (" << sceneError.toStdString()
                      << "); run under xvfb-run for 3D images\n";
            continue;
        }
        const QString name = QString::fromStdString(scene.id) + QStringLiteral(".png");
        if (!image.save(QDir(dir).filePath(name)))
        {
            error = QStringLiteral("%1: cannot write the image").arg(name);
            return false;
        }
        sceneImages << image;
        written << name;
    }
    checkCancelled();
    if (!verstak::writeRunReport(output, sceneImages, QDir(dir).filePath(QStringLiteral("report.pdf")), &error))
        return false;
    written << QStringLiteral("report.pdf");
    return true;
}

/// The output directory when --out is not given: "<input stem>-<domain>" here, by bytes.
std::string defaultOutDir(const Arguments& a)
{
    return std::filesystem::path(a.input).stem().string() + "-" + a.domain;
}

/// Qt's own chatter (e.g. about XDG_RUNTIME_DIR) must not break the one-line error
/// contract on stderr; it is shown with VERSTAK_DEBUG=1.
void qtMessages(QtMsgType type, const QMessageLogContext&, const QString& message)
{
    static const bool debug = qEnvironmentVariableIsSet("VERSTAK_DEBUG");
    if (debug || type == QtCriticalMsg || type == QtFatalMsg)
        std::cerr << "verstak-cli: qt: " << message.toStdString() << "\n";
}

} // namespace

int main(int argc, char** argv)
{
    interrupt::install();
    qInstallMessageHandler(qtMessages);
    // Figures are drawn by the same QWidget code as in the GUI, on the offscreen platform.
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    Arguments a = parse(argc, argv);

    const verstak::Domain* domain = verstak::findDomain(a.domain);
    if (!domain)
    {
        std::string known;
        for (const auto& d : verstak::domains())
            known += (known.empty() ? "" : ", ") + d.id;
        usageError("unknown domain '" + verstak::clipForMessage(a.domain) + "' (known: " + known + ")");
    }
    const verstak::Command* command = verstak::findCommand(*domain, a.command);
    if (!command)
    {
        std::string known;
        for (const auto& c : domain->commands)
            known += (known.empty() ? "" : ", ") + c.name;
        usageError("domain '" + a.domain + "' has no command '" + verstak::clipForMessage(a.command) +
                   "' (known: " + known + ")");
    }
    // --checkpoint FILE: for commands that split into parts (cli/parts.h).
    const bool splits = command->runPart && command->mergeParts;
    std::string checkpoint;
    if (const auto it = a.options.find("checkpoint"); it != a.options.end() && splits)
    {
        checkpoint = it->second;
        a.options.erase(it);
    }
    for (const auto& [name, value] : a.options)
        if (std::find(command->options.begin(), command->options.end(), name) == command->options.end())
            usageError("unknown option --" + verstak::clipForMessage(name) + " for '" + a.domain + " " + a.command + "'");

    // Under mpirun every process runs this; rank 0 alone prints and writes files.
    mpi::Session session;
    const bool root = session.rank() == 0;
    const bool split = splits && (session.size() > 1 || !checkpoint.empty());
    if (session.size() > 1 && !split && !root)
        return Ok; // a command that does not split runs on rank 0 only
    if (!root)
    {
        a.quiet = true;
        a.printJson = false;
    }

    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("verstak-cli"));
    QApplication::setApplicationVersion(QStringLiteral(VERSTAK_VERSION));

    verstak::CommandInput input;
    input.path = a.input;
    input.options = a.options;
    input.allowLarge = a.allowLarge;
    // Processes on one machine share its cores unless --threads says otherwise.
    const auto& accepted = command->options;
    if (split && session.localSize() > 1 && !input.options.count("threads") &&
        std::find(accepted.begin(), accepted.end(), "threads") != accepted.end())
        input.options["threads"] = std::to_string(
            std::max(1, static_cast<int>(std::thread::hardware_concurrency()) / session.localSize()));
    const auto printer = stderrProgress(a.quiet);
    verstak::Progress progress([&session, printer](double fraction, const std::string& message) {
        if (session.size() > 1 && g_progress && session.peerCancelled())
            g_progress->cancel(); // another process was interrupted or failed
        if (printer)
            printer(fraction, message);
    });
    g_progress = &progress;
    interrupt::watch(&progress);
    verstak::RunOutput output;
    int code = Ok;
    std::string message;
    // Runs one step; a failure becomes (code, message) instead of an exception.
    auto attempt = [&](const auto& step) {
        try
        {
            step();
            return true;
        }
        catch (...)
        {
            code = exitCodeOfCurrentException(message, a.input);
        }
        return false;
    };
    bool ok = attempt([&] {
        if (command->inputIsStudy)
        {
            input.study = verstak::loadJsonFile(a.input);
            const std::string source = verstak::toValidUtf8(a.input);
            verstak::checkStudyHeader(input.study, source, domain->id);
            for (const auto& assignment : a.overrides)
                verstak::applyOverride(input.study, assignment);
            if (domain->validate)
                domain->validate(input.study, source);
        }
        else if (!a.overrides.empty())
            usageError("--set applies to studies; '" + a.command + "' reads " + command->usage);
        progress.checkCancelled();
    });
    if (split)
    {
        // Parts dealt out on demand, merged in part order on rank 0 (cli/parts.h).
        if (!ok)
            session.sendCancel();
        code = runSplit(session, *command, input, progress, checkpoint, code, output, message);
        if (!root)
        {
            interrupt::finish();
            return code;
        }
    }
    else if (ok)
        attempt([&] { output = command->run(input, progress); });
    if (code == Ok)
        attempt([&] { verstak::requireValidOutput(output); }); // whichever domain made it
    if (code == Ok && interrupt::requested())
        code = Cancelled;
    if (code == Cancelled)
    {
        interrupt::finish();
        std::cerr << "\nverstak-cli: cancelled\n";
        return Cancelled;
    }
    if (code != Ok)
    {
        interrupt::finish();
        std::cerr << "verstak-cli: " << message << "\n";
        return code;
    }

    // A run's warnings (implausible data, fallbacks) are said on stderr, also with --quiet:
    // they are about the numbers, not the progress.
    for (const auto& warning : output.warnings)
        std::cerr << "verstak-cli: warning: " << verstak::clipQuotedValues(warning) << "\n";
    OutputDir out(a.outDir.empty() ? defaultOutDir(a) : a.outDir);
    QStringList written;
    QString error;
    bool wrote = out.open(&error);
    if (wrote)
    {
        interrupt::setPartialOutput(out.stagingPath());
        try
        {
            wrote = writeOutputs(output, a, out.staging(), written, error, [&] { progress.checkCancelled(); }) &&
                    out.commit([] { return interrupt::requested(); }, &error);
        }
        catch (const verstak::Cancelled&)
        {
        }
    }
    const bool cancelled = interrupt::requested();
    out.discard();
    interrupt::finish();
    if (cancelled)
    {
        std::cerr << "\nverstak-cli: cancelled\n";
        return Cancelled;
    }
    if (!wrote)
    {
        std::cerr << "verstak-cli: error: " << out.mapMessage(error).toStdString() << "\n";
        return CannotWrite;
    }
    if (!a.quiet)
        std::cerr << "verstak-cli: wrote " << written.size() << " files to " << out.display().toStdString() << "\n";
    if (a.printJson)
        std::cout << output.result.dump(1, ' ', false, verstak::Json::error_handler_t::replace) << std::endl;
    return Ok;
}

} // namespace cli
