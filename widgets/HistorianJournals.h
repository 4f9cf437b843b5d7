// SPDX-License-Identifier: GPL-3.0-or-later
//
// The journals page of a live tab: the Historian's violation journal and its operator
// decision journal side by side, each with Refresh and Export CSV. They are queries: the
// tab refreshes them when they are shown and after a logged action.
#pragma once

#include <QWidget>

class QTableWidget;

namespace verstak {

class Historian;

class HistorianJournals : public QWidget
{
    Q_OBJECT
public:
    /// `violationsTitle`: how the tab calls the first journal ("Regulation violations").
    HistorianJournals(Historian* historian, const QString& violationsTitle, QWidget* parent = nullptr);

    /// Query both journals again (flushes what the worker queued a moment ago).
    void refresh();
    QTableWidget* violations() const { return violations_; }
    QTableWidget* decisions() const { return decisions_; }
    QString violationsTitle() const { return violationsTitle_; }

private:
    Historian* historian_;
    QString violationsTitle_;
    QTableWidget* violations_ = nullptr;
    QTableWidget* decisions_ = nullptr;
};

} // namespace verstak
