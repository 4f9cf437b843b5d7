// A controller's faceplate (PV, SP, OP, mode, tuning, alarm limits) with its trend, or an
// indicator's (value, limits, trend) when the clicked instrument is not a loop. Edits are
// emitted as LoopCommands; the workspace posts them to the simulation's thread.
#pragma once

#include "column/LiveRun.h"

#include <QGroupBox>

namespace verstak {
class TrendView;
}
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;

class Faceplate : public QGroupBox
{
    Q_OBJECT
public:
    explicit Faceplate(QWidget* parent = nullptr);

    /// Show instrument `tag` (a loop tag, or a tag of `tags`); the trend restarts from the
    /// archive through the workspace's history provider.
    void showInstrument(const QString& tag, const std::vector<verstak::column::TagInfo>& tags,
                        const std::vector<verstak::column::LoopState>& loops);
    QString instrument() const { return instrument_; }
    QString loop() const { return loop_; }
    /// Refresh the read-outs from a new frame (editors keep what the user is typing).
    void update(const LiveFrame& frame, const std::vector<verstak::column::TagInfo>& tags);
    /// Feed the faceplate's trend (PV and SP pens) with newly archived rows.
    void appendRows(const std::vector<LiveSampleRow>& rows);
    verstak::TrendView* trend() const { return trend_; }

    // The editors, for tests and keyboard users.
    QDoubleSpinBox* setpointEditor() const { return sp_; }
    QDoubleSpinBox* outputEditor() const { return op_; }
    QComboBox* modeEditor() const { return mode_; }
    QDoubleSpinBox* gainEditor() const { return kp_; }
    QDoubleSpinBox* integralTimeEditor() const { return ti_; }
    QLabel* limitsLabel() const { return limits_; }
    QLineEdit* commentEditor() const { return comment_; }
    QPushButton* applySetpointButton() const { return applySp_; }
    QPushButton* applyOutputButton() const { return applyOp_; }

signals:
    void command(const LoopCommand& command);

private:
    void emitCommand(LoopCommand command);
    const verstak::column::LoopState* currentLoop() const;

    QString instrument_;
    QString loop_;
    std::vector<verstak::column::LoopState> loops_;
    int pvIndex_ = -1;
    int spIndex_ = -1;
    QLabel* description_;
    QLabel* pv_;
    QLabel* limits_;
    QLabel* spNow_;
    QLabel* opNow_;
    QComboBox* mode_;
    QDoubleSpinBox* sp_;
    QPushButton* applySp_;
    QDoubleSpinBox* op_;
    QPushButton* applyOp_;
    QDoubleSpinBox* kp_;
    QDoubleSpinBox* ti_;
    QDoubleSpinBox* td_;
    QPushButton* applyTuning_;
    QLineEdit* comment_;
    QWidget* loopEditors_;
    verstak::TrendView* trend_;
    bool updating_ = false;
};
