// SPDX-License-Identifier: GPL-3.0-or-later
//
// The alarm list of a live tab: active alarms with their state (unacknowledged in the
// alarm's colour, acknowledged in the normal text colour) and the Acknowledge /
// Acknowledge all buttons. An acknowledgement is written into the Historian's decision
// journal (action "ack", the user, the tag, the alarm's kind and value).
//
// Two kinds of alarm: conditions (a tag outside its band) are listed while active — the
// tab passes the active set with setActive() every frame, and one that cleared leaves the
// list; events (a process state changed) are raised once and stay until acknowledged. An
// acknowledgement sticks to the alarm's key across updates.
#pragma once

#include <QHash>
#include <QList>
#include <QString>
#include <QWidget>

#include <functional>

class QTableWidget;

namespace verstak {

class Historian;

struct AlarmEntry
{
    enum class Severity { High, Low, Event };
    QString key;          ///< identity across updates (e.g. "tag|side|start")
    QString tag;
    QString description;
    QString kind;         ///< journal code: "high", "low", "state", ...
    QString kindText;     ///< shown in the list (translated)
    Severity severity = Severity::High;
    QString value;
    QString limit;
    double since_s = 0.0; ///< archive time the alarm began
    bool acknowledged = false;
    bool event = false;   ///< raised once, listed until acknowledged
};

class AlarmList : public QWidget
{
    Q_OBJECT
public:
    explicit AlarmList(QWidget* parent = nullptr);

    /// Acknowledgements go into `historian`'s decision journal when it is open (may be null).
    void setHistorian(Historian* historian) { historian_ = historian; }
    /// The archive time written with an acknowledgement.
    void setClock(std::function<double()> now) { now_ = std::move(now); }

    /// The condition alarms active now (others leave the list); events are kept.
    void setActive(const QList<AlarmEntry>& active);
    /// An event alarm: listed, unacknowledged, until acknowledged (then gone at the next raise).
    void raise(const AlarmEntry& event);
    /// Acknowledge the alarm in `row` of the table, or all when -1; logged.
    void acknowledge(int row = -1);
    void clear();

    int count() const { return int(order_.size()); }
    int unacknowledgedCount() const;
    QTableWidget* table() const { return table_; }
    const AlarmEntry* entry(int row) const;
    /// Per tag the alarm that colours its symbol: an unacknowledged one wins.
    QHash<QString, const AlarmEntry*> byTag() const;
    /// "Alarms" or "Alarms (n)", for the tab that shows the list.
    QString title() const;

signals:
    void countChanged(int count);
    /// After an acknowledgement was logged.
    void acknowledged(const verstak::AlarmEntry& entry);

private:
    void redraw();

    QTableWidget* table_;
    Historian* historian_ = nullptr;
    std::function<double()> now_;
    QHash<QString, AlarmEntry> entries_;
    QStringList order_;
};

} // namespace verstak
