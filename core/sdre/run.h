// Running an SDRE study: simulate every requested controller on the plant and turn the
// result into the workbench's RunOutput (result.json, figures, 3-D scene, tables).
#pragma once

#include "common/domain.h"
#include "common/output.h"
#include "common/progress.h"
#include "sdre/result.h"
#include "sdre/study.h"

namespace verstak::sdre {

/// Integrate the closed loop of every controller of the study over [0, horizon] and sample
/// it. Progress is split evenly over the controllers; throws Cancelled when cancelled and
/// NumericError naming the controller (and time) when a controller cannot be computed or
/// its path is not finite.
Result runStudy(const Study& study, Progress& progress);

/// Title, parameters, result.json, figures (x_t, u_t, J_t, H_t, eig_t, s_t, phase),
/// the 3-D phase scene for n = 3, the comparison table and the per-controller data tables.
RunOutput makeRunOutput(const Study& study, const Result& result);

/// The "sdre" entry of the domain registry.
Domain domain();

} // namespace verstak::sdre
