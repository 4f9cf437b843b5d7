#include "prs/analysis.h"

#include "common/error.h"
#include "common/output.h"

#include <cmath>

namespace verstak::prs {

namespace {

std::string pairName(Body body)
{
    return body == Body::Screw ? "screw–roller" : "nut–roller";
}

/// The contact must lie on both flanks (between root and crest), or the profile does not
/// give the flank contact the model assumes.
void checkOnFlanks(const Study& study, const ContactSet& contacts)
{
    for (const Body body : {Body::Screw, Body::Nut})
        for (const int facing : {-1, 1})
        {
            const ContactPoint& c = contacts.get(body, facing);
            if (c.onFlank)
                continue;
            const ToothProfile part(study, body), roller(study, Body::Roller);
            const std::string field =
                study.rollers.flank == FlankShape::Arc ? "rollers.profile_radius_mm" : "profile_angle_deg";
            throw InputError(field, "the " + pairName(body) + " contact (" + flankName(facing) +
                                        " roller flank) falls off the flanks: at radius " + formatNumber(c.part.rho, 5) +
                                        " mm on the " + bodyName(body) + " (flank " + formatNumber(part.innerRadius(), 5) +
                                        "…" + formatNumber(part.outerRadius(), 5) + " mm) and " +
                                        formatNumber(c.roller.rho, 5) + " mm on the roller (flank " +
                                        formatNumber(roller.innerRadius(), 5) + "…" +
                                        formatNumber(roller.outerRadius(), 5) + " mm)");
        }
}

CurveBranch branch(const LoadModel& model, const GapOffsets& offsets, const std::vector<double>& forces,
                   Equilibrium& state)
{
    CurveBranch b;
    for (const double f : forces)
    {
        state = solveEquilibrium(model, offsets, f, model.elastic && !state.state.empty() ? &state : nullptr);
        b.force.push_back(f);
        b.displacement.push_back(state.screwDisplacement);
    }
    return b;
}

} // namespace

double rollerLoad(const Equilibrium& eq, const LoadModel& model, int roller)
{
    double load = 0;
    for (int j = 0; j < model.turns; ++j)
    {
        const std::size_t k = static_cast<std::size_t>(roller * model.turns + j);
        load += eq.screwLoad[0][k] - eq.screwLoad[1][k];
    }
    return load;
}

Analysis analyse(const Study& study, Progress* progress)
{
    auto report = [&](double fraction, const std::string& message) {
        if (progress)
            progress->report(fraction, message);
    };
    Analysis a;
    a.study = study;
    report(0.0, "prs: contact points");
    a.contacts = solveContacts(study);
    checkOnFlanks(study, a.contacts);
    a.model = makeLoadModel(study, a.contacts);
    a.offsets = gapOffsets(a.model, ThreadErrors::none(a.model.rollers, a.model.turns));
    a.play = freePlay(a.model, a.offsets);
    for (const Body body : {Body::Screw, Body::Nut})
    {
        const double gap = std::min(a.contacts.get(body, -1).axialGap, a.contacts.get(body, 1).axialGap);
        if (gap < 0)
            a.warnings.push_back("the " + pairName(body) + " flanks interfere by " + formatNumber(-gap, 4) +
                                 " mm (axial) at the nominal position, so the mechanism is preloaded: thinner teeth "
                                 "(tooth_thickness_mm) give clearance");
    }

    report(0.05, "prs: load distribution");
    const double F = study.load.axial, fraction = study.load.smallLoadFraction;
    a.nominal = stiffnessAt(a.model, a.offsets, F, fraction, &a.atLoad, &a.atSmallLoad);
    for (const double load : study.load.stiffnessLoads)
        a.atLoads.push_back(stiffnessAt(a.model, a.offsets, load, fraction));

    report(0.2, "prs: force–displacement curve");
    std::vector<double> up{fraction * F};
    const int points = study.load.curvePoints;
    for (int k = 1; k < points; ++k)
        up.push_back(F * k / (points - 1));
    std::vector<double> down(up.rbegin(), up.rend());
    Equilibrium state;
    a.curve.loadingPositive = branch(a.model, a.offsets, up, state);
    a.curve.unloadingPositive = branch(a.model, a.offsets, down, state);
    report(0.3, "prs: force–displacement curve");
    for (double& f : up)
        f = -f;
    for (double& f : down)
        f = -f;
    state = {};
    a.curve.loadingNegative = branch(a.model, a.offsets, up, state);
    a.curve.unloadingNegative = branch(a.model, a.offsets, down, state);
    report(0.4, "prs: nominal analysis done");
    return a;
}

} // namespace verstak::prs
