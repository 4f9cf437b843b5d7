// verstak: the workbench GUI. Arguments: study files to open.
#include "shell/Language.h"
#include "shell/MainWindow.h"
#include "shell/Workspace.h"
#include "TaskRunner.h"
#include "VtkView.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QEvent>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSurfaceFormat>
#include <QTimer>
#include <QWindow>

#include <cstdio>
#include <memory>

namespace {

/// VERSTAK_STARTUP_REPORT=1 (or =quit): when the main window is first exposed (mapped and
/// drawn) print one line "verstak-startup {json}" with the time since main() began and
/// each tab's state (its example loaded, run or not), and with =quit leave. The start-up
/// measurement of tests/gui/check_startup.py.
class StartupReport : public QObject
{
public:
    StartupReport(MainWindow& window, const QElapsedTimer& clock, bool quit)
        : window_(window), clock_(clock), quit_(quit)
    {
        window.windowHandle()->installEventFilter(this);
    }

protected:
    bool eventFilter(QObject* watched, QEvent* event) override
    {
        if (event->type() == QEvent::Expose && window_.windowHandle()->isExposed() && !reported_)
        {
            reported_ = true;
            QJsonArray tabs;
            for (Workspace* w : window_.workspaces())
                tabs.append(QJsonObject{{QStringLiteral("domain"), w->domainId()},
                                        {QStringLiteral("study"), QString::fromStdString(w->study().value("name", std::string()))},
                                        {QStringLiteral("current"), w == window_.currentWorkspace()},
                                        {QStringLiteral("has_output"), w->hasOutput()},
                                        {QStringLiteral("running"), w->taskRunner()->isRunning()}});
            const QJsonObject report{{QStringLiteral("exposed_ms"), double(clock_.nsecsElapsed()) / 1e6},
                                     {QStringLiteral("tabs"), tabs}};
            std::printf("verstak-startup %s\n", QJsonDocument(report).toJson(QJsonDocument::Compact).constData());
            std::fflush(stdout);
            if (quit_)
                QTimer::singleShot(0, qApp, &QCoreApplication::quit);
        }
        return QObject::eventFilter(watched, event);
    }

private:
    MainWindow& window_;
    const QElapsedTimer& clock_;
    bool quit_;
    bool reported_ = false;
};

} // namespace

int main(int argc, char** argv)
{
    QElapsedTimer clock;
    clock.start();
    // The OpenGL format VTK needs must be the default before the first context exists.
    QSurfaceFormat::setDefaultFormat(VtkView::defaultFormat());
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("Verstak"));
    QApplication::setApplicationName(QStringLiteral("Verstak"));
    QApplication::setApplicationVersion(QStringLiteral(VERSTAK_VERSION));
    language::install(app);

    QCommandLineParser parser;
    parser.setApplicationDescription(QApplication::translate("main", "Verstak engineering workbench"));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(QStringLiteral("study"), QApplication::translate("main", "Study files to open."), QStringLiteral("[study.json...]"));
    parser.process(app);

    MainWindow window;
    window.show();
    const QByteArray startupReport = qgetenv("VERSTAK_STARTUP_REPORT");
    std::unique_ptr<StartupReport> report;
    if (!startupReport.isEmpty())
        report = std::make_unique<StartupReport>(window, clock, startupReport == "quit");
    for (const QString& path : parser.positionalArguments())
        window.openStudy(path);
    return app.exec();
}
