// The plant's design point: the design flows of every column from the study (D by (1) at
// the targets and L = α·D, or the given L and V), and the steady state at those flows.
// Columns are settled one after the other (column k + 1 is fed by column k's settled
// bottoms): a false transient at constant holdups brings the profile close, Newton's
// method on the steady-state equations finishes it.
#pragma once

#include "column/mixture.h"
#include "column/plant.h"
#include "column/study.h"

#include <vector>

namespace verstak::column {

struct DesignPoint
{
    Mixture mixture;
    std::vector<ColumnDesign> columns;
    Profiles profiles;                     ///< settled unit compositions, drum … reboiler
    std::vector<double> bottomTemperature; ///< K at the design point (0 without temperatures)
};

Mixture makeMixture(const Study& study);
/// Throws InputError for an infeasible design (naming the column field), NumericError if a
/// column does not settle.
DesignPoint designPlant(const Study& study);

} // namespace verstak::column
