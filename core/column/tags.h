// The fixed catalogue of tags and loops (documented in simulation.h), shared by the
// study parser (limits and loop overrides must name real tags) and the simulation.
#pragma once

#include "column/simulation.h"

#include <string>
#include <vector>

namespace verstak::column {

enum class LoopRole { SteamPressure, ColumnPressure, Reflux, Distillate, Xd, Fuzzy, Xw, BottomsLevel, DrumLevel };

struct LoopDefinition
{
    LoopRole role;
    int column;              ///< 0, 1
    std::string tag;         ///< "PC-101"
    std::string description;
    std::string pvTag;
    bool combined;           ///< present in the Combined scheme
    bool feedback;           ///< present in the Feedback scheme
};

/// "PC-101" for role prefix "PC", column 0, number 1.
std::string tagName(const char* prefix, int column, int number);
/// Every tag of the plant (limits unset), in display order.
std::vector<TagInfo> tagCatalogue();
/// Every loop of both schemes.
std::vector<LoopDefinition> loopCatalogue();

} // namespace verstak::column
