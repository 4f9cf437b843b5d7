// The P&ID of the two-stage ethanolamine plant, drawn on a verstak::PidScene from the
// core's tag list: which instruments exist is the core's (simulation.h documents the
// tags), where they sit on the drawing is this file's.
#pragma once

#include "column/simulation.h"

#include <QHash>
#include <QString>

#include <vector>

namespace verstak {
class PidScene;
}

/// Draw both columns with their instruments. Returns, for every instrument bubble, the tag
/// whose value it shows (a controller "FC-103" shows "FC-103.OP"; a transmitter itself).
/// Tags without a place on the drawing are put in a row under their stage, so every tag
/// of the list can be clicked.
QHash<QString, QString> buildColumnPid(verstak::PidScene& scene, const std::vector<verstak::column::TagInfo>& tags,
                                       const std::vector<verstak::column::LoopState>& loops);
