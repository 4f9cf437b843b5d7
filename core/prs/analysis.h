// The nominal analysis of a PRS study: contact points, the load case, the force–
// displacement curve, stiffness at the given loads. Monte Carlo is added by run.cpp.
#pragma once

#include "common/progress.h"
#include "prs/contact.h"
#include "prs/load.h"

#include <string>
#include <vector>

namespace verstak::prs {

struct CurveBranch
{
    std::vector<double> force;        ///< N
    std::vector<double> displacement; ///< screw displacement, mm
};

struct ForceDisplacement
{
    CurveBranch loadingPositive, unloadingPositive, loadingNegative, unloadingNegative;
};

struct Analysis
{
    Study study;
    ContactSet contacts;
    LoadModel model;
    GapOffsets offsets;
    FreePlay play;
    Stiffness nominal;            ///< at the study load
    Equilibrium atLoad, atSmallLoad;
    std::vector<Stiffness> atLoads; ///< at study.load.stiffnessLoads
    ForceDisplacement curve;
    std::vector<std::string> warnings;
};

/// Throws InputError (naming the field) for geometry the solver shows to be unusable,
/// NumericError for a solver failure, Cancelled when cancelled.
Analysis analyse(const Study& study, Progress* progress = nullptr);

/// Loaded-flank loads of roller i (+x load: screw on the left flank, nut on the right).
double rollerLoad(const Equilibrium& eq, const LoadModel& model, int roller);

} // namespace verstak::prs
