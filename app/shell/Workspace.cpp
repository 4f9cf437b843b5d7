#include "shell/Workspace.h"

#include "ReportWriter.h"
#include "shell/StudyFile.h"
#include "TaskRunner.h"

#include <QComboBox>
#include <QDir>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QMetaObject>
#include <QPushButton>
#include <QScrollArea>
#include <QSettings>
#include <QSplitter>
#include <QVBoxLayout>

#include <utility>
#include <QUndoCommand>

class StudySnapshotCommand : public QUndoCommand
{
public:
    StudySnapshotCommand(Workspace* workspace, verstak::Json before, verstak::Json after, const QString& text)
        : QUndoCommand(text), workspace_(workspace), before_(std::move(before)), after_(std::move(after))
    {
    }
    void undo() override { workspace_->applySnapshot(before_); }
    void redo() override { workspace_->applySnapshot(after_); }

private:
    Workspace* workspace_;
    verstak::Json before_;
    verstak::Json after_;
};

namespace {
const verstak::Domain& registeredDomain(const std::string& id)
{
    const verstak::Domain* domain = verstak::findDomain(id);
    if (!domain)
        throw std::logic_error("workspace for unregistered domain '" + id + "'");
    return *domain;
}
} // namespace

Workspace::Workspace(const std::string& domainId, QWidget* parent)
    : QWidget(parent), domain_(registeredDomain(domainId)), runner_(new TaskRunner(this))
{
    connect(runner_, &TaskRunner::succeeded, this, [this](const verstak::RunOutput& output) {
        if (rerunPending_)
            return; // the study changed while this ran: its output is already stale
        output_ = output;
        hasOutput_ = true;
        showOutput(output_);
        emit runFinished();
        emit statusMessage(tr("Run finished"));
    });
    connect(runner_, &TaskRunner::failed, this, [this](const QString& error) { emit statusMessage(error); });
    connect(runner_, &TaskRunner::finished, this, [this] {
        if (std::exchange(rerunPending_, false))
            QMetaObject::invokeMethod(this, &Workspace::runStudy, Qt::QueuedConnection);
    });
}

void Workspace::loadStudy(const verstak::Json& study, const QString& source)
{
    verstak::checkStudyHeader(study, source.toStdString(), domain_.id);
    validateStudy(study, source);
    study_ = study;
    source_ = source;
    undoStack_.clear();
    showStudy();
    emit studyChanged();
    // Quick domains show results as soon as a study is opened; long ones wait for Run.
    if (runsOnLoad())
        whenShown([this] { runStudy(); });
}

void Workspace::whenShown(std::function<void()> work)
{
    if (isVisible())
        work();
    else
        untilShown_ = std::move(work);
}

void Workspace::showEvent(QShowEvent* event)
{
    QWidget::showEvent(event);
    if (auto work = std::exchange(untilShown_, nullptr))
        // After the show has been painted: the tab appears first, then computes.
        QMetaObject::invokeMethod(this, std::move(work), Qt::QueuedConnection);
}

void Workspace::validateStudy(const verstak::Json& study, const QString& source) const
{
    if (domain_.validate)
        domain_.validate(study, source.toStdString());
}

QStringList Workspace::exampleStudies() const
{
    QDir dir(QStringLiteral(":/studies/") + domainId());
    QStringList files;
    for (const QString& name : dir.entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name))
        files << dir.filePath(name);
    return files;
}

QComboBox* Workspace::createExamplesBox(QWidget* parent)
{
    auto* examples = new QComboBox(parent);
    examples->addItem(tr("Examples…"));
    for (const QString& path : exampleStudies())
        examples->addItem(QFileInfo(path).completeBaseName(), path);
    connect(examples, &QComboBox::activated, this, [this, examples](int index) {
        const QString path = examples->itemData(index).toString();
        examples->setCurrentIndex(0);
        if (path.isEmpty())
            return;
        try
        {
            loadStudy(studyfile::read(path), path);
        }
        catch (const std::exception& e)
        {
            emit statusMessage(QString::fromStdString(e.what()));
        }
    });
    return examples;
}

QGroupBox* Workspace::createStudyBox(QWidget* parent)
{
    auto* box = new QGroupBox(tr("Study"), parent);
    auto* form = new QFormLayout(box);
    studyName_ = new QLineEdit(box);
    studyDescription_ = new QPlainTextEdit(box);
    studyDescription_->setMaximumHeight(80);
    form->addRow(tr("Name"), studyName_);
    form->addRow(tr("Description"), studyDescription_);
    auto edit = [this](const char* field, const QString& value, const QString& description) {
        if (showingHeader_)
            return;
        verstak::Json edited = study_;
        edited[field] = value.toStdString();
        commitEdit(edited, description);
    };
    connect(studyName_, &QLineEdit::editingFinished, this,
            [this, edit] { edit("name", studyName_->text(), tr("Rename study")); });
    connect(studyDescription_, &QPlainTextEdit::textChanged, this,
            [this, edit] { edit("description", studyDescription_->toPlainText(), tr("Edit description")); });
    return box;
}

void Workspace::showStudyHeader()
{
    showingHeader_ = true;
    studyName_->setText(QString::fromStdString(study_.value("name", std::string())));
    studyName_->setCursorPosition(0); // show the start of a long name
    // Only on a change: setPlainText moves the cursor of someone typing in the box.
    const QString description = QString::fromStdString(study_.value("description", std::string()));
    if (studyDescription_->toPlainText() != description)
        studyDescription_->setPlainText(description);
    showingHeader_ = false;
}

void Workspace::commitEdit(const verstak::Json& edited, const QString& description)
{
    commitStudy(edited, description);
}

void Workspace::setupLayout(QWidget* editor, int editorMinimumWidth, QWidget* results, const QList<int>& widths,
                            const QString& runText, QWidget* belowRun)
{
    validationLine_ = new QLabel(this);
    validationLine_->setWordWrap(true);
    validationLine_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    runButton_ = new QPushButton(runText.isEmpty() ? tr("Run  (F5)") : runText, this);
    runButton_->setObjectName(QStringLiteral("runButton"));
    connect(runButton_, &QPushButton::clicked, this, &Workspace::runStudy);
    connect(runner_, &TaskRunner::started, runButton_, [this] { runButton_->setEnabled(false); });
    connect(runner_, &TaskRunner::finished, runButton_, [this] { runButton_->setEnabled(true); });

    auto* splitter = new QSplitter(Qt::Horizontal, this);
    // Left: the editors scroll; validation, Run and progress stay in view below them.
    auto* left = new QWidget(splitter);
    auto* leftLayout = new QVBoxLayout(left);
    leftLayout->setContentsMargins(0, 0, 0, 0);
    auto* scroll = new QScrollArea(left);
    scroll->setWidgetResizable(true);
    scroll->setWidget(editor);
    scroll->setMinimumWidth(editorMinimumWidth);
    leftLayout->addWidget(scroll, 1);
    leftLayout->addWidget(validationLine_);
    leftLayout->addWidget(runButton_);
    leftLayout->addWidget(new TaskProgressPanel(runner_, left));
    if (belowRun)
        leftLayout->addWidget(belowRun);
    splitter->addWidget(left);
    splitter->addWidget(results);
    splitter->setStretchFactor(0, 0);
    splitter->setStretchFactor(1, 1);
    splitter->setSizes(widths);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(splitter);
}

void Workspace::updateValidation()
{
    try
    {
        validateStudy(study_, source_);
        validationLine_->setProperty("valid", true);
        validationLine_->setStyleSheet(QStringLiteral("color: #1b5e20;"));
        validationLine_->setText(tr("✓ The study is valid."));
    }
    catch (const std::exception& e)
    {
        validationLine_->setProperty("valid", false);
        validationLine_->setStyleSheet(QStringLiteral("color: #b00020;"));
        validationLine_->setText(QString::fromStdString(e.what()));
    }
}

bool Workspace::studyIsValid() const
{
    return validationLine_->property("valid").toBool();
}

QString Workspace::validationMessage() const
{
    return validationLine_ ? validationLine_->text() : QString();
}

bool Workspace::commitIfValid(const verstak::Json& edited, const QString& description)
{
    try
    {
        validateStudy(edited, source_);
    }
    catch (const std::exception& e)
    {
        rejectEdit(tr("Not applied: %1").arg(QString::fromStdString(e.what())));
        return false;
    }
    commitStudy(edited, description);
    return true;
}

void Workspace::rejectEdit(const QString& why)
{
    showStudy(); // bring the editors back to the study as it is
    validationLine_->setStyleSheet(QStringLiteral("color: #b00020;"));
    validationLine_->setText(why);
}

void Workspace::showRunFailures()
{
    connect(runner_, &TaskRunner::failed, validationLine_, [this](const QString& error) {
        validationLine_->setStyleSheet(QStringLiteral("color: #b00020;"));
        validationLine_->setText(tr("The run failed: %1").arg(error));
    });
}

void Workspace::runAfterEveryValidEdit()
{
    // The index moves after a push has been applied (studyChanged comes too early: during
    // the first push the stack is still empty). A freshly loaded study (cleared, empty
    // history) is run by runsOnLoad() instead.
    connect(&undoStack_, &QUndoStack::indexChanged, this, [this] {
        if (undoStack_.count() > 0 && studyIsValid())
            runStudy();
    });
}

void Workspace::commitStudy(const verstak::Json& edited, const QString& description)
{
    if (edited == study_)
        return;
    undoStack_.push(new StudySnapshotCommand(this, study_, edited, description));
}

void Workspace::applySnapshot(const verstak::Json& study)
{
    study_ = study;
    showStudy();
    emit studyChanged();
}

void Workspace::runStudy()
{
    const verstak::Command* command = verstak::findCommand(domain_, "run");
    if (!command)
        return;
    if (runner_->isRunning())
    {
        // Run what the user sees now: stop the old job and start again when it has ended.
        rerunPending_ = true;
        runner_->cancel();
        return;
    }
    // The job owns copies: the user may keep editing while it runs.
    runner_->start(tr("Running %1…").arg(tabTitle()), [run = command->run, input = commandInput()](
                                                          verstak::Progress& progress) { return run(input, progress); });
}

verstak::CommandInput Workspace::commandInput() const
{
    verstak::CommandInput input;
    input.path = source_.toStdString();
    input.study = study_;
    input.allowLarge = allowLargeRuns();
    return input;
}

bool allowLargeRuns()
{
    return QSettings().value(QStringLiteral("run/allowLarge"), false).toBool();
}

void setAllowLargeRuns(bool allow)
{
    QSettings().setValue(QStringLiteral("run/allowLarge"), allow);
}

bool Workspace::writeReport(const QString& path, QString* error)
{
    if (!hasOutput_)
    {
        if (error)
            *error = tr("Run the study first: the report shows the results of the last run.");
        return false;
    }
    return verstak::writeRunReport(output_, sceneImages(), path, error);
}
