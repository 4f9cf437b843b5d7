// The catalogue of tags and loops of a plant configuration (documented in simulation.h),
// shared by the study parser (limits and loop overrides must name real tags) and the
// simulation. Column k (1-based) numbers its instruments k01 … k13.
#pragma once

#include "column/simulation.h"

#include <string>
#include <vector>

namespace verstak::column {

enum class LoopRole { SteamPressure, ColumnPressure, Reflux, Distillate, Xd, Fuzzy, Xw, BottomsLevel, DrumLevel };
inline constexpr int kLoopRoles = 9;

struct LoopDefinition
{
    LoopRole role;
    int column;              ///< 0-based
    std::string tag;         ///< "PC-101"
    std::string description;
    std::string pvTag;
    bool combined;           ///< present in the Combined scheme
    bool feedback;           ///< present in the Feedback scheme
};

/// What a column of the configuration has, which decides its tags and loops.
struct ColumnFeatures
{
    bool steam = true;        ///< steam jacket (PT-k01, FT-k08, JI-k01, PY-k01, PC-k01); else boil-up FT-k09, FC-k09
    bool pressure = true;     ///< column pressure under a vacuum loop (PT-k02, PC-k02): Raoult VLE
    bool temperatures = true; ///< TT-k01, TT-k02: Raoult VLE
    bool flooding = false;    ///< FF-k10
    bool last = false;        ///< the last column: XI-k07 (heavy product purity)
    std::string lightKey;     ///< component names
    std::string heavyProduct; ///< component leaving the last column's bottoms
};

std::vector<ColumnFeatures> columnFeatures(const Study& study);
/// "PC-101" for role prefix "PC", column 0, number 1.
std::string tagName(const std::string& prefix, int column, int number);
/// Every tag of the plant (limits unset), in display order.
std::vector<TagInfo> tagCatalogue(const Study& study);
/// Every loop of both schemes.
std::vector<LoopDefinition> loopCatalogue(const Study& study);

} // namespace verstak::column
