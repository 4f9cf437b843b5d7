// Base class of a domain tab. A workspace edits a study (JSON), runs the domain's core
// command through a TaskRunner and shows the RunOutput. It never computes physics.
//
// Edits go through commitStudy(), which pushes a snapshot command on the undo stack;
// undo/redo call showStudy() to bring the editors back in line.
#pragma once

#include "common/domain.h"
#include "io/json.h"

#include <QUndoStack>
#include <QWidget>

#include <functional>

namespace verstak {
class PlotView;
}
class QComboBox;
class QGroupBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QPushButton;
class TaskRunner;

/// Run › Allow large runs (a setting): commands run even if their work estimate exceeds
/// its limit (CommandInput::allowLarge, the CLI's --allow-large).
bool allowLargeRuns();
void setAllowLargeRuns(bool allow);

class Workspace : public QWidget
{
    Q_OBJECT
public:
    /// `domainId` names an entry of verstak::domains(), which outlives every workspace.
    Workspace(const std::string& domainId, QWidget* parent = nullptr);

    const verstak::Domain& domain() const { return domain_; }
    QString domainId() const { return QString::fromStdString(domain_.id); }
    virtual QString tabTitle() const = 0;

    /// Replace the study (File > Open, New, examples). Throws verstak::InputError if the
    /// study does not validate; the undo history is cleared.
    void loadStudy(const verstak::Json& study, const QString& source);
    const verstak::Json& study() const { return study_; }
    /// A fresh study of this domain (File > New).
    virtual verstak::Json newStudy() const = 0;
    /// Example studies shipped as resources (":/studies/<domain>/*.json").
    QStringList exampleStudies() const;

    QUndoStack* undoStack() { return &undoStack_; }
    TaskRunner* taskRunner() { return runner_; }

    /// The plot the user looks at now (File > Export plot), or nullptr.
    virtual verstak::PlotView* currentPlot() const = 0;
    /// The last run's output (empty title if nothing ran yet).
    const verstak::RunOutput& lastOutput() const { return output_; }
    bool hasOutput() const { return hasOutput_; }
    /// Write the PDF report of the last run. Returns false with `error` set.
    virtual bool writeReport(const QString& path, QString* error);
    /// The validation line: "✓ The study is valid." or why the last edit was not applied.
    QString validationMessage() const;

public slots:
    /// Validate the study and run the domain's "run" command off the GUI thread.
    void runStudy();

signals:
    void studyChanged();
    void runFinished();
    void statusMessage(const QString& text);

protected:
    /// Validate `study` (throws InputError) with the domain's validator.
    void validateStudy(const verstak::Json& study, const QString& source) const;
    /// Run the study as soon as it is loaded (for domains whose runs take a second or so);
    /// a tab out of view runs it the first time it is shown.
    virtual bool runsOnLoad() const { return false; }
    /// Do `work` now if the tab is in view, else the first time it is shown (replacing work
    /// still waiting): at start-up every tab has its example loaded, only the shown one computes.
    void whenShown(std::function<void()> work);
    void showEvent(QShowEvent* event) override;
    /// Bring the editors in line with study().
    virtual void showStudy() = 0;
    /// Show a new result.
    virtual void showOutput(const verstak::RunOutput& output) = 0;
    /// Images of 3D scenes for the report, in output().scenes order.
    virtual QList<QImage> sceneImages() const { return {}; }
    /// "Examples…" list of this domain's shipped studies; picking one loads it.
    QComboBox* createExamplesBox(QWidget* parent);
    /// The "Study" group with the name and description editors every domain has; the
    /// workspace keeps them: an edit goes through commitEdit(), showStudyHeader() shows
    /// study()'s name and description in them.
    QGroupBox* createStudyBox(QWidget* parent);
    void showStudyHeader();
    /// How an edit of the Study group is recorded: commitStudy(), or commitIfValid() in tabs
    /// whose every edit is validated first.
    virtual void commitEdit(const verstak::Json& edited, const QString& description);

    /// The layout of a tab, set up once from the constructor: on the left `editor` in a scroll
    /// area, under it (always in view) the validation line, the Run button (`runText`, or
    /// "Run  (F5)"), the run's progress and `belowRun`; on the right `results`. Only the
    /// results grow with the window; `widths` are the two sides' starting widths.
    void setupLayout(QWidget* editor, int editorMinimumWidth, QWidget* results, const QList<int>& widths,
                     const QString& runText = {}, QWidget* belowRun = nullptr);
    QLabel* validationLine() const { return validationLine_; }
    QPushButton* runButton() const { return runButton_; }
    /// Validate study() and show "✓ The study is valid." or why not in the validation line.
    void updateValidation();
    bool studyIsValid() const;
    /// Validate `edited` and record it; on failure show why and keep the study as it is.
    bool commitIfValid(const verstak::Json& edited, const QString& description);
    /// Bring the editors back to the study as it is and show `why` in the validation line.
    void rejectEdit(const QString& why);
    /// Show a failed run's error in the validation line too.
    void showRunFailures();
    /// For quick domains: every valid edit, undo and redo runs the study.
    void runAfterEveryValidEdit();
    /// Record an edit (undoable). Editors call this with the edited study.
    void commitStudy(const verstak::Json& edited, const QString& description);
    QString source() const { return source_; }
    /// The input of a command on study() as it is now (copied: the job owns it), with
    /// allowLarge from Run › Allow large runs.
    verstak::CommandInput commandInput() const;

private:
    friend class StudySnapshotCommand;
    void applySnapshot(const verstak::Json& study);

    const verstak::Domain& domain_;
    verstak::Json study_;
    QString source_;
    QUndoStack undoStack_;
    TaskRunner* runner_;
    verstak::RunOutput output_;
    bool hasOutput_ = false;
    bool rerunPending_ = false;
    QLabel* validationLine_ = nullptr;
    QPushButton* runButton_ = nullptr;
    QLineEdit* studyName_ = nullptr;
    QPlainTextEdit* studyDescription_ = nullptr;
    bool showingHeader_ = false;
    std::function<void()> untilShown_;
};
