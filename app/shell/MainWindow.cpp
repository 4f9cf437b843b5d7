#include "shell/MainWindow.h"

#include "PlotView.h"
#include "shell/Language.h"
#include "shell/StudyFile.h"
#include "shell/Workspace.h"
#include "shell/Workspaces.h"
#include "TaskRunner.h"

#include <Eigen/Core>
#include <muParserDef.h>
#include <qcustomplot.h>
#include <sundials/sundials_config.h>
#include <vtkVersion.h>

#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QSettings>
#include <QStatusBar>
#include <QTabWidget>
#include <QUndoGroup>

namespace {
constexpr int kMaxRecent = 10;
const char* kRecentKey = "files/recent";
} // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent), tabs_(new QTabWidget(this)), undoGroup_(new QUndoGroup(this))
{
    setObjectName(QStringLiteral("MainWindow"));
    setAcceptDrops(true);
    tabs_->setDocumentMode(true);
    setCentralWidget(tabs_);

    workspaces_ = createWorkspaces(this);
    for (Workspace* w : workspaces_)
    {
        tabs_->addTab(w, w->tabTitle());
        undoGroup_->addStack(w->undoStack());
        connect(w, &Workspace::statusMessage, this, [this](const QString& text) { statusBar()->showMessage(text, 8000); });
        connect(w->undoStack(), &QUndoStack::cleanChanged, this, &MainWindow::updateTitle);
        connect(w, &Workspace::studyChanged, this, &MainWindow::updateTitle);
        // Every tab starts with its first example so there is something to look at.
        const QStringList examples = w->exampleStudies();
        if (!examples.isEmpty())
        {
            try
            {
                w->loadStudy(studyfile::read(examples.first()), examples.first());
            }
            catch (const std::exception& e)
            {
                statusBar()->showMessage(QString::fromStdString(e.what()));
            }
        }
    }
    connect(tabs_, &QTabWidget::currentChanged, this, [this] {
        if (Workspace* w = currentWorkspace())
            undoGroup_->setActiveStack(w->undoStack());
        updateTitle();
    });
    if (Workspace* w = currentWorkspace())
        undoGroup_->setActiveStack(w->undoStack());

    createMenus();
    statusBar()->showMessage(tr("Ready"));

    QSettings settings;
    resize(1400, 900);
    restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
    restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
    const int tab = settings.value(QStringLiteral("window/tab"), 0).toInt();
    if (tab >= 0 && tab < tabs_->count())
        tabs_->setCurrentIndex(tab);
    updateTitle();
}

MainWindow::~MainWindow()
{
    // The workspaces die after this body; their undo stacks signal on the way out.
    for (Workspace* w : workspaces_)
    {
        w->undoStack()->disconnect(this);
        w->disconnect(this);
    }
    tabs_->disconnect(this);
}

Workspace* MainWindow::currentWorkspace() const
{
    return qobject_cast<Workspace*>(tabs_->currentWidget());
}

Workspace* MainWindow::showDomain(const QString& domainId)
{
    for (Workspace* w : workspaces_)
        if (w->domainId() == domainId)
        {
            tabs_->setCurrentWidget(w);
            return w;
        }
    return nullptr;
}

void MainWindow::createMenus()
{
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(tr("&New study"), QKeySequence::New, this, &MainWindow::newStudy);
    file->addAction(tr("&Open study…"), QKeySequence::Open, this, &MainWindow::openDialog);
    recentMenu_ = file->addMenu(tr("Open &recent"));
    rebuildRecentMenu();
    QMenu* examples = file->addMenu(tr("Open &example"));
    for (Workspace* w : workspaces_)
        for (const QString& path : w->exampleStudies())
            examples->addAction(QStringLiteral("%1 — %2").arg(w->tabTitle(), QFileInfo(path).completeBaseName()), this,
                                [this, path] { openStudy(path); });
    file->addSeparator();
    file->addAction(tr("&Save study"), QKeySequence::Save, this, &MainWindow::save);
    file->addAction(tr("Save study &as…"), QKeySequence::SaveAs, this, &MainWindow::saveAs);
    file->addSeparator();
    file->addAction(tr("Export &plot…"), this, &MainWindow::exportPlot);
    file->addAction(tr("Export &report (PDF)…"), this, &MainWindow::exportReport);
    file->addSeparator();
    file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = undoGroup_->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = undoGroup_->createRedoAction(this, tr("&Redo"));
    redo->setShortcut(QKeySequence::Redo);
    edit->addAction(undo);
    edit->addAction(redo);

    QMenu* run = menuBar()->addMenu(tr("&Run"));
    run->addAction(tr("&Run study"), QKeySequence(Qt::Key_F5), this, [this] {
        if (Workspace* w = currentWorkspace())
            w->runStudy();
    });
    run->addAction(tr("&Cancel"), QKeySequence(Qt::Key_Escape), this, [this] {
        if (Workspace* w = currentWorkspace())
            w->taskRunner()->cancel();
    });
    run->addSeparator();
    // A run whose work estimate exceeds its limit is refused with the estimate, the
    // limit and this menu entry named; checking it lifts the limits.
    QAction* allowLarge = run->addAction(tr("Allow &large runs"));
    allowLarge->setCheckable(true);
    allowLarge->setChecked(allowLargeRuns());
    allowLarge->setToolTip(tr("Run studies even when their estimated memory or time exceeds the usual limits"));
    connect(allowLarge, &QAction::toggled, this, [](bool on) { setAllowLargeRuns(on); });

    QMenu* settings = menuBar()->addMenu(tr("&Settings"));
    QMenu* languageMenu = settings->addMenu(tr("&Language"));
    auto* group = new QActionGroup(this);
    const QString current = language::preference();
    const QList<QPair<QString, QString>> choices = {
        {QStringLiteral("system"), tr("System default")}, {QStringLiteral("en"), QStringLiteral("English")},
        {QStringLiteral("ru"), QStringLiteral("Русский")}};
    for (const auto& [code, label] : choices)
    {
        QAction* a = languageMenu->addAction(label, this, [this, code = code] { chooseLanguage(code); });
        a->setCheckable(true);
        a->setChecked(code == current);
        group->addAction(a);
    }

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About Verstak"), this, &MainWindow::showAbout);
    help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
}

bool MainWindow::confirmDiscard(Workspace* workspace)
{
    if (!workspace || workspace->undoStack()->isClean())
        return true;
    const auto answer = QMessageBox::question(
        this, tr("Unsaved changes"),
        tr("The %1 study has unsaved changes. Save them first?").arg(workspace->tabTitle()),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    if (answer == QMessageBox::Save)
        return save();
    return answer == QMessageBox::Discard;
}

void MainWindow::newStudy()
{
    Workspace* w = currentWorkspace();
    if (!w || !confirmDiscard(w))
        return;
    try
    {
        w->loadStudy(w->newStudy(), tr("untitled"));
        paths_.remove(w);
        updateTitle();
    }
    catch (const std::exception& e)
    {
        QMessageBox::warning(this, tr("New study"), QString::fromStdString(e.what()));
    }
}

void MainWindow::openDialog()
{
    QSettings settings;
    const QString dir = settings.value(QStringLiteral("files/lastDir")).toString();
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Open study"), dir, tr("Verstak studies (*.json);;All files (*)"));
    if (path.isEmpty())
        return;
    settings.setValue(QStringLiteral("files/lastDir"), QFileInfo(path).absolutePath());
    openStudy(path);
}

bool MainWindow::openStudy(const QString& path, bool showErrors)
{
    try
    {
        const verstak::Json study = studyfile::read(path);
        const QString domain = studyfile::domainOf(study, path);
        Workspace* w = showDomain(domain);
        if (!w)
            throw verstak::InputError(path.toStdString() + ": domain",
                                      "no workspace for domain '" + domain.toStdString() + "' in this program");
        if (!confirmDiscard(w))
            return false;
        w->loadStudy(study, path);
        if (!path.startsWith(QLatin1Char(':')))
        {
            paths_[w] = QFileInfo(path).absoluteFilePath();
            rememberRecent(paths_[w]);
        }
        else
            paths_.remove(w);
        updateTitle();
        statusBar()->showMessage(tr("Opened %1").arg(QFileInfo(path).fileName()), 5000);
        return true;
    }
    catch (const std::exception& e)
    {
        if (showErrors)
            QMessageBox::warning(this, tr("Cannot open study"), QString::fromStdString(e.what()));
        statusBar()->showMessage(QString::fromStdString(e.what()));
        return false;
    }
}

bool MainWindow::saveStudyTo(Workspace* w, const QString& path)
{
    QString error;
    if (!studyfile::write(w->study(), path, &error))
    {
        QMessageBox::warning(this, tr("Cannot save study"), error);
        return false;
    }
    paths_[w] = QFileInfo(path).absoluteFilePath();
    w->undoStack()->setClean();
    rememberRecent(paths_[w]);
    updateTitle();
    statusBar()->showMessage(tr("Saved %1").arg(path), 5000);
    return true;
}

bool MainWindow::save()
{
    Workspace* w = currentWorkspace();
    if (!w)
        return false;
    if (!paths_.contains(w))
        return saveAs();
    return saveStudyTo(w, paths_.value(w));
}

bool MainWindow::saveAs()
{
    Workspace* w = currentWorkspace();
    if (!w)
        return false;
    QString suggestion = paths_.value(w);
    if (suggestion.isEmpty())
        suggestion = QSettings().value(QStringLiteral("files/lastDir")).toString() + QStringLiteral("/") + w->domainId() +
                     QStringLiteral("-study.json");
    const QString path = QFileDialog::getSaveFileName(this, tr("Save study as"), suggestion, tr("Verstak studies (*.json)"));
    if (path.isEmpty())
        return false;
    return saveStudyTo(w, path.endsWith(QLatin1String(".json")) ? path : path + QStringLiteral(".json"));
}

void MainWindow::exportPlot()
{
    Workspace* w = currentWorkspace();
    verstak::PlotView* plot = w ? w->currentPlot() : nullptr;
    if (!plot)
    {
        QMessageBox::information(this, tr("Export plot"), tr("Show a plot first: this tab has no plot in view."));
        return;
    }
    plot->exportImageInteractively();
}

void MainWindow::exportReport()
{
    Workspace* w = currentWorkspace();
    if (!w)
        return;
    if (!w->hasOutput())
    {
        QMessageBox::information(this, tr("Export report"), tr("Run the study first: the report shows the results of the last run."));
        return;
    }
    const QString stem = paths_.contains(w) ? QFileInfo(paths_.value(w)).completeBaseName() : w->domainId();
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export report"), QSettings().value(QStringLiteral("files/lastDir")).toString() + QStringLiteral("/") + stem +
                                       QStringLiteral("-report.pdf"),
        tr("PDF (*.pdf)"));
    if (path.isEmpty())
        return;
    QString error;
    if (!w->writeReport(path, &error))
        QMessageBox::warning(this, tr("Export report"), error);
    else
        statusBar()->showMessage(tr("Report written to %1").arg(path), 8000);
}

void MainWindow::showAbout()
{
    const QString text =
        tr("<h3>Verstak %1</h3><p>An engineering workbench: one workspace per domain on a shared numeric core.</p>"
           "<p>Licence: GPL-3.0-or-later.</p>"
           "<table><tr><td>Qt</td><td>%2</td></tr><tr><td>VTK</td><td>%3</td></tr><tr><td>QCustomPlot</td><td>%4</td></tr>"
           "<tr><td>Eigen</td><td>%5</td></tr><tr><td>SUNDIALS</td><td>%6</td></tr><tr><td>muparser</td><td>%7</td></tr>"
           "<tr><td>nlohmann/json</td><td>%8</td></tr></table>")
            .arg(QStringLiteral(VERSTAK_VERSION), QString::fromLatin1(qVersion()),
                 QString::fromLatin1(vtkVersion::GetVTKVersion()), QStringLiteral(QCUSTOMPLOT_VERSION_STR),
                 QStringLiteral("%1.%2.%3").arg(EIGEN_WORLD_VERSION).arg(EIGEN_MAJOR_VERSION).arg(EIGEN_MINOR_VERSION),
                 QStringLiteral(SUNDIALS_VERSION), QString::fromStdString(std::string(mu::ParserVersion)),
                 QStringLiteral("%1.%2.%3")
                     .arg(NLOHMANN_JSON_VERSION_MAJOR)
                     .arg(NLOHMANN_JSON_VERSION_MINOR)
                     .arg(NLOHMANN_JSON_VERSION_PATCH));
    QMessageBox::about(this, tr("About Verstak"), text);
}

void MainWindow::chooseLanguage(const QString& code)
{
    language::setPreference(code);
    QMessageBox::information(this, tr("Language"), tr("The new language is used from the next start of Verstak."));
}

void MainWindow::rememberRecent(const QString& path)
{
    QSettings settings;
    QStringList recent = settings.value(QLatin1String(kRecentKey)).toStringList();
    recent.removeAll(path);
    recent.prepend(path);
    while (recent.size() > kMaxRecent)
        recent.removeLast();
    settings.setValue(QLatin1String(kRecentKey), recent);
    settings.setValue(QStringLiteral("files/lastDir"), QFileInfo(path).absolutePath());
    rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu()
{
    if (!recentMenu_)
        return;
    recentMenu_->clear();
    const QStringList recent = QSettings().value(QLatin1String(kRecentKey)).toStringList();
    for (const QString& path : recent)
        recentMenu_->addAction(path, this, [this, path] { openStudy(path); });
    recentMenu_->setEnabled(!recent.isEmpty());
}

void MainWindow::updateTitle()
{
    Workspace* w = currentWorkspace();
    QString name = tr("untitled");
    if (w && paths_.contains(w))
        name = QFileInfo(paths_.value(w)).fileName();
    else if (w && w->study().contains("name"))
        name = QString::fromStdString(w->study().value("name", std::string()));
    setWindowModified(w && !w->undoStack()->isClean());
    setWindowTitle(QStringLiteral("%1[*] — %2 — Verstak").arg(name, w ? w->tabTitle() : QString()));
}

void MainWindow::closeEvent(QCloseEvent* event)
{
    for (Workspace* w : workspaces_)
        if (!confirmDiscard(w))
        {
            event->ignore();
            return;
        }
    for (Workspace* w : workspaces_)
    {
        w->taskRunner()->cancel();
        w->taskRunner()->waitForFinished();
    }
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("window/state"), saveState());
    settings.setValue(QStringLiteral("window/tab"), tabs_->currentIndex());
    event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event)
{
    if (event->mimeData()->hasUrls())
        event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event)
{
    for (const QUrl& url : event->mimeData()->urls())
        if (url.isLocalFile())
            openStudy(url.toLocalFile());
    event->acceptProposedAction();
}
