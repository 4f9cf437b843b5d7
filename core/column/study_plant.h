// Reading and writing the plant part of a column study (components, VLE, columns); used
// by parseStudy() and toJson() in study.cpp.
#pragma once

#include "column/study.h"

namespace verstak::column {

/// "components" of the root (default: MEA, DEA, TEA from the databank; Raoult only).
std::vector<ComponentSpec> parseComponents(const JsonField& root, VleModel vle);
/// columns[index]; its light key is components[index].
ColumnSpec parseColumn(const JsonField& f, int index, const std::vector<ComponentSpec>& components, VleModel vle);
Json componentJson(const ComponentSpec& c, VleModel vle);
Json columnJson(const ColumnSpec& c, VleModel vle);
Json disturbanceJson(const Disturbance& d);
Json experimentJson(const Experiment& e);

} // namespace verstak::column
