// The Lamps tab: a list of lamps to compare (CIE reference illuminants, imported spectrum
// files, phosphor models), the white point and colour rendering options; results as the
// core's figures (spectra with CMFs, chromaticity diagram, R1–R14, TM-30 CVG) and tables,
// and a colour perception panel with the eight test colours under every lamp.
#pragma once

#include "shell/Workspace.h"

class ColourPerceptionPanel;
class QCheckBox;
class QComboBox;
class QLabel;
class QListWidget;
class QListWidgetItem;
class QPushButton;
class QToolButton;
class ResultsView;

class LampsWorkspace : public Workspace
{
    Q_OBJECT
public:
    explicit LampsWorkspace(QWidget* parent = nullptr);

    QString tabTitle() const override { return tr("Lamps"); }
    verstak::Json newStudy() const override;
    verstak::PlotView* currentPlot() const override;
    ResultsView* results() const { return results_; }
    ColourPerceptionPanel* colourPanel() const { return colourPanel_; }
    QListWidget* lampList() const { return lamps_; }

    /// Study edits, each one undoable step; they return false with the reason shown in
    /// the validation line when the edit would make the study invalid.
    bool addCieLamp(const QString& illuminant);
    bool importSpectrumFile(const QString& path);
    bool removeLamp(int index);
    bool moveLamp(int from, int to);
    bool renameLamp(int index, const QString& name);
    bool setWhitePoint(const QString& white);

protected:
    bool runsOnLoad() const override { return true; }
    void showStudy() override;
    void showOutput(const verstak::RunOutput& output) override;
    bool eventFilter(QObject* watched, QEvent* event) override;
    void commitEdit(const verstak::Json& edited, const QString& description) override;

private:
    QWidget* buildEditor();
    void importDialog();
    void updateButtons();
    void showSelectedSource();
    /// `wanted`, or "wanted (2)", "wanted (3)"… if another lamp already has that name.
    QString uniqueLampName(const QString& wanted) const;
    /// The path to store for a spectrum file: relative to the study's folder when the
    /// study is a file on disk (the core resolves it there), absolute otherwise.
    QString storedSpectrumPath(const QString& path) const;

    QListWidget* lamps_;
    QToolButton* addCie_;
    QPushButton* import_;
    QPushButton* remove_;
    QPushButton* up_;
    QPushButton* down_;
    QLabel* sourceDetails_;
    QComboBox* whitePoint_;
    QCheckBox* renderColours_;
    ResultsView* results_;
    ColourPerceptionPanel* colourPanel_;
    bool updating_ = false;
};
