// verstak: the workbench GUI. Arguments: study files to open.
#include "shell/Language.h"
#include "shell/MainWindow.h"
#include "VtkView.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QSurfaceFormat>

int main(int argc, char** argv)
{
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
    for (const QString& path : parser.positionalArguments())
        window.openStudy(path);
    return app.exec();
}
