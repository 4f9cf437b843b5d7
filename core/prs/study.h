// PRS study files: parsing and validation with errors that name the field.
//
// Beyond the ranges of every value, a study must describe a mechanism that assembles:
// the rollers touch screw and nut on their pitch circles (d_nut = d_screw + 2 d_roller) and
// fit around the screw without overlapping (root diameters bound the working flanks: the
// roots below them are relieved and not modelled, so a crest may pass the mate's root);
// the starts and hands satisfy the lead condition of the type; the roller's flank arc
// spans its flank; and equally spaced rollers mesh alike ((n_screw − n_nut) a multiple of
// the number of rollers). See README ("PRS") for the lead condition of each type.
#pragma once

#include "io/json.h"
#include "prs/geometry.h"

#include <string>

namespace verstak::prs {

/// Parse and validate; throws InputError("field.path", "what is wrong").
Study parseStudy(const Json& json, const std::string& source = {});

} // namespace verstak::prs
