// SPDX-License-Identifier: GPL-3.0-or-later
#include "HistorianJournals.h"

#include "FigureExport.h"
#include "Historian.h"
#include "TableWidgets.h"

#include <QDir>
#include <QFileDialog>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QMessageBox>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>
#include <limits>

namespace verstak {

HistorianJournals::HistorianJournals(Historian* historian, const QString& violationsTitle, QWidget* parent)
    : QWidget(parent), historian_(historian), violationsTitle_(violationsTitle)
{
    auto* layout = new QHBoxLayout(this);
    auto journal = [this](const QString& title, QTableWidget*& table, const QStringList& headers, const std::string& id) {
        auto* box = new QGroupBox(title, this);
        auto* v = new QVBoxLayout(box);
        table = makeTable(box, headers);
        v->addWidget(table);
        auto* buttons = new QHBoxLayout;
        auto* refreshButton = new QPushButton(tr("Refresh"), box);
        auto* csv = new QPushButton(tr("Export CSV…"), box);
        buttons->addWidget(refreshButton);
        buttons->addWidget(csv);
        buttons->addStretch(1);
        v->addLayout(buttons);
        connect(refreshButton, &QPushButton::clicked, this, &HistorianJournals::refresh);
        QTableWidget* view = table;
        connect(csv, &QPushButton::clicked, this, [this, view, id, title] {
            const QString path = QFileDialog::getSaveFileName(this, title, QDir::home().filePath(QString::fromStdString(id) + QStringLiteral(".csv")),
                                                              tr("CSV files (*.csv)"));
            QString error;
            if (!path.isEmpty() && !writeTableCsv(tableOf(view, id, title.toStdString()), path, &error))
                QMessageBox::warning(this, title, error);
        });
        return box;
    };
    layout->addWidget(journal(violationsTitle, violations_, {tr("Tag"), tr("Side"), tr("Start"), tr("End"), tr("Peak"), tr("Limit")}, "violations"));
    layout->addWidget(journal(tr("Operator decisions"), decisions_,
                              {tr("Time"), tr("User"), tr("Action"), tr("Tag"), tr("Old"), tr("New"), tr("Comment")}, "decisions"));
}

void HistorianJournals::refresh()
{
    if (!historian_ || !historian_->isOpen())
        return;
    historian_->flush(); // include what the worker queued a moment ago
    const double end = std::numeric_limits<double>::max();
    const QList<HistorianViolation> list = historian_->violations(-end, end);
    violations_->setRowCount(int(list.size()));
    for (int i = 0; i < list.size(); ++i) {
        const auto& v = list[i];
        setRow(violations_, i,
               {v.tag, v.side, archiveClock(v.start_s), std::isnan(v.end_s) ? tr("active") : archiveClock(v.end_s), shortNumber(v.peak),
                shortNumber(v.limit)});
    }
    const QList<HistorianDecision> made = historian_->decisions(-end, end);
    decisions_->setRowCount(int(made.size()));
    for (int i = 0; i < made.size(); ++i) {
        const auto& d = made[i];
        setRow(decisions_, i, {archiveClock(d.time_s), d.user, d.action, d.tag, d.oldValue, d.newValue, d.comment});
    }
    decisions_->scrollToBottom();
}

} // namespace verstak
