// The Lamps tab: a list of lamps to compare (CIE reference illuminants, imported spectrum
// files, phosphor models), the white point and colour rendering options; results as the
// core's figures (spectra with CMFs, chromaticity diagram, R1–R14, TM-30 CVG) and tables,
// and a colour perception panel with the eight test colours under every lamp.
#pragma once

#include "shell/Workspace.h"

#include <optional>

class ColourPerceptionPanel;
class QCheckBox;
class QComboBox;
class QGroupBox;
class QLabel;
class QLineEdit;
class QSpinBox;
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
    /// A lamp's electrical datum ("power_W", "voltage_V", "current_A") from the text of an
    /// editor (point or the locale's decimal comma); empty text removes it.
    bool setLampNumber(int index, const QString& field, const QString& text);
    /// Scale the lamp's spectrum to W/nm by a measured "scale_to_flux_lm" or
    /// "scale_to_radiant_W"; an empty `field` keeps the spectrum as given.
    bool setLampScale(int index, const QString& field, const QString& text);
    /// An import option of a file lamp: "column" (int), "wavelength_unit" ("nm", "um"),
    /// "unit" ("relative", "W/nm"); an invalid QVariant removes the option.
    bool setImportOption(int index, const QString& key, const QVariant& value);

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
    QGroupBox* buildLampDataBox(QWidget* parent);
    void showSelectedLampData();
    /// The numeric text of an editor as a number, or nullopt with the reason shown.
    std::optional<double> parseNumberText(const QString& text, const QString& what);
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
    QGroupBox* lampData_;
    QLineEdit* power_;
    QLineEdit* voltage_;
    QLineEdit* current_;
    QLabel* powerFactor_;
    QComboBox* scaleKind_;
    QLineEdit* scaleValue_;
    QGroupBox* importBox_;
    QSpinBox* column_;
    QComboBox* wavelengthUnit_;
    QComboBox* valueUnit_;
    QComboBox* whitePoint_;
    QCheckBox* renderColours_;
    ResultsView* results_;
    ColourPerceptionPanel* colourPanel_;
    bool updating_ = false;
};
