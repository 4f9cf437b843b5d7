// SPDX-License-Identifier: GPL-3.0-or-later
#include "AlarmList.h"

#include "Historian.h"
#include "TableWidgets.h"

#include <QHBoxLayout>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>

namespace verstak {

AlarmList::AlarmList(QWidget* parent) : QWidget(parent)
{
    auto* layout = new QVBoxLayout(this);
    table_ = makeTable(this, {tr("Tag"), tr("Description"), tr("Side"), tr("Value"), tr("Limit"), tr("Since"), tr("State")});
    table_->setObjectName(QStringLiteral("alarmTable"));
    layout->addWidget(table_);
    auto* buttons = new QHBoxLayout;
    auto* ack = new QPushButton(tr("Acknowledge"), this);
    auto* ackAll = new QPushButton(tr("Acknowledge all"), this);
    connect(ack, &QPushButton::clicked, this, [this] {
        if (table_->currentRow() >= 0)
            acknowledge(table_->currentRow());
    });
    connect(ackAll, &QPushButton::clicked, this, [this] { acknowledge(-1); });
    buttons->addWidget(ack);
    buttons->addWidget(ackAll);
    buttons->addStretch(1);
    layout->addLayout(buttons);
}

void AlarmList::setActive(const QList<AlarmEntry>& active)
{
    QHash<QString, AlarmEntry> current;
    for (const AlarmEntry& alarm : active) {
        AlarmEntry entry = alarm;
        entry.acknowledged = entries_.value(alarm.key).acknowledged;
        entry.event = false;
        current.insert(entry.key, entry);
    }
    for (const AlarmEntry& entry : std::as_const(entries_))
        if (entry.event && !current.contains(entry.key))
            current.insert(entry.key, entry);
    entries_ = current;
    redraw();
}

void AlarmList::raise(const AlarmEntry& event)
{
    // Acknowledged events leave when a new one comes (the journal keeps them).
    for (auto it = entries_.begin(); it != entries_.end();)
        it = it->event && it->acknowledged ? entries_.erase(it) : std::next(it);
    AlarmEntry entry = event;
    entry.event = true;
    entry.acknowledged = false;
    entries_.insert(entry.key, entry);
    redraw();
}

void AlarmList::clear()
{
    entries_.clear();
    redraw();
}

int AlarmList::unacknowledgedCount() const
{
    return int(std::count_if(entries_.cbegin(), entries_.cend(), [](const AlarmEntry& e) { return !e.acknowledged; }));
}

const AlarmEntry* AlarmList::entry(int row) const
{
    if (row < 0 || row >= order_.size())
        return nullptr;
    auto it = entries_.constFind(order_[row]);
    return it == entries_.cend() ? nullptr : &*it;
}

QHash<QString, const AlarmEntry*> AlarmList::byTag() const
{
    QHash<QString, const AlarmEntry*> result;
    for (const AlarmEntry& entry : entries_)
        if (!result.contains(entry.tag) || !entry.acknowledged)
            result.insert(entry.tag, &entry);
    return result;
}

QString AlarmList::title() const { return order_.isEmpty() ? tr("Alarms") : tr("Alarms (%1)").arg(order_.size()); }

void AlarmList::acknowledge(int row)
{
    QList<AlarmEntry> logged;
    for (int r = 0; r < order_.size(); ++r) {
        if (row >= 0 && r != row)
            continue;
        auto it = entries_.find(order_[r]);
        if (it == entries_.end() || it->acknowledged)
            continue;
        it->acknowledged = true;
        if (historian_ && historian_->isOpen()) {
            HistorianDecision decision;
            decision.time_s = now_ ? now_() : 0.0;
            decision.user = qEnvironmentVariable("USER", tr("operator"));
            decision.action = QStringLiteral("ack");
            decision.tag = it->tag;
            decision.oldValue = it->kind;
            decision.newValue = it->value;
            decision.comment = tr("alarm acknowledged");
            historian_->recordDecision(decision);
        }
        logged.append(*it);
    }
    redraw();
    for (const AlarmEntry& entry : logged)
        emit acknowledged(entry);
}

void AlarmList::redraw()
{
    QStringList keys = entries_.keys();
    std::sort(keys.begin(), keys.end(), [this](const QString& a, const QString& b) {
        const AlarmEntry& x = entries_[a];
        const AlarmEntry& y = entries_[b];
        return x.since_s != y.since_s ? x.since_s < y.since_s : a < b;
    });
    const int countBefore = int(order_.size());
    order_ = keys;
    const int currentRow = table_->currentRow();
    table_->setRowCount(int(keys.size()));
    for (int row = 0; row < keys.size(); ++row) {
        const AlarmEntry& entry = entries_[keys[row]];
        setRow(table_, row,
               {entry.tag, entry.description, entry.kindText, entry.value, entry.limit, archiveClock(entry.since_s),
                entry.acknowledged ? tr("acknowledged") : tr("UNACKNOWLEDGED")});
        table_->item(row, 0)->setData(Qt::UserRole, keys[row]);
        const QColor colour = entry.severity == AlarmEntry::Severity::High  ? QColor(0xd0, 0x21, 0x21)
                              : entry.severity == AlarmEntry::Severity::Low ? QColor(0xe0, 0x8a, 0x00)
                                                                            : QColor(0x15, 0x5f, 0xc0);
        for (int c = 0; c < table_->columnCount(); ++c)
            table_->item(row, c)->setForeground(entry.acknowledged ? palette().text().color() : colour);
    }
    if (currentRow >= 0 && currentRow < table_->rowCount())
        table_->setCurrentCell(currentRow, 0);
    if (countBefore != order_.size())
        emit countChanged(int(order_.size()));
}

} // namespace verstak
