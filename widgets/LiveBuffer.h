// SPDX-License-Identifier: GPL-3.0-or-later
//
// The locked hand-over between a live tab's worker and its GUI: the latest frame (what the
// readouts show now) and the rows produced since the GUI last took (what the trends and
// plots append). The worker publishes at its own pace; the GUI takes once per frame
// (LiveSession's 50 ms pull), so a fast producer costs the GUI one copy per frame however
// many rows came. Rows beyond `maxRows` are dropped and counted (the GUI stopped taking),
// so memory stays bounded.
#pragma once

#include <QMutex>
#include <QMutexLocker>

#include <cstddef>
#include <utility>
#include <vector>

namespace verstak {

template <typename Frame, typename Row>
class LiveBuffer
{
public:
    explicit LiveBuffer(std::size_t maxRows) : maxRows_(maxRows) {}

    /// Replace the frame and queue `rows` (worker thread).
    void publish(Frame frame, std::vector<Row> rows = {})
    {
        QMutexLocker lock(&mutex_);
        frame_ = std::move(frame);
        for (Row& row : rows) {
            if (rows_.size() < maxRows_)
                rows_.push_back(std::move(row));
            else
                ++dropped_;
        }
        fresh_ = true;
    }
    /// Replace the frame and queue one row.
    void publish(Frame frame, Row row)
    {
        QMutexLocker lock(&mutex_);
        frame_ = std::move(frame);
        if (rows_.size() < maxRows_)
            rows_.push_back(std::move(row));
        else
            ++dropped_;
        fresh_ = true;
    }
    /// Change part of the published frame (e.g. a command's effect while paused).
    template <typename Edit>
    void modify(Edit edit)
    {
        QMutexLocker lock(&mutex_);
        edit(frame_);
        fresh_ = true;
    }
    /// The latest frame and every row since the last call; false if nothing new (GUI thread).
    bool take(Frame& frame, std::vector<Row>& rows)
    {
        QMutexLocker lock(&mutex_);
        if (!fresh_)
            return false;
        frame = frame_;
        rows.clear();
        rows.swap(rows_);
        fresh_ = false;
        return true;
    }
    /// Rows dropped because the queue was full.
    std::size_t droppedRows() const
    {
        QMutexLocker lock(&mutex_);
        return dropped_;
    }

private:
    const std::size_t maxRows_;
    mutable QMutex mutex_;
    Frame frame_;
    std::vector<Row> rows_;
    std::size_t dropped_ = 0;
    bool fresh_ = false;
};

} // namespace verstak
