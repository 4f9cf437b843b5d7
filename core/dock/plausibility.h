// Plausibility of measured angles: a measured point whose lines of sight miss each other
// far beyond what δT predicts, or that lands far from where the drawing puts it, is a sign
// of data that were not converted or not sorted — and a point 128 m off must not pass
// without a word. For such points the likely cause is looked for by trying the usual
// mistakes on the data and keeping the one that makes the points plausible again:
// horizontal angles given as surveying azimuths (or the other way round), zenith angles
// given as elevations, gon read as degrees; for single points, the station names of its
// rows swapped, its row swapped with another point's row from the same station, or a row
// read at another station.
#pragma once

#include "dock/study.h"

#include <string>
#include <vector>

namespace verstak::dock {

/// Residuals beyond this many times what δT predicts (RMS over the point's angles) are implausible.
inline constexpr double kImplausibleResidualRatio = 10.0;
/// A point this far from its drawing position is implausible (or 50 × its expected error if larger).
inline constexpr double kImplausibleDeviation = 0.25; // m

struct PlausibilityIssue
{
    std::string subject;  ///< the point, or "" for the whole file
    std::string problem;  ///< what is wrong, with its numbers
    std::string cause;    ///< the likely cause and what to do, or "" if none of the usual mistakes explains it
};

/// Check every measured point; `study` carries the a-priori base frames (the ties are
/// measured from its rows, as in a run).
std::vector<PlausibilityIssue> checkPlausibility(const Study& study);

} // namespace verstak::dock
